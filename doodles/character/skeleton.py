"""The 16-link stick figure: hierarchy, forward kinematics and centre of mass (thesis 3.2).

Coordinates here are the world's: x right, y UP, pixels (screen y is -y; the conversion
happens once, in doodles.motion.simulate). An absolute link angle `a` (degrees) points the
link along (sin a, cos a): 0 is straight up, 90 forward (+x, the way the 2D character
faces), 180 straight down; angles grow clockwise as the viewer sees them.

Each link has one rotational degree of freedom, its angle relative to its parent link
(thesis Figure 3.3). A relative angle is turned into an absolute one by
`absolute = parent_absolute + offset + sign * relative`; offset and sign make the numbers
read naturally: + leans the torso forward, swings a thigh or upper arm forward, bends a
knee (shin goes back) or an elbow (forearm comes forward).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

# (link, parent link, start joint, end joint, offset_deg, sign); parents come first.
LINK_TABLE: tuple[tuple[str, str | None, str, str, float, float], ...] = (
    ("pelvis", None, "pelvis", "belly", 0.0, 1.0),      # the root link, hip joint up
    ("belly", "pelvis", "belly", "chest", 0.0, 1.0),
    ("chest", "belly", "chest", "neck", 0.0, 1.0),
    ("head", "chest", "neck", "head", 0.0, 1.0),
    ("upper_arm_l", "chest", "neck", "elbow_l", 180.0, -1.0),
    ("lower_arm_l", "upper_arm_l", "elbow_l", "hand_l", 0.0, -1.0),
    ("upper_arm_r", "chest", "neck", "elbow_r", 180.0, -1.0),
    ("lower_arm_r", "upper_arm_r", "elbow_r", "hand_r", 0.0, -1.0),
    ("thigh_l", "pelvis", "pelvis", "knee_l", 180.0, -1.0),
    ("shin_l", "thigh_l", "knee_l", "ankle_l", 0.0, 1.0),
    ("heel_l", "shin_l", "ankle_l", "heel_l", 0.0, 1.0),
    ("toe_l", "heel_l", "heel_l", "toe_l", 0.0, 1.0),
    ("thigh_r", "pelvis", "pelvis", "knee_r", 180.0, -1.0),
    ("shin_r", "thigh_r", "knee_r", "ankle_r", 0.0, 1.0),
    ("heel_r", "shin_r", "ankle_r", "heel_r", 0.0, 1.0),
    ("toe_r", "heel_r", "heel_r", "toe_r", 0.0, 1.0),
)
LINK_NAMES: tuple[str, ...] = tuple(row[0] for row in LINK_TABLE)
JOINT_NAMES: tuple[str, ...] = (
    "pelvis", "belly", "chest", "neck", "head", "elbow_l", "hand_l", "elbow_r", "hand_r",
    "knee_l", "ankle_l", "heel_l", "toe_l", "knee_r", "ankle_r", "heel_r", "toe_r")
LINK = {name: i for i, name in enumerate(LINK_NAMES)}
JOINT = {name: i for i, name in enumerate(JOINT_NAMES)}
PARENT = tuple(-1 if row[1] is None else LINK[row[1]] for row in LINK_TABLE)
START = tuple(JOINT[row[2]] for row in LINK_TABLE)
END = tuple(JOINT[row[3]] for row in LINK_TABLE)
OFFSET = tuple(row[4] for row in LINK_TABLE)
SIGN = tuple(row[5] for row in LINK_TABLE)

# The flat foot (thesis 3.2: heel and toe links): the heel link points down and a little
# back from the ankle, the toe link runs forward along the ground.
HEEL_FLAT_DEG = 195.0
TOE_FLAT_DEG = 90.0
SIDES = ("l", "r")

# Relative link masses of a stick figure (the torso carries most of the weight).
DEFAULT_MASSES = {"pelvis": 12.0, "belly": 12.0, "chest": 14.0, "head": 8.0,
                  "upper_arm": 3.0, "lower_arm": 2.0, "thigh": 10.0, "shin": 5.0,
                  "heel": 1.0, "toe": 0.5}


def kind_of(link: str) -> str:
    """'thigh_l' -> 'thigh': the key under which left and right share a length or mass."""
    return link[:-2] if link[-2:] in ("_l", "_r") else link


@dataclass(frozen=True)
class Skeleton:
    """Link lengths and masses, in LINK_NAMES order."""

    lengths: tuple[float, ...]
    masses: tuple[float, ...]

    @classmethod
    def from_links(cls, links: Mapping[str, float],
                   masses: Mapping[str, float] | None = None) -> Skeleton:
        masses = {**DEFAULT_MASSES, **(masses or {})}
        return cls(tuple(float(links[kind_of(n)]) for n in LINK_NAMES),
                   tuple(float(masses[kind_of(n)]) for n in LINK_NAMES))

    def __post_init__(self) -> None:
        # Asked ~2.7 M times in the default test run (tcost22): the lengths by name and each
        # leg's sum, worked out once (the same sum, so the same float). Not fields: equality,
        # hashing and repr stay the two tuples'.
        by_name = dict(zip(LINK_NAMES, self.lengths, strict=True))
        object.__setattr__(self, "_by_name", by_name)
        object.__setattr__(self, "_legs", {side: by_name[f"thigh_{side}"] + by_name[f"shin_{side}"]
                                           for side in SIDES})

    def length(self, link: str) -> float:
        return self._by_name[link]             # type: ignore[attr-defined]

    def leg_length(self, side: str = "l") -> float:
        return self._legs[side]                # type: ignore[attr-defined]


def absolute_angles(relative: Sequence[float]) -> list[float]:
    """Relative link angles (the DOFs) to absolute angles, parents first."""
    out = [0.0] * len(LINK_NAMES)
    for i, rel in enumerate(relative):
        parent = PARENT[i]
        base = 0.0 if parent < 0 else out[parent]
        out[i] = base + OFFSET[i] + SIGN[i] * rel
    return out


def relative_angles(absolute: Sequence[float]) -> list[float]:
    """The inverse of absolute_angles."""
    out = [0.0] * len(LINK_NAMES)
    for i, ab in enumerate(absolute):
        parent = PARENT[i]
        base = 0.0 if parent < 0 else absolute[parent]
        out[i] = (ab - base - OFFSET[i]) * SIGN[i]
    return out


def joint_positions(skeleton: Skeleton, root: tuple[float, float],
                    absolute: Sequence[float]) -> np.ndarray:
    """Forward kinematics: the 17 joint positions (JOINT_NAMES order), world px, y up."""
    xs = [0.0] * len(JOINT_NAMES)
    ys = [0.0] * len(JOINT_NAMES)
    xs[0], ys[0] = float(root[0]), float(root[1])
    sin, cos = math.sin, math.cos
    for (start, end), length, ang in zip(_START_END, skeleton.lengths, absolute):
        rad = ang * _DEG            # math.radians' own factor: the same floats, fewer calls
        xs[end] = xs[start] + length * sin(rad)
        ys[end] = ys[start] + length * cos(rad)
    out = np.empty((len(JOINT_NAMES), 2))
    out[:, 0] = xs
    out[:, 1] = ys
    return out


_DEG = math.pi / 180.0
_START_END = tuple(zip(START, END))       # each link's two joints, in link order


@lru_cache(maxsize=64)
def _joint_weights(masses: tuple[float, ...]) -> np.ndarray:
    """Each joint's share of the mass: half of every link's that starts or ends there."""
    total = sum(masses)
    weights = np.zeros(len(JOINT_NAMES))
    for i, mass in enumerate(masses):
        weights[START[i]] += 0.5 * mass / total
        weights[END[i]] += 0.5 * mass / total
    weights.setflags(write=False)
    return weights


def centre_of_mass(skeleton: Skeleton, joints: np.ndarray) -> np.ndarray:
    """Mass-weighted mean of the link midpoints (each link's mass sits at its middle),
    as one weighted sum of the joints (the synthesis asks for it ~10 times a frame)."""
    return _joint_weights(skeleton.masses) @ np.asarray(joints, dtype=float)


def bone_lengths(joints: np.ndarray) -> np.ndarray:
    """Length of every link measured from joint positions (for checks and tests)."""
    return np.hypot(*(joints[list(END)] - joints[list(START)]).T)
