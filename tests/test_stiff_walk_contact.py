"""Issue 16: a stiff walk's step ends with its swing foot down on the ground, however fast
it was drawn. The arc used to end at the step's very end, so the step's last frame never
had the foot planted, and drawn in 0.12 s it was still 3-6 px up (12-30 px after a
moonwalk, stress 223), coming down in the next move's first frame (stiff-walk.yaml: the
step's last tenth holds the landed foot down)."""

from __future__ import annotations

import pytest

from doodles.motion.simulate import perform
from tests.synth_helpers import CHARACTER, GROUND_Y, SCENE, chain

FPS = 60.0
DOWN_PX = 0.5          # a foot this close to the ground is down


def _low(frame, side: str) -> float:
    """How high the foot's lower point (heel or toe) is above the ground (px)."""
    return GROUND_Y - max(frame.joints[f"heel_{side}"][1], frame.joints[f"toe_{side}"][1])


@pytest.mark.parametrize("duration", [0.123, 0.2, 0.5])
@pytest.mark.parametrize("way", ["right", "left"])
def test_a_stiff_step_ends_with_both_feet_down(way, duration):
    x0, x1 = (300.0, 376.0) if way == "right" else (600.0, 524.0)
    back = 1.0 if way == "right" else -1.0
    specs = (("stiff-walk", x0, x1, 20, duration), ("walk", x1, x1 + 70 * back, 20, 0.5))
    frames, _ = perform(chain(*specs), CHARACTER, SCENE, FPS, recover=True)
    step = [f for f in frames if f.motion_index == 0]
    assert len(step) >= 6
    last = step[-1]
    assert set(last.planted) == {"l", "r"}                  # landed, and held there
    assert max(_low(last, "l"), _low(last, "r")) <= DOWN_PX
    # ... having been in the air: the swing foot went over the ground, clear of it
    swing = "l" if last.state.endswith("LEFT") else "r"
    assert max(_low(f, swing) for f in step) > 5.0
