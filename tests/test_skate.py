"""Issue 16, Must show: foot-skate ratio 0. No heel or toe below 5 cm moves along the
ground faster than 0.5 m/s (at the character's scale: leg = 90 cm), measured as
bench/synthesis_check.py measures it over the corpus, on hand-made moves of every kind,
each rightwards and leftwards, with the recovery to standing after the stroke; states that
glide a foot on purpose (slide_foot: moonwalk, shuffle, slide) are not counted.

The classes it caught (bench/synthesis_check.py, tuning + sessions): a flip's or a jump's
toes held at take-off then dragged along the ground as the body left (ASCENT), a foot
coming down to land still travelling when within 5 cm of the ground (a back flip's
UNCURL): contact.hold_low_feet lifts a held foot as the body pulls away from it and keeps
a landing foot up until it is over its place.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from bench.synthesis_check import FEET, GLIDING, LEG_CM, SKATE_CM, SKATE_M_S, _state_of
from doodles.character.skeleton import JOINT_NAMES
from doodles.io.session import load_session
from doodles.pipeline import analyze
from tests.synth_helpers import CHARACTER, GROUND_Y, SCENE, chain, performed
from tests.test_landing import STROKES, drawn

FPS = 60.0
MIRROR_X = 900.0          # a hand-made move leftwards: its x mirrored about x = 450

GROUND_MOVES = {          # hand-made chains (synth_helpers.chain), drawn rightwards
    "walk": (("walk", 300, 380, 30, 0.5), ("walk", 380, 460, 30, 0.5)),
    "slow flat walk": (("walk", 300, 340, 4, 1.0), ("walk", 340, 380, 4, 1.0)),
    "tiptoe": (("tiptoe", 300, 350, 25, 0.4), ("tiptoe", 350, 400, 25, 0.4)),
    "stomp": (("stomp", 300, 370, 30, 0.5), ("stomp", 370, 440, 30, 0.5)),
    "stiff walk": (("stiff-walk", 300, 370, 20, 0.5), ("stiff-walk", 370, 440, 20, 0.5)),
    "jump after a walk": (("walk", 300, 380, 30, 0.5), ("jump", 380, 560, 140, 0.8)),
    "double flip": (("back-flip", 300, 560, 230, 1.6, 2),),
}


def skate_frames(frames) -> list[tuple[str, str]]:
    """(motion, state) of each frame in which a heel or toe below SKATE_CM moved along the
    ground faster than SKATE_M_S since the frame before (both frames low), gliding states
    left out: bench/synthesis_check.py's foot-skate count."""
    px_cm = CHARACTER.skeleton.leg_length("l") / LEG_CM
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    feet = pts[:, [JOINT_NAMES.index(n) for n in FEET]]
    height = GROUND_Y - feet[..., 1]
    speed = np.abs(np.diff(feet[..., 0], axis=0)) * FPS / (100.0 * px_cm)
    low = (height[1:] < SKATE_CM * px_cm) & (height[:-1] < SKATE_CM * px_cm)
    skating = (low & (speed > SKATE_M_S)).any(axis=1)
    return [_state_of(frames[k + 1]) for k in np.flatnonzero(skating)
            if _state_of(frames[k + 1]) not in GLIDING and _state_of(frames[k]) not in GLIDING]


def _mirrored(spec: tuple) -> tuple:
    return (spec[0], MIRROR_X - spec[1], MIRROR_X - spec[2], *spec[3:])


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("name", sorted(STROKES))
def test_a_drawn_move_never_skates(name, way):
    """Every airborne move as drawn and analysed (tests/test_landing.py's strokes)."""
    _, frames, _ = drawn(name, way)             # as the landing tests have it (60 fps)
    assert frames and skate_frames(frames) == []


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("name", sorted(GROUND_MOVES))
def test_a_hand_made_move_never_skates(name, way):
    specs = GROUND_MOVES[name] if way == "right" else tuple(map(_mirrored, GROUND_MOVES[name]))
    frames, _ = performed(chain(*specs), CHARACTER, SCENE, FPS, recover=True)
    assert frames and skate_frames(frames) == []


SLOW = pytest.mark.slow     # whole drawn sessions: the first of each list stays in the
                            # default run, the rest in the long checks (issue 15: under 90 s)


@pytest.mark.parametrize("name", [
    "070_jump-stomp_left_1", *(pytest.param(n, marks=SLOW) for n in (
        "027_up-loop-1_left_0", "035_up-loop-2_left_2", "211_jump-flip-steps_right_1",
        "259_odd-zigzag_1"))])
def test_a_push_off_heel_does_not_slide(name):
    """Drawn take-offs whose push-off was keyed to snap the heels up 20-25 degrees in a
    frame: each heel, turning up about its toe, slid 1.1-1.4 px along the ground 4-6 px
    above it (jump-stomp, front flip, jump LAUNCH; tests/corpus/tuning)."""
    session = load_session(f"tests/corpus/tuning/{name}.json")
    motions = analyze(session.strokes, SCENE).motions
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    assert frames and skate_frames(frames) == []


@pytest.mark.parametrize("path", [
    "stress/136_walk-styles_left_1", *(pytest.param(n, marks=SLOW) for n in (
        "stress/219_backflip2-jump-steps-leap_left_0", "stress/195_fig6.17-stiff-step_left_0",
        "stress/207_fig6.19-steps-moonwalk-flip_left_0",
        "heldout/206_fig6.19-steps-moonwalk-flip_right_2",
        "heldout/223_random-chain_left_01", "heldout/136_walk-styles_left_1"))])
def test_a_raised_heel_comes_down_without_sliding(path):
    """Drawn chains whose feet, up on their toes (a tiptoe's or a walk's contact, a
    moonwalk's lifted heel), were keyed to put the heel down 5-11 px in a frame or two:
    each heel, turning down about its toe, slid back 1.1-1.2 px a frame (0.51-0.99 m/s)
    within 5 cm of the ground (walk and stiff-walk DOWN, front- and back-flip CROUCH,
    stomp PASSING; tests/corpus/stress, heldout). It comes down no faster than a push-off
    heel may go up, and at behaviours.HEEL_DOWN of that: a tiptoe's contact into a walk
    (heldout 136) put its heel down with the toe hovering at full reach, drifting 0.5 px a
    frame, 0.59 m/s in all (behaviours._heel_eased)."""
    session = load_session(f"tests/corpus/{path}.json")
    motions = analyze(session.strokes, SCENE).motions
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    assert frames and skate_frames(frames) == []


PLANTED_TOL_PX = 0.1      # a planted foot's lower point: this close to the ground, and moving
                          # along it at most this much a frame (a heel or a toe held still)
OUT_OF_REACH = {          # a move ending with its legs at full reach, then feet planted
    "fast stiff walk into a leap": (("stiff-walk", 300, 376, 20, 0.123),
                                    ("leap", 376, 650, 60, 0.236)),
    "stress 223's stiff walk into a leap": (("stiff-walk", 544, 468, 20, 0.123),
                                            ("leap", 468, 186, 60, 0.236)),
    "stiff walk into a jump-stomp": (("stiff-walk", 300, 370, 20, 0.3),
                                     ("jump-stomp", 370, 450, 80, 0.5)),
    "stiff walk into a walk": (("stiff-walk", 300, 370, 20, 0.15), ("walk", 370, 450, 30, 0.5)),
    "two stiff steps": (("stiff-walk", 300, 370, 20, 0.5), ("stiff-walk", 370, 440, 20, 0.5)),
}


def planted_slip(frames) -> tuple[float, float]:
    """Over every frame (seams and the recovery too, gliding states left out): how high a
    planted foot's lower point (heel or toe) is ever above the ground, and the most a
    planted foot moves along the ground in a frame (the less of its heel's and its toe's
    moves: a heel turning up about its toe moves the heel only)."""
    up = slip = 0.0
    for a, b in zip(frames, frames[1:], strict=False):
        glide = _state_of(a) in GLIDING or _state_of(b) in GLIDING
        for side in b.planted:
            heel, toe = b.joints[f"heel_{side}"], b.joints[f"toe_{side}"]
            up = max(up, min(GROUND_Y - heel[1], GROUND_Y - toe[1]))
            if side in a.planted and not glide:
                slip = max(slip, min(abs(heel[0] - a.joints[f"heel_{side}"][0]),
                                     abs(toe[0] - a.joints[f"toe_{side}"][0])))
    return up, slip


def test_a_heel_coming_down_turns_as_fast_as_it_may_go_up():
    """behaviours.HEEL_DOWN was 0.75 (a heel came down at 3/4 of the speed it may go up) for
    a toe at the leg's full reach, which hovered and drifted while the heel came down;
    contact.keep_planted now keeps planted feet within reach, and the slower heel left
    the tiptoe-stomp-walk chain tuning 135 drawn leftwards with a planted foot slipping
    0.13 px in a frame as it rolled down (0.05 at 1.0, over 118 raised-heel chains of
    the corpus at most 0.07, and no skate either way)."""
    session = load_session("tests/corpus/tuning/135_walk-styles_left_0.json")
    motions = analyze(session.strokes, SCENE).motions
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    up, slip = planted_slip(frames)
    assert up <= PLANTED_TOL_PX and slip <= PLANTED_TOL_PX, (up, slip)
    assert skate_frames(frames) == []


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("name", sorted(OUT_OF_REACH))
def test_a_planted_foot_out_of_reach_is_drawn_where_it_is_planted(name, way):
    """A stiff walk ends with both legs straight, its hips as high as the support leg
    reaches: the foot it lands on (or rolls onto its toes) was out of its leg's reach, and
    the next move, blending its hips from there, kept it so. The leg IK points a leg at a
    target out of reach, so the planted foot was drawn short of it, 0.4-2.2 px above the
    ground, drifting 0.13-0.44 px a frame as the hips moved (a leap's ANTICIPATE after a
    stiff walk drawn in 0.12 s, stress 223: 0.54 m/s, issue 16's foot-skate count). The
    hips are kept within reach of the planted feet (contact.keep_planted)."""
    specs = OUT_OF_REACH[name] if way == "right" else tuple(map(_mirrored, OUT_OF_REACH[name]))
    frames, _ = performed(chain(*specs), CHARACTER, SCENE, FPS, recover=True)
    assert frames and any(f.motion == specs[-1][0] and len(f.planted) == 2 for f in frames)
    up, slip = planted_slip(frames)
    assert up <= PLANTED_TOL_PX and slip <= PLANTED_TOL_PX, (up, slip)
    assert skate_frames(frames) == []


@SLOW
def test_a_leap_after_a_fast_stiff_walk_keeps_its_planted_toe_still():
    """The drawn chain (tests/corpus/stress 223: shuffle, jump, moonwalk, a stiff walk drawn
    in 0.12 s, a leap) whose leap ANTICIPATE skated (0.54 m/s) once a shuffle keyframe
    change shifted its timing: its right toe, planted, floated and drifted as the heel
    came down, the hips out of the leg's reach."""
    session = load_session("tests/corpus/stress/223_random-chain_left_01.json")
    motions = analyze(session.strokes, SCENE).motions
    assert [m.kind for m in motions][-2:] == ["stiff-walk", "leap"]
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    up, slip = planted_slip(frames)
    assert skate_frames(frames) == [] and up <= PLANTED_TOL_PX and slip <= PLANTED_TOL_PX


def test_the_count_finds_a_skating_foot():
    """The measure itself: a toe slid along the ground 2 px a frame (1.6 m/s) 1 px above
    it is counted in every frame it slides; a standing walk's frames are not."""
    frames, _ = performed(chain(("walk", 300, 380, 30, 0.5)), CHARACTER, SCENE, FPS,
                          recover=True)
    assert skate_frames(frames) == []
    slid = [dataclasses.replace(f, joints={**f.joints, "toe_l": (300.0 + 2.0 * k,
                                                                 GROUND_Y - 1.0)})
            for k, f in enumerate(frames[:10])]
    assert len(skate_frames(slid)) == 9


def test_a_stiff_walk_does_not_carry_its_lifting_foot_along_the_ground():
    """A stiff walk into a leap (tests/corpus/tuning 170): the straight swing leg, put on
    the ray from the hip, carried the toe forward 1.5 px a frame 5-6 px up (0.72 m/s) as it
    left the ground; it is held there as it rises (behaviours.stiff_legs)."""
    session = load_session("tests/corpus/tuning/170_stiff-walk-leap_right_2.json")
    motions = analyze(session.strokes, SCENE).motions
    assert [m.kind for m in motions] == ["stiff-walk", "leap"]
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    assert frames and skate_frames(frames) == []


@pytest.mark.parametrize("path", [
    "stress/077_hop_left_2", pytest.param("heldout/183_hops_left_0", marks=SLOW)])
def test_a_backward_hop_lands_with_its_free_foot_clear(path):
    """Hopping backwards the free foot is tucked up behind; landing, the body crouched and
    took it down to 4 px above the ground, still travelling 0.65-0.90 m/s (hop LANDING:
    keyframes.yaml hop_back_landing keeps it tucked up)."""
    session = load_session(f"tests/corpus/{path}.json")
    motions = analyze(session.strokes, SCENE).motions
    assert motions and all(m.kind == "hop" for m in motions)
    frames, _ = performed(motions, CHARACTER, SCENE, FPS, recover=True)
    assert frames and skate_frames(frames) == []
