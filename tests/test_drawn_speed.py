"""Issue 16 (a review of the speed governor): a move plays at the speed it was drawn unless
the body itself cannot do it in that time; one limb bursting in one state change must not
slow the whole move. The governor (doodles/motion/synth/governor.py) slows a move when any
joint would cross more than 40 px in a 60 fps frame; these cases were slowed for a single
limb whatever their drawn time:

- a back flip's arms swung 235 degrees (from behind the hips to over the head) during
  LAUNCH alone, a hand 44-53 px a frame: a 150 px flip drawn in 1 s played x1.42 and drawn
  in 2 s still x1.18, where the front flip of the same drawing played as drawn;
- a cartwheel turned its whole star only after it had opened (RISE did not spin), so the
  star's foot went round at 87 px a frame: drawn in 0.5 s it played x3.3, in 1 s x1.66;
- a leap's trailing foot, left 80 px behind the hips all through the descent, swung
  through to the lead foot in the landing's 1-2 frames, 75-117 px in a frame.

The cut-offs below come from what a body does, not from today's figures (see each test).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bench.synthesis_check import character_from_dict, load_character, scene_for
from doodles.character.skeleton import JOINT_NAMES
from doodles.io.session import load_session
from doodles.motion.simulate import rest_body
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.motion.synth.runner import Run
from doodles.pipeline import analyze
from tests.synth_helpers import CHARACTER, SCENE, motion, performed

CORPUS = Path(__file__).parent / "corpus"
LIMIT_PX = 40.0                 # issue 3: a joint's move in a 60 fps frame


def _stretch(kind: str, x0: float, x1: float, height: float, secs: float,
             loops: int = 0) -> float:
    _, timings = performed([motion(kind, x0, x1, height, secs, loops=loops)], CHARACTER, SCENE)
    return timings[0].stretch


@pytest.mark.parametrize("x0,x1", [(200, 350), (350, 200)])
def test_a_back_flip_drawn_in_a_second_plays_at_its_drawn_time(x0, x1):
    """A back tuck takes a gymnast about a second from the arm swing to the landing, the
    same as a front tuck, and the front flip of this drawing plays as drawn: so does the
    back flip, within a tenth (it was x1.42 rightwards: the arms' swing over the take-off
    all happened in LAUNCH, a hand 53 px a frame)."""
    assert _stretch("front-flip", x0, x1, 150, 1.0, loops=1) <= 1.1
    assert _stretch("back-flip", x0, x1, 150, 1.0, loops=1) <= 1.1


def test_a_slow_back_flip_is_never_slowed():
    """Drawn in 2 s, twice a gymnast's time, nothing of a back flip needs to go at the
    joint-speed limit: it plays at its drawn time (it was x1.18, the same arm burst)."""
    assert _stretch("back-flip", 200, 350, 150, 2.0, loops=1) == 1.0


@pytest.mark.parametrize("x0,x1", [(700, 480), (480, 700)])
@pytest.mark.parametrize("height", [160, 220])
def test_a_quick_back_flip_opens_out_within_the_limit(height, x0, x1):
    """A 220 px back flip drawn in 0.7 s (jump-flip-steps draws them in 0.36-0.54 s): it
    spins its tucked ball within the limit, so it plays at its drawn time, and drawn in
    0.5 s, where the spin itself is over the limit, at most x1.45. It was x1.32-1.61 and
    x1.86-2.25 (sixth outside review F8: x2.0-3.0 in chains): opening out of the tuck in
    0.09 of the move, the arms flung up overhead and the back unrolling turned the way a
    back flip spins, a hand and the head 73-103 px a frame. The ball is as tucked as ever:
    mid-spin no tip is farther than 0.58 of a leg from the CoM (test_motion_looks)."""
    assert _stretch("back-flip", x0, x1, height, 0.7, loops=1) <= 1.02
    assert _stretch("back-flip", x0, x1, height, 0.5, loops=1) <= 1.45
    frames, _ = performed([motion("back-flip", x0, x1, height, 0.7, loops=1)], CHARACTER, SCENE)
    spin = [f for f in frames if f.state.startswith("SPIN")]
    leg = CHARACTER.skeleton.leg_length("l")
    for f in spin[len(spin) // 4: 3 * len(spin) // 4]:
        assert max(np.hypot(*np.subtract(f.joints[j], f.com))
                   for j in ("head", "hand_l", "hand_r", "toe_l", "toe_r")) <= 0.58 * leg


def _star_reach_px() -> float:
    """How far the cartwheel's star reaches from its CoM: its feet and hands go round on
    this radius once per turn."""
    frames, _ = performed([motion("cartwheel", 200, 350, 150, 1.0, loops=1)], CHARACTER, SCENE,
                          governed=False)
    wheel = [f for f in frames if f.state == "WHEEL"]
    return max(max(np.hypot(*np.subtract(f.joints[n], f.com)) for n in JOINT_NAMES)
               for f in wheel)


def test_a_cartwheel_turns_over_the_time_it_has():
    """A cartwheel drawn in 1 s plays in its drawn time (it was x1.66), and one flicked in
    0.5 s takes no longer than its turn, its take-off and its landing need: the star's tips
    going once round its reach at the limit take 2 pi r / (40 px a frame); the turn speeds
    up from the take-off and slows into the landing, so it takes at least twice that, and
    the ground states (wind-up, push, landing, at least 0.3 of a jump's time) come on top.
    Drawn in 0.5 s it played 1.6 s (x3.3): its star only started turning once open."""
    assert _stretch("cartwheel", 200, 350, 150, 1.0, loops=1) <= 1.05
    turn_s = 2.0 * 2.0 * np.pi * _star_reach_px() / (LIMIT_PX * 60.0)
    needed_s = max(0.5, turn_s / 0.7)
    assert 0.5 * _stretch("cartwheel", 200, 350, 150, 0.5, loops=1) <= needed_s + 0.05


# The default run keeps the doodle this was found on (heldout 164) and a plain step-leap
# each way; every other leap of tuning (33 more, ~0.25 s of CPU each) is corpus-wide: the
# slow run (.ci/run).
LEAPS_IN_DEFAULT_RUN = {"heldout/164_stomp-leap_right_2", "tuning/150_step-leap_right_0",
                        "tuning/153_step-leap_left_0"}


def _leaps():
    files = sorted((CORPUS / "tuning").glob("*leap*.json"))
    files.append(CORPUS / "heldout" / "164_stomp-leap_right_2.json")
    named = {f"{p.parent.name}/{p.stem}": p for p in files}
    assert LEAPS_IN_DEFAULT_RUN <= set(named)
    return [pytest.param(p, id=p.stem, marks=() if name in LEAPS_IN_DEFAULT_RUN
                         else pytest.mark.slow) for name, p in named.items()]


@pytest.mark.parametrize("path", _leaps())
def test_a_leap_s_landing_moves_nothing_faster_than_the_fall(path):
    """A landing brakes the fall: at its drawn time no foot moves in a leap's LANDING
    faster than the body came down (the fastest joint of its DESCENT), or than the joint
    limit when the fall was slower. The trailing foot swung through from 80 px behind the
    hips in the landing's 1-2 frames, 45-117 px a frame (heldout 164, drawn in 0.32 s,
    played x4.71; tuning's rightwards leaps were all slowed, median x1.51). (The knees may
    fold faster as the contact loads them: that is the absorb of test_landing_absorb.)"""
    session = load_session(path)
    character = character_from_dict(load_character(session.character), session.character)
    scene = scene_for(session.level, session.character)        # as synthesis_check plays it
    motions = analyze(session.strokes, scene).motions
    frames, _ = performed(motions, character, scene, governed=False, recover=True)
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    moves = np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1))
    feet = [JOINT_NAMES.index(f"{j}_{s}") for j in ("ankle", "heel", "toe") for s in "lr"]
    leaps = [i for i, m in enumerate(motions) if m.kind == "leap"]
    assert leaps
    for i in leaps:
        def fastest(state, joints=slice(None), i=i):
            rows = [k for k in range(len(moves)) if frames[k + 1].motion_index == i
                    and frames[k + 1].state == state]
            assert rows, state
            return float(moves[rows][:, joints].max())
        assert fastest("LANDING", feet) <= max(fastest("DESCENT"), LIMIT_PX)


def _played(path: Path):
    """The session's motions and their timings, played as synthesis_check plays them."""
    session = load_session(path)
    character = character_from_dict(load_character(session.character), session.character)
    scene = scene_for(session.level, session.character)
    motions = analyze(session.strokes, scene).motions
    return motions, performed(motions, character, scene, recover=True)[1]


@pytest.mark.parametrize("name", ["067_jump-stomp_right_1", "068_jump-stomp_right_2"])
def test_a_jump_stomp_drawn_at_a_child_s_speed_plays_at_it(name):
    """Two 140-160 px spikes drawn in 0.57 and 0.83 s: their flights keep the CoM within
    the limit (as a jump's), so they play within a tenth of their drawn time (they were
    x1.16 and x1.25: the flight had only 0.42 of the move, the hips and hands rising and
    falling 41-47 px a frame)."""
    motions, timings = _played(CORPUS / "tuning" / f"{name}.json")
    assert [m.kind for m in motions] == ["jump-stomp"]
    assert timings[0].stretch <= 1.1


@pytest.mark.parametrize("x0,x1", [(200, 350), (350, 200)])
def test_a_quick_leap_plays_at_its_drawn_time(x0, x1):
    """A leap over 150 px, its feet clearing 150 px, drawn in 0.5 s: its CoM rises and
    falls about 120 px, which at the joint limit (40 px a frame, 2400 px/s, a parabola
    leaving at twice its mean speed) takes 2 x 2 x 120 / 2400 = 0.2 s, 0.4 of the move, so
    it can leave and land under the limit with room for the limbs and still keep the
    wind-up and landing (0.3 of a jump's time at least, limits.MIN_GROUND_SHARE): it plays
    within a tenth of its drawn time. It was x1.40 rightwards and x1.29 leftwards: its rise
    was taken from the standing body (101 px where it flew 153), so the CoM left and landed
    at the limit, the trailing foot 46-52 px a frame, and that foot then swung 85 px
    through to the lead foot in the landing alone."""
    assert _stretch("leap", x0, x1, 150, 0.5) <= 1.1


@pytest.mark.parametrize("height", [150, 180])
def test_a_fast_backward_jump_is_not_slowed_for_its_height(height):
    """Backward jumps over 150 px drawn in 0.5 s, 150-180 px high: the CoM's rise of up
    to ~160 px needs 2 x 2 x 160 / 2400 = 0.27 s at the joint limit, within the 0.7 of
    the move a flight may take, so each plays within a tenth of its drawn time, as the
    100 px one does. They were x1.00 at 100 px but x1.39 at 150 and x1.35 at 180: the fall,
    planned to meet the ground at the limit, drove the knees through the touch-down at
    60-120 px a frame (found by the governor's finer trial)."""
    assert _stretch("jump", 350, 200, height, 0.5) <= 1.1


FINE_HZ = 1200.0               # a touch-down looked at this finely ...
FINE_WINDOW = 5                # ... over windows of this many samples (1/240 s)


@pytest.mark.parametrize("height,x0,x1", [(150, 200, 350), (180, 200, 350), (100, 350, 200),
                                          (150, 350, 200), (180, 350, 200)])
def test_the_knees_fold_through_a_touch_down_within_the_limit(height, x0, x1):
    """Fast jumps (150 px drawn in 0.5 s, 100-180 px high), at their drawn time, looked
    at 4x finer than a frame (as the governor's finer trial of a slowed move looks): the
    knees through the touch-down move no faster than 40 px a frame. Landing on near
    straight legs (bent 35-38 degrees) with the fall carried on, they folded at 49-69 px
    a frame for a few milliseconds, and the finer trial slowed the backward jumps for it."""
    m = motion("jump", x0, x1, height, 0.5)
    spec = controller_for("jump", default_controllers())

    def ground(x: float) -> float:
        return -SCENE.ground_at(x)
    stand = default_controllers()["walk"].keyframes["stand"]
    run = Run(m, spec, CHARACTER, ground, 0.0, rest_body(CHARACTER, ground, x0, stand),
              governed=False)
    run.plan_now()
    assert run.touchdown is not None
    t_c = run.touchdown[1]
    taus = np.arange(t_c - 0.03, t_c + 0.04, 1.0 / FINE_HZ)
    pts = np.array([run.pose_at_tau(t)[0].joints for t in taus])
    knees = [JOINT_NAMES.index(n) for n in ("knee_l", "knee_r")]
    moved = np.hypot(*(pts[FINE_WINDOW:] - pts[:-FINE_WINDOW]).transpose(2, 0, 1))[:, knees]
    assert moved.max() * FINE_HZ / FINE_WINDOW / 60.0 <= LIMIT_PX


def _landing_hips(kind: str, x0: float, x1: float, height: float, secs: float):
    """The hips' heights (screen y, + down) from the touch-down to the end of the
    recovery, split where the landing's own states end, performed as the app does."""
    m = motion(kind, x0, x1, height, secs)
    frames, _ = performed([m], CHARACTER, SCENE, recover=True)
    touch = next(k for k, f in enumerate(frames) if f.state == "LANDING")
    own = [k for k, f in enumerate(frames) if f.motion_index == 0]
    y = np.array([f.joints["pelvis"][1] for f in frames[touch - 1:]])
    return y[:own[-1] - touch + 2], y[own[-1] - touch + 1:]


@pytest.mark.parametrize("x0,x1", [(200, 400), (400, 200)])
@pytest.mark.parametrize("kind,height,secs", [("jump", 150, 0.6), ("jump", 150, 1.2),
                                              ("jump-stomp", 170, 0.66)])
def test_a_landing_crouch_bottoms_out_holds_then_rises_once(kind, height, secs, x0, x1):
    """After a two-footed landing the hips go down (the absorb) and stay down through the
    follow-through, then rise once, into standing, never going down again (an animator's
    absorb, hold, rise). They rose 2-5 px a frame as soon as the follow-through began,
    stopped, and rose again with the recovery. A hold is a beat: at least 3 frames with
    the hips within 1 px a frame, at the bottom. (0.05 px: rounding of the solved pose.)"""
    landing, after = _landing_hips(kind, x0, x1, height, secs)
    down = np.diff(landing)
    assert down.min() >= -0.05, down                     # never up before the move ends
    assert after[0] - after[-1] > 10.0                   # it does stand up after
    up = -np.diff(after)
    assert up.min() >= -0.05, up                         # one rise, from the bottom
    calm = np.abs(np.diff(np.concatenate([landing, after[1:]])))
    bottom = int(np.argmax(np.concatenate([landing, after[1:]])))
    held = calm[max(bottom - 3, 0):bottom + 3] < 1.0
    assert held.sum() >= 3, calm
