"""Issue 16: a body winding up to jump shifts its weight toward where it will go, or stays
over its feet; it never lurches against the travel before the take-off.

The keyframes are drawn facing right, travelling right. Leftwards the character still
faces right, and the wind-up's crouch and push-off (forward lean, hips over the feet,
heels rising about the toes) carried the CoM 45-67 px RIGHT before a flight to the left
(hop 52, jump 62, leap 67, front flip 47 px); a flip's arms swinging up drew it back
8-10 px either way. bench/landing_check.py --takeoff prints these figures.

Measured from a motion's first frame to its take-off (the last frame with a foot planted
before the first with none), on hand-made moves of every airborne kind both ways
(tests/synth_helpers.py), alone and after a walk, and on drawn strokes analysed as the
app does (tests/test_landing.py's, each mirrored).
"""

from __future__ import annotations

import pytest

from bench.landing_check import AIRBORNE_KINDS, HAND, measure_takeoff
from doodles.motion.simulate import perform
from tests.synth_helpers import CHARACTER, SCENE, chain, max_step
from tests.test_landing import STROKES, drawn

BACK_PX = 5.0            # before take-off the CoM goes back against the travel at most this far
STEP_PX = 40.0           # what must hold with it: no joint moves more than this a frame


def _hand(kind, x0, x1, h, secs, loops, walk: bool):
    """One HAND move from x0 to x1 (after an 80 px step up to x0 when `walk`)."""
    way = 1.0 if x1 > x0 else -1.0
    specs = ([("walk", x0 - way * 80, x0, 30, 0.6)] if walk else []) + \
        [(kind, x0, x1, h, secs, loops)]
    motions = chain(*specs)
    frames, timings = perform(motions, CHARACTER, SCENE, 60.0, recover=True)
    return motions, frames, timings


HAND_CASES = [(kind, a, b, h, secs, loops, walk)
              for kind, x0, x1, h, secs, loops in HAND for a, b in ((x0, x1), (x1, x0))
              for walk in (False, True)]


# after a walk: in the long checks (`-m slow`); each kind alone, both ways, and the drawn
# strokes (steps before flights among them) stay in the default run (issue 15: under 90 s)
@pytest.mark.parametrize("kind,x0,x1,h,secs,loops,walk", [
    pytest.param(*case, marks=[pytest.mark.slow] if case[-1] else []) for case in HAND_CASES])
def test_a_hand_made_take_off_never_lurches_against_the_travel(kind, x0, x1, h, secs,
                                                               loops, walk):
    motions, frames, timings = _hand(kind, x0, x1, h, secs, loops, walk)
    rows = measure_takeoff(motions, frames, timings)
    assert [r["kind"] for r in rows] == [kind]        # the move took off, and was measured
    row = rows[0]
    assert row["dir"] == ("right" if x1 > x0 else "left")
    assert row["frames"] >= 3                         # a wind-up, not an instant
    assert row["com"]["back_px"] <= BACK_PX, f"{kind} {x0}->{x1}: CoM {row['com']}"
    assert max_step(frames) <= STEP_PX


def test_every_airborne_kind_both_ways_is_checked():
    made = {(kind, "right" if b > a else "left") for kind, a, b, *_ in HAND_CASES}
    assert made == {(kind, way) for kind in AIRBORNE_KINDS for way in ("right", "left")}


@pytest.mark.parametrize("name,way", [(n, w) for n in STROKES for w in ("right", "left")])
def test_a_drawn_take_off_never_lurches_against_the_travel(name, way):
    motions, frames, timings = drawn(name, way)
    rows = measure_takeoff(motions, frames, timings)
    assert rows, f"{name} {way}: no take-off"
    for row in rows:
        assert row["dir"] == way
        assert row["com"]["back_px"] <= BACK_PX, f"{name} {way} {row['kind']}: {row['com']}"
