"""Issue 16 / review 7 F3: a hop over a drawn box reads as a hop over it.

SPEC 5: a child draws the hat over the thing to hop over, and the feet land where the pen
touched down. Before (main at 092c21d, the same hand-made hats): the tuck held the lowest
foot exactly at the bar (behaviours.tuck), so it rode it, within 4 px for 33-80 % of the
flight (it read as stepping onto the box and standing on it); the flight went along the
ground at one speed from post to post, so the body came down inside the box, its CoM
13-34 px short of the stroke's end at touch-down and its legs through the bar's far end
(24-68 px under the bar's middle half in the descent of 80 px and taller hats).

Now the tuck clears the bar by TUCK_CLEAR_LEG of the leg, the flight over a drawn top
leaves and comes down at planning.OVER_RATE of its speed along the ground (across at
the top), and the landing's lead is cut so that the body comes down past the bar's far
end (planning._past_top). The landing foot still lands on the stroke's end.

Hats of tests/shapes.py hat_path (hand-made, sides 6 px wide; TUCK_CLEAR_LEG and
OVER_RATE were chosen on these and the 48 of review 7's sizes, so they are tuned on),
analysed as the app analyses them, performed with the recovery, 60 fps, default
character, both ways.
"""

from __future__ import annotations

import numpy as np
import pytest

from bench.synthesis_check import OVER_PX, TOP_BAND_PX, check_frames
from doodles.character.skeleton import JOINT_NAMES
from tests.shapes import GROUND
from tests.synth_helpers import CHARACTER, SCENE, hop_over_hat

RIDE_PX = 4.0            # a foot this close to the bar, over it, rides it ...
RIDE_FRAMES = 2          # ... in at most this many frames (rising past it, coming down)
TOUCHDOWN_PX = 10.0      # at touch-down the CoM is at most this far short of the end
LANDING_PX = 2.0
STEP_PX = 40.0
FEET = ("toe_l", "toe_r", "heel_l", "heel_r")


_hop = hop_over_hat


def _bar(points) -> tuple[float, float, float]:
    """(x0, x1, y) of the drawn bar: its points within TOP_BAND_PX of the highest."""
    xy = np.asarray(points, dtype=float)[:, :2]
    y = float(xy[:, 1].min())
    xs = xy[xy[:, 1] <= y + TOP_BAND_PX, 0]
    return float(xs.min()), float(xs.max()), y


def riding_frames(points, frames) -> int:
    """Frames in the air (every foot point 1.5 px or more off the ground) whose lowest foot
    point is over the bar and within RIDE_PX of it."""
    x0, x1, bar = _bar(points)
    count = 0
    for f in frames:
        if f.motion_index != 0 or min(GROUND - f.joints[k][1] for k in FEET) < 1.5:
            continue
        x, y = f.joints[max(FEET, key=lambda k: f.joints[k][1])]
        count += x0 <= x <= x1 and abs(y - bar) <= RIDE_PX
    return count


def descent_depth(points, frames) -> float:
    """How far (px) the body's lowest joint over the bar's middle half is below the bar at
    worst, over the frames of the descent in the air (-inf: none there)."""
    x0, x1, bar = _bar(points)
    lo, hi = x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0)
    worst = -np.inf
    for f in frames:
        if f.motion_index != 0 or f.planted or not (f.state or "").startswith("DESCENT"):
            continue
        ys = [y for x, y in f.joints.values() if lo <= x <= hi]
        if ys:
            worst = max(worst, max(ys) - bar)
    return float(worst)


def _lands_on_its_end(m, frames, timings, points) -> None:
    """What must hold with it: the feet on the stroke's end, no skate, no burst."""
    last = [f for f in frames if f.motion_index == 0][-1]
    ankles = 0.5 * (last.joints["ankle_l"][0] + last.joints["ankle_r"][0])
    assert abs(ankles - m.end[0]) <= LANDING_PX, (ankles, m.end[0])
    res = check_frames("hat", [m], frames, SCENE, CHARACTER, 60.0, timings, [points])
    assert res.skate_frames == 0, res.skate_worst
    assert not any(res.failures[k] for k in ("landing", "speed", "clearance", "sink")), \
        dict(res.failures)
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    assert np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max() <= STEP_PX


# main: 5-41 frames riding (60x40 at 600 px/s leftwards 5 of 8 ... 200x60 at 300 px/s 28 of 35)
RIDES = [(shape, speed, way) for shape in ((60, 40), (80, 60), (200, 60), (140, 100))
         for speed in (300.0, 600.0) for way in ("right", "left")]


@pytest.mark.parametrize("shape,speed,way", RIDES)
def test_the_feet_clear_the_bar_instead_of_riding_it(shape, speed, way):
    points, m, frames, timings = _hop(shape, speed, way)
    rides = riding_frames(points, frames)
    assert rides <= RIDE_FRAMES, f"the lowest foot rides the bar in {rides} frames"
    _lands_on_its_end(m, frames, timings, points)


# main: the CoM 13.8-34.3 px short of the end at touch-down for these
LANDS = [(shape, speed, way) for shape in ((100, 60), (200, 60), (140, 100), (220, 120))
         for speed in (300.0, 600.0) for way in ("right", "left")]


@pytest.mark.parametrize("shape,speed,way", LANDS)
def test_the_hop_comes_down_past_the_bars_far_end(shape, speed, way):
    """At touch-down (the first frame of LANDING) the CoM is within TOUCHDOWN_PX of the
    stroke's end, past the bar's far end or nearly, and the landing foot on the end."""
    points, m, frames, timings = _hop(shape, speed, way)
    way_sign = 1.0 if way == "right" else -1.0
    down = next(f for f in frames if f.motion_index == 0
                and (f.state or "").startswith("LANDING"))
    short = way_sign * (m.end[0] - down.com[0])
    assert short <= TOUCHDOWN_PX, f"CoM {short:.1f} px short of the end at touch-down"
    _lands_on_its_end(m, frames, timings, points)


# main: 15.3-67.9 px under the bar's middle half in the descent (px below it there)
DESCENTS = {((140, 100), 300.0, "right"): 27.9, ((140, 100), 600.0, "right"): 15.6,
            ((140, 100), 900.0, "right"): 15.3, ((140, 140), 300.0, "right"): 67.9,
            ((140, 140), 600.0, "right"): 56.9, ((140, 140), 900.0, "right"): 38.0,
            ((220, 120), 300.0, "right"): 31.8, ((220, 120), 600.0, "right"): 26.4,
            ((220, 120), 300.0, "left"): 38.5, ((220, 120), 600.0, "left"): 33.3,
            ((220, 120), 900.0, "left"): 26.1, ((140, 100), 600.0, "left"): 24.8}


@pytest.mark.parametrize("shape,speed,way", sorted(DESCENTS))
def test_a_tall_hats_descent_clears_its_bar(shape, speed, way):
    """Coming down, nothing over the bar's middle half is more than OVER_PX below it: the
    body is past the far end before it drops (its push-off beside the near end still cuts
    through hats taller than its hips: left alone, README)."""
    points, m, frames, timings = _hop(shape, speed, way)
    depth = descent_depth(points, frames)
    assert depth <= OVER_PX, f"{depth:.1f} px under the bar (main {DESCENTS[shape, speed, way]})"
    _lands_on_its_end(m, frames, timings, points)
