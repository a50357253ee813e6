"""A landing's sink flows: after touch-down the CoM keeps its fall and only slows it, to
a stop (thesis A.1 LANDING keeps the ground-contact velocity and absorbs it; issue 16;
the sixth outside review's F2 and F3; fsm._plan_sink).

The landing's pieces each placed the hips on their own clock (the landing key's spline,
the carried fall, a follow-through's deeper crouch, the fold's floor), so a leap landing
backwards slowed, sped up again and stopped dead (tuning 154: 16.0, 9.0, 6.4, 5.6, 4.1,
7.3, 4.4, 0 px a frame), a follow-through dropped 11.4 px in one frame onto the floor
(tuning 161) and a fast one stopped from 9.7 px a frame (tuning 166). The figures are
bench/landing_flow.py's: during the sink (to the first frame falling <= 0.5 px) the fall
never grows by more than REACC_PX a frame, no frame drops SLUMP_PX after the give had
slowed to half of it, and the sink's last frame falls less than ENDS_PX. (A hop's landing,
its free foot holding the hips up, is left as it was: fsm._plan_sink.) Above the hips the
landing is keyed: the arms follow the hips down at touch-down and swing as the fall slows
(fsm._absorbing, UPPER_BODY).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import shapes

from bench.landing_flow import ENDS_PX, REACC_PX, SLUMP_PX, measure
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from tests.synth_helpers import CHARACTER, SCENE, motion, performed

CORPUS = Path(__file__).resolve().parent / "corpus" / "tuning"


def _landings(strokes, level="default", character="default") -> list[dict]:
    scene = scene_for(level, character)
    body = character_from_dict(load_character(character), f"characters/{character}.yaml")
    motions = analyze(strokes, scene).motions
    frames, _ = perform(motions, body, scene, 60.0, recover=True)
    return measure(motions, frames)


def _assert_flows(rows: list[dict], kind: str) -> None:
    mine = [r for r in rows if r["kind"] == kind]
    assert mine, f"no {kind} landing measured"
    for r in mine:
        where = f"{r['kind']} {r['dir']} at {r['t']} s, fall {r['frames']}"
        assert r["reacc"] <= REACC_PX, f"sped up again by {r['reacc']:.1f} px/frame: {where}"
        assert r["slump"] < SLUMP_PX, f"slumped {r['slump']:.1f} px in a frame: {where}"
        assert r["ends"] < ENDS_PX, f"stopped dead from {r['ends']:.1f} px/frame: {where}"


@pytest.mark.parametrize("name", ["154_step-leap_left_1", "161_tiptoe-leap_left_2",
                                  "166_stomp-leap_left_1", "151_step-leap_right_1",
                                  "202_fig6.18-step-leap-flip-shuffle-hop_left_1"])
def test_a_corpus_leap_landing_flows(name):
    session = load_session(CORPUS / f"{name}.json")
    _assert_flows(_landings(session.strokes, session.level, session.character), "leap")


@pytest.mark.parametrize("height,speed", [(200, 800), (180, 1000)])
def test_a_drawn_step_and_leap_backwards_lands_flowing(height, speed):
    """Doodles nobody tuned on: a step, then a leap, drawn leftwards (the character
    facing right leaps backwards and lands on its lead foot; before, 200 px at 800 px/s
    sped up again by 2.1 px a frame, 180 px at 1000 px/s by 5.4 and stopped dead from
    11.2 px a frame)."""
    points = shapes.stroke(shapes.arc_path(200, 80, 30), shapes.arc_path(280, 220, height),
                           speed_px_s=speed)
    _assert_flows(_landings([shapes.mirror(points, 640.0)]), "leap")


def _arm_swing(a, b) -> float:
    """The largest step of a hand about the neck (px) between two frames."""
    def rel(f, side):
        return (f.joints[f"hand_{side}"][0] - f.joints["neck"][0],
                f.joints[f"hand_{side}"][1] - f.joints["neck"][1])
    return max(math.dist(rel(a, side), rel(b, side)) for side in ("l", "r"))


@pytest.mark.parametrize("kind,x0,x1,height,secs", [
    ("jump", 300, 420, 100, 0.5), ("jump", 600, 480, 100, 0.5), ("jump", 300, 460, 100, 0.9),
    ("jump", 460, 300, 100, 0.9), ("jump", 300, 500, 160, 0.9),
    ("jump-stomp", 300, 420, 200, 0.9)])
def test_the_arms_follow_the_hips_down_at_touch_down(kind, x0, x1, height, secs):
    """Thesis A.1: the legs keep the contact speed (the sink, fsm._plan_sink); the arms do
    not start to swing down at their fastest as the feet touch, on top of the hips' fall
    at that speed: a hand's step about the neck in the first 1/120 s on the ground is no
    larger than in the last in the air. Keyed fast first like the legs, it jumped from
    0.4-5.1 px to 3.3-8.3 (the 0.5 s jump's hand then reached 40.0 px per 1/60 s and the
    governor slowed it x1.086: test_motion_as_drawn's child-speed jump)."""
    frames, _ = performed([motion(kind, x0, x1, height, secs)], CHARACTER, SCENE,
                          fps=120.0, governed=False)
    down = next(k for k in range(1, len(frames))
                if frames[k - 1].state == "DESCENT" and frames[k].state != "DESCENT")
    in_air = _arm_swing(frames[down - 2], frames[down - 1])
    on_ground = _arm_swing(frames[down - 1], frames[down])
    assert on_ground <= in_air, f"the arms' swing {in_air:.1f} -> {on_ground:.1f} px"


@pytest.mark.parametrize("kind,x0,x1,height,secs", [
    ("jump", 300, 420, 100, 0.5), ("jump", 600, 480, 100, 0.5), ("jump", 300, 460, 100, 0.9),
    ("jump", 460, 300, 100, 0.9), ("jump", 300, 500, 160, 0.9),
    ("jump-stomp", 300, 420, 200, 0.9), ("leap", 300, 520, 150, 0.9),
    ("leap", 520, 300, 150, 0.9)])
def test_the_hips_keep_the_contact_speed_not_more(kind, x0, x1, height, secs):
    """The sink leaves the ground at the hips' contact speed (fsm._com_share): the feet
    stop and the legs fold, so a CoM kept at the flight's speed drew the hips faster at
    touch-down than the flight would have (land22: 0.5-2.8 px per 1/120 s over the
    flight's own next step, every one of these; a hand on them 40 px a frame). Their step
    in the first 1/120 s on the ground is at most the flight's next (its last plus its
    last growth) + 0.1 px."""
    frames, _ = performed([motion(kind, x0, x1, height, secs)], CHARACTER, SCENE,
                          fps=120.0, governed=False)
    down = next(k for k in range(1, len(frames))
                if frames[k - 1].state == "DESCENT" and frames[k].state != "DESCENT")
    fall = [frames[k].joints["pelvis"][1] - frames[k - 1].joints["pelvis"][1]
            for k in (down - 2, down - 1, down)]
    flight_next = 2.0 * fall[1] - fall[0]
    assert fall[2] <= flight_next + 0.1, f"hips {fall[1]:.2f} -> {fall[2]:.2f} px"


@pytest.mark.parametrize("kind,height,secs", [("jump", 100, 0.5), ("jump", 150, 0.6),
                                              ("leap", 150, 0.6)])
@pytest.mark.parametrize("x0,x1", [(200, 400), (400, 200)])
def test_the_hips_never_rise_while_the_body_still_sinks(kind, height, secs, x0, x1):
    """The knees give, they do not push up: from touch-down until the CoM first rises (the
    move's own rise), the hips never go up (fsm._plan_sink's _sink_hips: while the sink's
    CoM target does not rise, never higher than they have been). Kept on the CoM's target
    as the arms and head went on down under it, the hips rose before the curve's bottom:
    0.14 px a frame (the 150 px jump rightwards), a leap's 1.7 and 2.3 px rightwards and
    0.6 leftwards; held only from the curve's bottom on, a 100 px jump's hips came down
    past the held height between its samples and rose 0.07 px back to it. (0.05 px:
    rounding of the solved pose, as test_drawn_speed's absorb, hold, rise.)"""
    frames, _ = performed([motion(kind, x0, x1, height, secs)], CHARACTER, SCENE,
                          recover=True)
    touch = next(k for k, f in enumerate(frames) if (f.state or "").startswith("LANDING"))
    own = [k for k, f in enumerate(frames) if f.motion_index == 0]
    com = [f.com[1] for f in frames[touch - 1:own[-1] + 1]]              # screen y, + down
    hips = [f.joints["pelvis"][1] for f in frames[touch - 1:own[-1] + 1]]
    for j in range(1, len(com)):
        if com[j] < com[j - 1] - 0.05:                                   # the CoM rises
            break
        assert hips[j] >= hips[j - 1] - 0.05, \
            f"the hips rose {hips[j - 1] - hips[j]:.2f} px in frame {j}: {hips}"


@pytest.mark.parametrize("name,kind", [("233_random-chain_left_11", "jump")])
def test_a_sink_the_fold_floor_cuts_slows_to_rest_there(name, kind):
    """The sink's curve is planned to the deepest the fold's floor leaves room for, not to
    the landing's as-placed lowest (fsm._plan_sink, land25): tuning 233's leftward jump was
    planned 40.3 px down with room for 38.0, so the curve was cut at the floor and the fall
    stopped dead from 10.8 px a frame (28.0, 20.0, 10.8, 0); now it slows to rest there."""
    session = load_session(CORPUS / f"{name}.json")
    _assert_flows(_landings(session.strokes, session.level, session.character), kind)


def test_a_drawn_backward_stomp_cut_by_the_floor_slows_to_rest():
    """A doodle nobody tuned on, the same class: a 150 px jump-stomp drawn leftwards in
    0.7 s (the character lands backwards, its sink planned deeper than the fold's floor
    allows) fell 20.2, 18.3, 13.6, 6.6 px a frame and stopped dead on the floor."""
    motions = [motion("jump-stomp", 520, 300, 150, 0.7)]
    frames, _ = perform(motions, CHARACTER, SCENE, 60.0, recover=True)
    _assert_flows(measure(motions, frames), "jump-stomp")
