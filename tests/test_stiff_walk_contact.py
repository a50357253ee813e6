"""Issue 16: a stiff walk's step ends with its swing foot down on the ground, however fast
it was drawn. The arc used to end at the step's very end, so the step's last frame never
had the foot planted, and drawn in 0.12 s it was still 3-6 px up (12-30 px after a
moonwalk, stress 223), coming down in the next move's first frame (stiff-walk.yaml: the
step's last tenth holds the landed foot down)."""

from __future__ import annotations

import math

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


HALT_PX = 0.5          # a swing foot moving less than this in a frame has halted ...
MOVING_PX = 1.0        # ... between frames in which it moved at least this much before
JUMP_PX = 3.0          # ... and this much after: it waited, then jumped to catch up


def _swing_path_faults(frames, step_px: float) -> tuple[list, float]:
    """In each swing foot's path (the frames it is in the air): the halts-then-jumps, and
    the farthest it goes back against the step (px)."""
    halts, back = [], 0.0
    way = 1.0 if step_px > 0 else -1.0
    for side in "lr":
        path = [(f.t, side not in f.planted, f.joints[f"ankle_{side}"]) for f in frames
                if f.motion == "stiff-walk"]
        for k in range(2, len(path) - 1):
            if not path[k][1]:
                continue
            before, now, after = (math.dist(path[j][2], path[j - 1][2]) for j in (k - 1, k, k + 1))
            if now < HALT_PX and before >= MOVING_PX and after > JUMP_PX:
                halts.append((round(path[k][0], 3), side, round(before, 2), round(now, 2),
                              round(after, 2)))
        furthest = None
        for _, up, ankle in path:
            if not up:
                furthest = None
                continue
            x = ankle[0] * way
            furthest = x if furthest is None else max(furthest, x)
            back = max(back, furthest - x)
    return halts, back


def _three_stiff_steps(start_x: float, step_px: float, lift: float,
                       duration: float) -> tuple[list, float]:
    """Three stiff steps of step_px from start_x, played with the recovery: their swing
    paths' faults (_swing_path_faults)."""
    specs = [("stiff-walk", start_x + k * step_px, start_x + (k + 1) * step_px, lift, duration)
             for k in range(3)]
    frames, _ = perform(chain(*specs), CHARACTER, SCENE, FPS, recover=True)
    return _swing_path_faults(frames, step_px)


@pytest.mark.parametrize("step_px,duration,lift", [
    (-90, 0.8, 15), (-90, 1.0, 30), (-90, 1.0, 45), (-120, 0.6, 45), (-60, 0.6, 30),
    (-120, 1.2, 30)])
def test_a_backward_stiff_step_sets_its_foot_down_without_halting(step_px, duration, lift):
    """Stepping backwards the straight swing leg holds the foot lower than the arc (its
    knee gives at most behaviours.STIFF_GIVE); at the end of the swing the foot used to
    reach back past where it lands (up to 7 px), come forward onto it, halt a frame and
    then drop 4-7 px as the arc's own late descent caught it up (issue 16: 0.53 -> 0.55 s
    in a 90 px step). The leg now lengthens onto the landing over the swing's end and the
    foot goes where the arc has it along the ground: no halt-then-jump, and it comes back
    against the step at most 2 px onto its landing (it was 6.6-10 px; what is left is the
    low foot held over where it lands, contact.hold_low_feet, as it settles)."""
    halts, back = _three_stiff_steps(600, step_px, lift, duration)
    assert halts == []
    assert back <= 2.0


@pytest.mark.parametrize("step_px,duration,lift", [
    (60, 0.4, 15), (60, 0.6, 30), (90, 0.8, 45), (120, 0.8, 30), (120, 1.2, 15)])
def test_a_forward_stiff_step_lifts_its_foot_without_halting(step_px, duration, lift):
    """Stepping forwards the straight swing leg keeps its foot only STIFF_CLEAR_LEG (0.07
    of the leg) over the ground, inside the band over which contact.hold_low_feet lets a
    low foot go (0.06-0.21 of the leg): it was held over its take-off while it rose, then,
    risen as far as the straight leg lets it, halted a frame (0.14-0.37 px) until the hips
    dragged it on 4.4-7.3 px (issue 16: 5 of 45 hand-made forward walks, these). A foot
    kept lower than the band's top is let go by the height it can reach."""
    halts, back = _three_stiff_steps(300, step_px, lift, duration)
    assert halts == []
    assert back <= 2.0
