"""The body never rocks back against the way it travels (issue 16, fourth review F9).

A forward shuffle ended with its CoM over its toes and settled 14 px back over 0.5 s; a
stomp straightened its trunk over still feet before each step, drawing the CoM 12 px back,
and stomping backwards it bowed forward into each footfall (6 px). Watched, each read as a
sway against the travel. The bar: at most 5 % of the leg (4.5 cm at 90 cm), the whole way
from the first frame to standing still.
"""

from __future__ import annotations

import pytest
from synth_helpers import CHARACTER, chain, run

LEG = CHARACTER.skeleton.leg_length("l")


def _most_back(motions) -> float:
    """How far the CoM ever comes back against the travel from the farthest it had got."""
    frames = run(motions, recover=True)
    way = 1.0 if motions[-1].end[0] > motions[0].start[0] else -1.0
    far, most = frames[0].com[0], 0.0
    for f in frames:
        far = max(far * way, f.com[0] * way) * way
        most = max(most, (far - f.com[0]) * way)
    return most


def _shuffles(x0: float, way: int):
    return chain(("shuffle", x0, x0 + 60 * way, 0, 0.5),
                 ("shuffle", x0 + 60 * way, x0 + 120 * way, 0, 0.5))


def _stomps(x0: float, way: int):
    return chain(*[("stomp", x0 + 90 * k * way, x0 + 90 * (k + 1) * way, 40, 0.6, 0,
                    x0 + (90 * k + 75) * way) for k in range(3)])


@pytest.mark.parametrize("motions", [_shuffles(200, 1), _shuffles(500, -1), _stomps(200, 1),
                                     _stomps(500, -1)],
                         ids=["shuffle-right", "shuffle-left", "stomp-right", "stomp-left"])
def test_the_body_does_not_rock_back_against_its_travel(motions):
    assert _most_back(motions) <= 0.05 * LEG
