"""Has the child done what the level asks? (levels/README.md, `goal`)

Checked on the motions the doodles made (their literal content: where the feet start and
land, the number of loops), so it needs no frames and gives the same answer on replay.
Which motions jump and which flip is their controller files' tags (airborne, flip).
"""

from __future__ import annotations

from collections.abc import Sequence

from doodles.motion.synth.registry import Registry, default_registry
from doodles.motion.types import Motion
from doodles.world.parts import Goal

REACH_TOL_PX = 30.0       # a motion ending this close to the flag has reached it


def airborne_kinds(registry: Registry | None = None) -> frozenset[str]:
    """The motions that leave the ground (tag `airborne` in their controller files)."""
    return (registry or default_registry()).tagged("airborne")


def goal_reached(goal: Goal | None, motions: Sequence[Motion],
                 registry: Registry | None = None) -> bool:
    """True when one of the motions does what the goal asks (tags from the registry:
    default_registry() when none is given)."""
    if goal is None:
        return False
    registry = registry or default_registry()
    return any(_does(goal, m, registry) for m in motions)


def _does(goal: Goal, m: Motion, registry: Registry) -> bool:
    lo, hi = sorted((m.start[0], m.end[0]))
    if goal.kind == "reach":
        return lo <= goal.x <= hi or abs(m.end[0] - goal.x) <= REACH_TOL_PX
    if goal.kind == "jump_over":
        return m.kind in registry.tagged("airborne") and lo <= goal.from_x and hi >= goal.to_x
    if goal.kind == "flip_onto":
        return (m.kind in registry.tagged("flip") and m.loops >= goal.loops
                and goal.from_x <= m.end[0] <= goal.to_x)
    return False
