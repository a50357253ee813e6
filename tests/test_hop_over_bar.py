"""Review 5 F4: a hop clears the hat's whole bar, not one point.

SPEC 5: the apex is the height the feet clear; a child draws the hat over the thing to hop
over. The flight's CoM parabola peaks the body's lowest point at the drawn apex, so over
the rest of the bar the keyed feet came down through it (before: 44 px below the bar,
median, in its middle half, over the corpus's hops; tests/corpus tuning 180 #0 42 px).
Now the feet are tucked up to the bar as the body passes over it (behaviours.tuck): the
hopping foot pulled up under the hips, the free one held up until the landing.

Measured as bench/synthesis_check.py's `over` check: over the frames in the air, no joint
whose x is within the middle half of the drawn top (its points within 8 px of the highest),
away from where the feet stand at take-off and landing, more than 3 px below the top. Hats
drawn as tests/shapes.py hat_path (sides 6 px wide, so the feet stand under the bar's
ends), analysed as the app analyses them, 60 fps, default character, both ways and two pen
speeds. Hats 80 px high and more still cut through (8-30 px: the body comes down with its
hips in the bar's last quarter less than a leg above it; the flight's shape, not the legs,
must change: left for a later change).
"""

from __future__ import annotations

import functools

import pytest

from bench.synthesis_check import OVER_PX, check_frames
from doodles.pipeline import analyze
from tests.shapes import hat_path, mirror, spike_path, stroke
from tests.synth_helpers import CHARACTER, SCENE, performed

HOPS = ((60, 40), (100, 60), (80, 60))          # (width, height) px of the hat
SKIPS = ((72, 45, 72, 40), (96, 54, 96, 48))     # hat w, h, then spike w, h
SPEEDS = (300.0, 600.0)                          # pen px/s


@functools.cache
def _performed(shape: tuple, speed: float, way: str):
    if len(shape) == 2:
        points = stroke(hat_path(300, *shape), speed_px_s=speed)
    else:
        hw, hh, sw, sh = shape
        points = stroke(hat_path(300, hw, hh), spike_path(300 + hw, sw, sh), speed_px_s=speed)
    if way == "left":
        points = mirror(points)
    motions = analyze([points], SCENE).motions
    # (the run's shared performance: test_hop_clearance and test_hop_over_box hop the
    # same hats, synth_helpers.hop_over_hat)
    frames, timings = performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    return motions, check_frames("hat", motions, frames, SCENE, CHARACTER, 60.0, timings,
                                 [points])


# (drawn fast leftwards, the 80 x 60 hat's free foot was 8 px under the bar at take-off, a
# strict xfail until hat23's backward ascent key)
HOP_CASES = [(shape, speed, way)
             for shape in HOPS for speed in SPEEDS for way in ("right", "left")]


@pytest.mark.parametrize("shape,speed,way", HOP_CASES)
def test_a_hop_keeps_its_feet_over_the_hats_bar(shape, speed, way):
    """Every frame in the air, nothing in the bar's middle half is more than OVER_PX below
    it (before: 5-34 px below for these hats, 8-27 for the skips); every other check
    passes (landing on the end, the feet at the apex at the top, no joint faster than 40 px
    a frame, bones, rest) and no foot skates."""
    _clears_its_bar(shape, speed, way, "hop")


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("speed", SPEEDS)
@pytest.mark.parametrize("shape", SKIPS)
def test_a_skips_hop_keeps_its_feet_over_the_hats_bar(shape, speed, way):
    """The skip's hop (a little hat, then a little spike) clears its hat's bar the same
    way, and still steps onto the spike's end."""
    _clears_its_bar(shape, speed, way, "skip")


def _clears_its_bar(shape, speed: float, way: str, kind: str) -> None:
    """The doodle reads as one `kind`; in the air nothing in its bar's middle half is more
    than OVER_PX below it; every other check passes and no foot skates."""
    motions, res = _performed(shape, speed, way)
    assert [m.kind for m in motions] == [kind]
    assert len(res.over) == 1, res.over
    assert res.over[0][0] <= OVER_PX, res.over
    assert not any(res.failures.values()), dict(res.failures)
    assert res.skate_frames == 0, res.skate_worst
