"""After the last move of a stroke the character recovers to its standing pose (issue 16).

Thesis Figure A.6: the character starts at rest and ends at rest. A walk ends at heel
strike with the knees bent, a leap in its lunge, a slide in its arabesque; held so for as
long as nothing is drawn, the next stroke would snap to standing. So after a stroke's last
move a recovery plays: with the feet apart the foot behind steps up beside the other and
the body settles (doodles/controllers/rest/step-together.yaml), with them together the
body only settles (rest/settle.yaml). A recovery is a controller run like a move (same FSM,
same speed governor), over RECOVER_S, on a Motion no doodle made (kind: its file's name):
the step-together's goes from the stepping foot to the other (its swing arc's ends).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

from doodles.config import read_yaml
from doodles.motion.synth.body import SIDES, Body
from doodles.motion.synth.keyframes import parse_keyframes
from doodles.motion.synth.registry import ControllerSpec, parse_controller
from doodles.motion.types import Motion
from doodles.places import CONTROLLERS_DIR

REST_DIR = CONTROLLERS_DIR / "rest"
RECOVER_S = 0.5              # a recovery's time (slowed, like any move, only if it must be)
TOGETHER_PX = 1.0            # feet this close (their sites): no step, only a settle


@lru_cache(maxsize=1)
def rest_controllers() -> dict[str, ControllerSpec]:
    """The recoveries (doodles/controllers/rest/*.yaml) by name; keyframes are shared."""
    shared = parse_keyframes(read_yaml(CONTROLLERS_DIR / "keyframes.yaml"),
                             str(CONTROLLERS_DIR / "keyframes.yaml"))
    specs = [parse_controller(read_yaml(p), str(p), shared, triggered=False)
             for p in sorted(REST_DIR.glob("*.yaml"))]
    return {s.motion: s for s in specs}


def last_of_stroke(motions, index: int) -> bool:
    """Is motions[index] the last move of its stroke?"""
    return index + 1 >= len(motions) or motions[index + 1].stroke != motions[index].stroke


def recovery(previous: Motion, body: Body, ground: Callable[[float], float]
             ) -> tuple[Motion, ControllerSpec]:
    """The recovery after `previous` from the body it left, and its controller."""
    feet = body.feet
    apart = (any(not feet[s].planted for s in SIDES)
             or abs(feet["l"].site - feet["r"].site) > TOGETHER_PX)
    spec = rest_controllers()["step-together" if apart else "settle"]
    x = body.feet_x
    start = end = apex = (x, -ground(x))
    if apart:        # the step: from the stepping foot to beside the other, drawn flat
        swing = stepping_foot(previous, body)      # (a step's least lift: plan_arc)
        support = "r" if swing == "l" else "l"
        x0 = feet[swing].site if feet[swing].planted else feet[swing].ankle[0]
        x1 = feet[support].site
        mid = 0.5 * (x0 + x1)
        start, end, apex = (x0, -ground(x0)), (x1, -ground(x1)), (mid, -ground(mid))
    motion = Motion(spec.motion, 0, previous.end_time, previous.end_time + RECOVER_S, start,
                    end, apex, previous.direction, stroke=previous.stroke)
    return motion, spec


def stepping_foot(previous: Motion, body: Body) -> str:
    """The foot that steps up beside the other: the one in the air, else the one behind
    (along the way `previous` went); the controller run picks the same (fsm.py)."""
    feet = body.feet
    for side in SIDES:
        if not feet[side].planted:
            return side
    way = previous.end[0] - previous.start[0]
    ahead = 1.0 if (way > 0 if way != 0 else previous.direction == "right") else -1.0
    return "l" if (feet["l"].site - feet["r"].site) * ahead < 0 else "r"
