"""Issue 16 / review 5 F4: the hopping foot clears the hat's bar, and lands on its far end.

SPEC 5: a child draws the hat over the thing to hop over; the apex is the height the feet
clear. Over the frames in the air, the hopping foot (the one the hop takes off from and
lands on) is never more than OVER_PX below the drawn bar where it is over the bar's middle
half (the points drawn within 8 px of the highest, bench/synthesis_check.py's `over`
check; a foot's length from the take-off and landing sites is not counted: a hat drawn
with its sides leaning in has its bar over them). Before (main, bd44c13): the hopping foot
came down through the bar, 23 px below it (median), 117 of 120 hand-made hats more than
3 px (50 px at worst); it is tucked up to the bar (behaviours.tuck) over all of it now
(hat22: 17 of the 120 still more than 3 px under it, all drawn fast leftwards; hat23, the
backward hop's ascent key: 2 of 120, both rightwards, 6.4 px at worst).

Hats of tests/shapes.py hat_path (sides 6 px wide), analysed as the app analyses them,
performed with the recovery, 60 fps, default character: several widths, heights and pen
speeds, both ways. The same runs check that the hop lands within 2 px of the hat's end,
that no foot skates and that no joint moves more than 40 px a frame.
"""

from __future__ import annotations

import numpy as np
import pytest

from bench.synthesis_check import OVER_PX, TOP_BAND_PX, check_frames
from doodles.character.skeleton import JOINT_NAMES
from tests.synth_helpers import CHARACTER, SCENE, hop_over_hat

LANDING_PX = 2.0
STEP_PX = 40.0
HATS = ((60, 40), (100, 60), (140, 40), (80, 80), (200, 60))   # (width, height) px
SPEEDS = (300.0, 900.0)                                        # pen px/s
# Drawn fast leftwards the hopping foot was let down before the bar's end (6.2, 6.3 and
# 14.3 px under it for (100, 60), (140, 40), (80, 80) at 900 px/s; strict xfails until
# hat23): the backward hop's ascent key had it trailing behind the hips (over the bar, the
# character facing right), so in the descent it swung 40 px to its landing reach in the
# last frames, coming down as it went. Keyed under the hips (hop_back_ascent) it swings
# half as far, and its let-down is over the landing site.
# (jj23's held landing foot, no farther from the hips than keyed, clears the 140 x 40 one too.)
CASES = [(shape, speed, way)
         for shape in HATS for speed in SPEEDS for way in ("right", "left")]


_hop = hop_over_hat


def hopping_foot_depth(points, m, frames) -> float:
    """How far (px) the hopping foot's heel or toe is below the drawn bar at worst, over
    the frames in the air with it over the bar's middle half, away from the sites (-inf:
    none; a narrow hat hopped fast leaves a few px there, which a frame can step over)."""
    xy = np.asarray(points, dtype=float)[:, :2]
    bar = float(xy[:, 1].min())
    xs = xy[xy[:, 1] <= bar + TOP_BAND_PX, 0]
    x0, x1 = float(xs.min()), float(xs.max())
    lo, hi = x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0)
    skel = CHARACTER.skeleton
    foot = max(skel.length(f"heel_{s}") + skel.length(f"toe_{s}") for s in "lr")
    own = [f for f in frames if f.motion_index == 0]
    support = next(f.planted[0] for f in own
                   if (f.state or "").startswith("LANDING") and f.planted)
    worst = -np.inf
    for f in own:
        if f.planted:
            continue
        for name in (f"heel_{support}", f"toe_{support}"):
            x, y = f.joints[name]
            if lo <= x <= hi and min(abs(x - m.start[0]), abs(x - m.end[0])) >= foot:
                worst = max(worst, y - bar)
    return float(worst)


@pytest.mark.parametrize("shape,speed,way", CASES)
def test_the_hopping_foot_clears_the_bar(shape, speed, way):
    points, m, frames, _ = _hop(shape, speed, way)
    depth = hopping_foot_depth(points, m, frames)     # (-inf: no frame has it over there)
    assert depth <= OVER_PX, f"hopping foot {depth:.1f} px below the bar"


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("shape", HATS)
def test_the_hop_lands_on_the_hats_end_without_skating_or_bursts(shape, speed, way):
    points, m, frames, timings = _hop(shape, speed, way)
    last = [f for f in frames if f.motion_index == 0][-1]
    ankles = 0.5 * (last.joints["ankle_l"][0] + last.joints["ankle_r"][0])
    assert abs(ankles - m.end[0]) <= LANDING_PX, (ankles, m.end[0])
    res = check_frames("hat", [m], frames, SCENE, CHARACTER, 60.0, timings, [points])
    assert res.skate_frames == 0, res.skate_worst
    assert not res.failures["speed"], res.failures["speed"]
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    assert np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max() <= STEP_PX


# hat23: the whole body (every joint) clears the bar's middle half over the frames in the
# air (bench/synthesis_check's `over`) for hats it cut through at hat22 (px under the bar
# there): fast leftward hops whose hopping foot swung back to its landing reach late,
# through the bar (keyed trailing behind the hips going up: hop_back_ascent), and
# rightward 80 px hats whose free foot, folded under the hips, came down through the
# bar's last quarter (hop_coming_down: the free knee up, the foot ahead of the hips)
CLEARED = {((60, 60), 900.0, "left"): 10.2, ((120, 60), 900.0, "left"): 10.7,
           ((90, 40), 900.0, "left"): 9.5, ((200, 80), 600.0, "right"): 14.9,
           ((200, 80), 900.0, "right"): 13.4, ((120, 80), 600.0, "right"): 12.0}


@pytest.mark.parametrize("shape,speed,way", sorted(CLEARED))
def test_the_whole_body_clears_the_bar(shape, speed, way):
    points, m, frames, timings = _hop(shape, speed, way)
    res = check_frames("hat", [m], frames, SCENE, CHARACTER, 60.0, timings, [points])
    assert len(res.over) == 1 and res.over[0][0] <= OVER_PX, (res.over, CLEARED[shape, speed, way])
