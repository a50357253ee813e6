"""Review 5, F2 (issue 16): a landing gives vertically. Thesis A.1 LANDING keeps the
ground-contact velocity: after touch-down the fall goes on into the knees and slows over
several frames, it does not stop dead in the crouch (before: a 33 px a frame stomp kept
0.14-0.40 of its fall in the first frame on the ground and sank 3-17 px; the hips' carry
below the keys was capped at 0.15 of the leg by stopping it sooner, in 8 ms; a leap
landing on its lead foot backwards stopped dead, held up by its trailing foot 12 px above
the ground, and sank on after: kept -0.03, then 0.10, its trailing foot being caught holding
the hips up as if it were keyed, see fsm._carried). The legs' reach bounds the give: the
hips never go lower over a planted ankle than fsm.LANDING_FOLD_LEG of the leg.

Drawn strokes (tests/shapes.py), each both ways, performed at 60 fps with the recovery;
figures as bench/landing_check.py --vertical prints them (the fall in the first frame
after the touch-down frame as a share of the touch-down frame's).
"""

from __future__ import annotations

import pytest

from bench.landing_check import measure
from doodles.motion.synth.fsm import LANDING_FOLD_LEG
from doodles.pipeline import analyze
from tests.shapes import arc_path, mirror, spike_path, stroke
from tests.synth_helpers import CHARACTER, SCENE, performed
from tests.test_landing import drawn

KEPT_DOWN = 0.5          # the first frame after touch-down keeps this share of the fall
GIVE_FRAMES = 3          # ... and it slows below a tenth of it over no fewer frames
FOLD_SLACK = 0.01        # the hips over the ankles: LANDING_FOLD_LEG of the leg, this near

HIGH = {"high jump": stroke(arc_path(300, 200, 330)),          # a fast fall, both ways
        "high stomp": stroke(spike_path(300, 160, 330))}


def _vertical(motions, frames, timings) -> list[dict]:
    rows = [r for r in measure(motions, frames, timings) if r.get("vert")]
    assert rows, "no landing falling fast enough to measure"
    return rows


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("name", ["jump", "long jump", "jump-stomp", "hop", "leap", "skip",
                                  *HIGH])
def test_a_landing_gives_into_the_knees(name, way):
    if name in HIGH:
        points = HIGH[name] if way == "right" else mirror(HIGH[name])
        motions = analyze([points], SCENE).motions
        frames, timings = performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    else:
        motions, frames, timings = drawn(name, way)
    for row in _vertical(motions, frames, timings):
        v = row["vert"]
        assert v["kept1"] >= KEPT_DOWN, (name, way, v)
        assert v["stop_frames"] >= GIVE_FRAMES, (name, way, v)
        assert v["fold"] >= LANDING_FOLD_LEG - FOLD_SLACK, (name, way, v)
