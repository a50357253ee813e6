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

from tests.synth_helpers import GROUND_Y, chain, run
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
REACH_BACK_PX = 20.0         # ... the foot at least this far behind the hips
KNEE_FORWARD_PX = 25.0       # stepping forwards the knee leads by at least this much


def _swings(name: str, direction: str):
    """Per step: (swing side, the frames its foot is off the ground, the frame it lands)."""
    specs = STEPS[name]
    frames = run(chain(*(specs if direction == "right" else [_mirrored(s) for s in specs])))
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


@pytest.mark.parametrize("name", sorted(STEPS))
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
