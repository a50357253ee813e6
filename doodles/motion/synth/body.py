"""What one motion hands to the next: the pose and where the feet are (thesis 4.3.2).

The pose at the end of one motion is where the next one starts, so nothing pops between
motions (issue 3: a chain plays back to back with no pops).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from doodles.character.skeleton import JOINT
from doodles.motion.synth.pose import Pose

SIDES = ("l", "r")
SIDE_NAMES = {"l": "LEFT", "r": "RIGHT"}


@dataclass
class Foot:
    """A foot at a state boundary: planted at a site (its flat-ankle x) or in the air."""

    planted: bool
    site: float
    ankle: tuple[float, float]
    pitch: float


@dataclass
class Body:
    """What one motion hands to the next: the pose, the feet, which foot stepped last."""

    pose: Pose
    feet: dict[str, Foot]
    last_swing: str = "r"

    @property
    def feet_x(self) -> float:
        """Where the character stands: the mean of its feet's sites."""
        return sum(f.site for f in self.feet.values()) / len(self.feet)


def clearance(pose: Pose, ground: Callable[[float], float],
              sides: tuple[str, ...] = SIDES) -> float:
    """Lowest height of a heel or toe above the ground (negative: below)."""
    return min(pose.joints[i][1] - ground(pose.joints[i][0])
               for side in sides for i in (JOINT[f"heel_{side}"], JOINT[f"toe_{side}"]))
