"""The body never rocks back against the way it travels (issue 16, fourth review F9).

A forward shuffle ended with its CoM over its toes and settled 14 px back over 0.5 s; a
stomp straightened its trunk over still feet before each step, drawing the CoM 12 px back,
and stomping backwards it bowed forward into each footfall (6 px). Watched, each read as a
sway against the travel. The bar: at most 5 % of the leg (4.5 cm at 90 cm), the whole way
from the first frame to standing still.
"""

from __future__ import annotations

import pytest

from tests.synth_helpers import CHARACTER, chain, run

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


STAMP_BACK_PX = 0.5      # after a stamp, over still feet, the CoM goes back at most this far
LIFT_SHARE = 0.8         # ... and a stomp's foot rises at least this share of the drawn lift


def _stamps(motions):
    """Each stomp step's IMPACT..HOLD: (how far the CoM went back against the travel over
    it, px), and the swing ankle's highest rise above the ground over the whole stroke."""
    frames = run(motions, recover=True)
    way = 1.0 if motions[-1].end[0] > motions[0].start[0] else -1.0
    backs, spell = [], []
    for f in frames + [None]:
        if f is not None and (f.state or "").startswith(("IMPACT", "HOLD")):
            spell.append(f.com[0] * way)
            continue
        if spell:
            backs.append(max(max(spell[:k + 1]) - x for k, x in enumerate(spell)))
            spell = []
    ground = frames[0].joints["ankle_l"][1]                 # standing: both ankles level
    rise = max(ground - min(f.joints["ankle_l"][1], f.joints["ankle_r"][1]) for f in frames)
    return backs, rise


@pytest.mark.parametrize("way", [1, -1], ids=["right", "left"])
def test_a_stomp_stamps_and_settles_onto_the_foot(way):
    """Review 5 F6: a stomp backwards (leftwards) kept its foot low, a walk's step back
    (planning.BackArcPlan: these 40 px arcs lifted the ankle 27 px, tuning 015's 34 px arc
    9 px), and in IMPACT/HOLD, its feet still, the CoM went 2.8 px forward, against the
    travel, as the trunk bowed and the arms swung forward (rightwards: 0.2 px, 41 px).
    Now it lifts the foot as drawn (thesis A.3: the arc's height), the knee up in front,
    and the weight settles back onto the foot that stamped, either way."""
    backs, rise = _stamps(_stomps(200 if way > 0 else 500, way))
    assert len(backs) == 3
    assert max(backs) <= STAMP_BACK_PX, backs
    assert rise >= LIFT_SHARE * 40.0, rise
