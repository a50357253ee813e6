"""Issue 16: a step backwards reaches back; it is not a forward step played in reverse.

The 2D character always faces right, so a step drawn leftwards is a step backwards. The
forward cycle reversed lifted the knee 22-48 px out in front of the hips at the top of the
swing while the foot went back. A person stepping backwards reaches back with the foot: at
the top of the swing the thigh is about upright (the knee at most 10 px, a thigh about 10
degrees, in front of the hips; leg 112 px), the foot behind the hips, and it comes down
toes first. Forward steps keep their knee lifted in front. Measured on the frames of
hand-made strokes of three steps (the first from standing, the others from a foot in
front), in screen px, at the default character.
"""

from __future__ import annotations

import pytest

from tests.synth_helpers import GROUND_Y, chain, run_once
from tests.test_motion_looks import _mirrored

STEPS = {
    "walk": (("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6),
             ("walk", 380, 470, 30, 0.6)),
    "long walk": (("walk", 200, 320, 50, 0.7), ("walk", 320, 440, 50, 0.7),
                  ("walk", 440, 560, 50, 0.7)),
    "stomp": (("stomp", 200, 280, 40, 0.6, 0, 265), ("stomp", 280, 360, 40, 0.6, 0, 345),
              ("stomp", 360, 440, 40, 0.6, 0, 425)),
    "high stomp": (("stomp", 200, 300, 60, 0.7, 0, 280), ("stomp", 300, 400, 60, 0.7, 0, 380),
                   ("stomp", 400, 500, 60, 0.7, 0, 480)),
    "tiptoe": (("tiptoe", 200, 260, 25, 0.5, 0, 215), ("tiptoe", 260, 320, 25, 0.5, 0, 275),
               ("tiptoe", 320, 380, 25, 0.5, 0, 335)),
    "stiff-walk": (("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6),
                   ("stiff-walk", 380, 470, 30, 0.6)),
}
KNEE_BACK_PX = 10.0          # stepping back: the knee at most this far in front at the top
KNEE_SWING_PX = 25.0         # ... and at most this much farther in front than a straight leg
                             # to the foot puts it, all through the swing (walk 29-30, stomp
                             # 26-27 before; now 23-24)
REACH_BACK_PX = 20.0         # ... the foot at least this far behind the hips
KNEE_FORWARD_PX = 25.0       # stepping forwards the knee leads by at least this much


# (kind, arc height, apex along the step): three steps of each length
SHAPES = {"walk": (30, 0.5), "stomp": (40, 0.8), "tiptoe": (25, 0.25), "stiff-walk": (30, 0.5)}
LENGTHS = {"short": (40, 55), "long": (90, 120)}


def _steps(kind: str, length: float) -> tuple:
    height, apex = SHAPES[kind]
    duration = 0.5 if kind == "tiptoe" else 0.6
    return tuple((kind, 200 + k * length, 200 + (k + 1) * length, height, duration, 0,
                  200 + (k + apex) * length) for k in range(3))


def _swings(name, direction: str):
    """Per step: (swing side, the frames its foot is off the ground, the frame it lands)."""
    specs = STEPS[name] if isinstance(name, str) else name
    frames = run_once(chain(*(specs if direction == "right" else [_mirrored(s) for s in specs])))
    out = []
    for index in range(len(specs)):
        step = [f for f in frames if f.motion_index == index]
        passing = next(f for f in step if f.state.startswith("PASSING"))
        (support,) = passing.planted
        side = "l" if support == "r" else "r"
        lifted = next(k for k, f in enumerate(step) if side not in f.planted)
        landed = next(k for k in range(lifted, len(step)) if side in step[k].planted)
        out.append((side, step[lifted:landed], step[landed]))
    return out


def _top(side: str, air):
    """The frame of the swing's top: its ankle highest above the ground."""
    return min(air, key=lambda f: f.joints[f"ankle_{side}"][1])


def _ahead(frame, joint: str) -> float:
    """How far the joint is in front of the hips (the character faces right: +x)."""
    return frame.joints[joint][0] - frame.joints["pelvis"][0]


# a stomp backwards stamps instead (review 5 F6: the knee hauled up in front, the foot driven
# down and back; stomp.yaml back_lift_front_u, tests/test_travel_sway.py)
WALKED_BACK = sorted(n for n in STEPS if "stomp" not in n)


@pytest.mark.parametrize("name", WALKED_BACK)
def test_stepping_backwards_the_foot_reaches_back_with_the_thigh_upright(name):
    """At the top of every backward swing the knee is at most 10 px in front of the hips
    (it was 22-48) and the foot at least 20 px behind them."""
    for side, air, _ in _swings(name, "left"):
        top = _top(side, air)
        knee, ankle = _ahead(top, f"knee_{side}"), _ahead(top, f"ankle_{side}")
        assert knee <= KNEE_BACK_PX, (top.t, top.state, knee)
        assert ankle <= -REACH_BACK_PX, (top.t, top.state, ankle)


@pytest.mark.parametrize("name", sorted(STEPS))
def test_stepping_backwards_the_toes_touch_down_first(name):
    """The foot reaching back comes down toes first: in the last frame before it is
    planted its toe is at least 2 px lower than its heel, and below half-way up its toe is
    the lower of the two."""
    for side, air, landed in _swings(name, "left"):
        last = air[-1]
        assert last.joints[f"toe_{side}"][1] - last.joints[f"heel_{side}"][1] >= 2.0, last.t
        for f in air[len(air) // 2:]:
            heel, toe = f.joints[f"heel_{side}"][1], f.joints[f"toe_{side}"][1]
            if GROUND_Y - max(heel, toe) < 6.0:
                assert toe >= heel, (f.t, f.state)
        assert side in landed.planted


@pytest.mark.parametrize("name", ["walk", "long walk", "stomp", "high stomp", "tiptoe"])
def test_stepping_forwards_the_knee_still_leads(name):
    """Forward steps are as they were: the knee lifted at least 25 px in front of the hips
    at the top of every swing (walk 39-49, stomp 51-56, tiptoe 28-39); tests/
    test_golden_poses.py checks they did not move at all. (A stiff walk's straight swing
    leg has its highest ankle behind, rising from the push-off: no knee leads there.)"""
    for side, air, _ in _swings(name, "right"):
        top = _top(side, air)
        assert _ahead(top, f"knee_{side}") >= KNEE_FORWARD_PX, (top.t, top.state)


def _beyond_straight(frame, side: str) -> float:
    """How far the knee is in front of the hips beyond where a straight leg to the foot
    would put it (a foot in front of the hips carries a straight leg's knee half as far)."""
    ankle = _ahead(frame, f"ankle_{side}")
    return _ahead(frame, f"knee_{side}") - 0.5 * max(ankle, 0.0)


@pytest.mark.parametrize("kind", sorted(k for k in SHAPES if k != "stomp"))
@pytest.mark.parametrize("size", sorted(LENGTHS))
def test_stepping_backwards_the_knee_is_not_thrown_forward_all_through_the_swing(kind, size):
    """All through a backward swing, from the frame the foot leaves the ground to the frame
    before it lands, the knee is at most 25 px farther in front of the hips than a straight
    leg to the foot would put it, for steps of 40 to 120 px. With the hips as low as keyed
    and the foot passing under them toes down, 10-13 px up, a walk had it 29-30 px there,
    a stomp 26-27, a tiptoe 24-25 (now 23-24, 23-24, 17-20; a stiff walk's swing leg, kept
    straight, 16 both). The floor: a foot passing under the hips with its sole clear of
    the ground's 5 cm band (10 px) and the hips as high as the straight support leg holds
    them bends a 56 + 56 px leg's knee 23 px forward."""
    for length in LENGTHS[size]:
        for side, air, _ in _swings(_steps(kind, length), "left"):
            worst = max(air, key=lambda f: _beyond_straight(f, side))
            assert _beyond_straight(worst, side) <= KNEE_SWING_PX, \
                (length, worst.t, worst.state, _beyond_straight(worst, side))


@pytest.mark.parametrize("kind", ["walk", "stomp", "tiptoe"])
def test_stepping_forwards_the_knee_leads_beyond_a_straight_leg(kind):
    """The same measure on forward steps (drawn rightwards): at the top of the swing the knee
    leads the straight leg's by at least 25 px, for short steps and long (the forward swing
    is unchanged: tests/test_golden_poses.py)."""
    for size in LENGTHS:
        for length in LENGTHS[size]:
            for side, air, _ in _swings(_steps(kind, length), "right"):
                top = _top(side, air)
                assert _beyond_straight(top, side) >= KNEE_FORWARD_PX, (length, top.t)
