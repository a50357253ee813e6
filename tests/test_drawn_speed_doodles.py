"""Issue 16 ("it moves as fast as the pen moved"): two moves the speed governor slowed for
the way they were keyed, not for what a body cannot do, drawn as a child draws them
(tests/shapes.py strokes, analysed as the app analyses them, performed with the recovery at
60 fps, default character, flat ground):

- jump-jumps backwards (leftwards: the character faces right), long and low (300-400 px
  wide, 80-120 px high, drawn at 900-1200 px/s: 0.37-0.72 s a jump). Late in the descent
  the landing feet came within the hold band still 28-44 px short of their site, and
  contact.hold_low_feet pulled them onto it at the keyed height: the leg straightened to
  reach, and near full reach the knee swung 70-110 px a frame for a few ms. Main played
  them x1.07-2.01 (corpus heldout 148 and tuning 147: x1.8); the same doodles drawn
  rightwards were x1.00-1.35 and are not changed (their limit is the fall and the push).
- front flips drawn in 0.5-0.7 s (down-loops rightwards, up-loops leftwards): curling into
  the ball (the back, the neck and the arms) and opening out of it (the arms flung up
  overhead against the spin, the legs unfolding with it) each happened in a tenth of the
  move, the head and hands 48-133 px a frame. Main played them x1.32-1.78, where the back
  flip of the same loop plays x1.00-1.06.

The cut-off is the one issue 16's review of the governor uses for a move a body can do in
its drawn time: within x1.2 of it (every case here played within x1.2 of it on this branch;
on main each was slower than that).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from tests.shapes import arc_path, loop_path, mirror, stroke
from tests.synth_helpers import CHARACTER, SCENE, sweep

WITHIN = 1.2                  # played at most this many times its drawn time
LANDING_PX = 2.0              # the ankles' mean within this of the doodle's end (thesis A.1)


@functools.cache
def _performed(points: tuple) -> tuple:
    motions = analyze([list(points)], SCENE).motions
    frames, timings = perform(motions, CHARACTER, SCENE, 60.0, recover=True)
    return motions, frames, timings


def _jump_jump(width: float, height: float, speed: float) -> tuple:
    """Two arcs drawn right to left from x 1100, their apexes 0.4 of the way."""
    points = stroke(arc_path(1100, -width, height, apex=0.4),
                    arc_path(1100 - width, -width, height, apex=0.4), speed_px_s=speed)
    return tuple(tuple(p) for p in points)


# the smallest and the largest jump at both pens in the default run, the two between with
# the long checks
@pytest.mark.parametrize("speed,width,height", sweep(
    [(speed, w, h) for w, h in ((300, 80), (350, 100), (400, 100), (400, 120))
     for speed in (900.0, 1200.0)], lambda speed, w, h: (w, h) in ((300, 80), (400, 120))))
def test_a_long_low_backward_jump_jump_plays_at_its_drawn_time(width, height, speed):
    """Each jump plays within x1.2 of its drawn time (main: x1.07-2.01, at least one of the
    two over x1.2 in every case) and lands with its ankles within 2 px of its arc's end."""
    motions, frames, timings = _performed(_jump_jump(width, height, speed))
    assert [m.kind for m in motions] == ["jump", "jump"]
    assert max(t.stretch for t in timings) <= WITHIN, [t.stretch for t in timings]
    for i, m in enumerate(motions):
        last = [f for f in frames if f.motion_index == i][-1]
        ankles = 0.5 * (last.joints["ankle_l"][0] + last.joints["ankle_r"][0])
        assert abs(ankles - m.end[0]) <= LANDING_PX


def _front_flip(radius: float, advance: float, speed: float, way: str) -> tuple:
    """One loop that reads as a front flip: a down-loop drawn rightwards, or an up-loop
    drawn leftwards (SPEC 5: the body turns the way the loop turns)."""
    points = stroke(loop_path(300, 1, radius, advance, down=way == "right"), speed_px_s=speed)
    return tuple(tuple(p) for p in (points if way == "right" else mirror(points)))


@pytest.mark.parametrize("radius,advance,speed,way", [
    (60, 120, 1500.0, "right"), (60, 120, 1200.0, "right"), (75, 150, 1500.0, "right"),
    (90, 200, 2000.0, "right"), (60, 120, 1000.0, "left"), (75, 150, 1200.0, "left"),
    (75, 150, 1000.0, "left"), (90, 200, 1200.0, "left")])
def test_a_front_flip_drawn_in_half_a_second_plays_at_its_drawn_time(radius, advance, speed,
                                                                     way):
    """A front flip drawn in 0.52-0.69 s plays within x1.2 of it (main: x1.32-1.78), lands
    within 2 px of the loop's end and is still the tucked ball mid-spin: no tip farther than
    0.58 of a leg from the CoM (test_motion_looks's bound)."""
    motions, frames, timings = _performed(_front_flip(radius, advance, speed, way))
    assert [m.kind for m in motions] == ["front-flip"]
    assert 0.5 <= motions[0].duration_s <= 0.7
    assert timings[0].stretch <= WITHIN
    own = [f for f in frames if f.motion_index == 0]
    ankles = 0.5 * (own[-1].joints["ankle_l"][0] + own[-1].joints["ankle_r"][0])
    assert abs(ankles - motions[0].end[0]) <= LANDING_PX
    spin = [f for f in own if f.state == "SPIN"]
    leg = CHARACTER.skeleton.leg_length("l")
    for f in spin[len(spin) // 4: 3 * len(spin) // 4]:
        assert max(np.hypot(*np.subtract(f.joints[j], f.com))
                   for j in ("head", "hand_l", "hand_r", "toe_l", "toe_r")) <= 0.58 * leg
