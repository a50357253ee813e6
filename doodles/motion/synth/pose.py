"""From a draft (interpolated keyframe, root, ankle targets) to a solved pose.

The keyframe drives every joint except legs with an ankle target, which the cosine-law IK
poses instead (thesis 4.3.2). Feet follow the keyframe's pitch channel (see keyframes.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from doodles.character.skeleton import (
    HEEL_FLAT_DEG,
    JOINT,
    LINK,
    TOE_FLAT_DEG,
    Skeleton,
    absolute_angles,
    centre_of_mass,
    joint_positions,
    relative_angles,
)
from doodles.motion.synth.ik import two_link_ik

SIDES = ("l", "r")
TOE_REST_DEG = TOE_FLAT_DEG - HEEL_FLAT_DEG     # toe link relative to the heel link, flat


def keyed_absolute(key: np.ndarray, spin_deg: float) -> list[float]:
    """Absolute link angles of a keyframe vector; the body turned by spin_deg (flips)."""
    rel = key.tolist()
    rel[LINK["pelvis"]] += spin_deg
    for side in SIDES:
        rel[LINK[f"heel_{side}"]] = 0.0
        rel[LINK[f"toe_{side}"]] = 0.0
    absolute = absolute_angles(rel)
    for side in SIDES:
        heel = HEEL_FLAT_DEG + key[LINK[f"heel_{side}"]] + spin_deg
        absolute[LINK[f"heel_{side}"]] = heel
        absolute[LINK[f"toe_{side}"]] = heel + TOE_REST_DEG + key[LINK[f"toe_{side}"]]
    return absolute


@dataclass
class Draft:
    """One frame being built by a state's behaviours."""

    skeleton: Skeleton
    key: np.ndarray
    spin: float = 0.0
    root: tuple[float, float] | None = None
    targets: dict[str, tuple[float, float]] = field(default_factory=dict)
    sites: dict[str, float] = field(default_factory=dict)     # feet planted this frame
    catch_sites: dict[str, float] = field(default_factory=dict)   # feet coming down, to here
    # free feet on a planned path from the ground to the ground (an arc, a catch): side ->
    # (from ankle x, its pitch, to ankle x, its pitch, progress 0..1), see contact.hold_low_feet
    guided: dict[str, tuple[float, float, float, float, float]] = field(default_factory=dict)
    held: set[str] = field(default_factory=set)     # free feet contact.hold_low_feet has seen
    # free feet's targets before contact.hold_low_feet moved them (the legs the next state
    # starts from, fsm.ControllerRun._unheld)
    unheld: dict[str, tuple[float, float]] = field(default_factory=dict)
    # free feet's targets before fsm.ControllerRun._free_in_range moved them out to where
    # the folded leg reaches (a tuck's lift is planned from its own target)
    unfolded: dict[str, tuple[float, float]] = field(default_factory=dict)
    tucked: set[str] = field(default_factory=set)   # feet behaviours.tuck lifted this frame
    tuck_root: tuple[float, float] | None = None    # ... the root their targets were set for
    carry_held_px: float = 0.0      # how much of a landing's carried fall free feet held back
    # arms a behaviour placed on or over the ground itself (the wheel's hands): contact.
    # clear_arms leaves them as placed
    placed_arms: set[str] = field(default_factory=set)
    _rel: np.ndarray | None = None

    def relative_joints(self) -> np.ndarray:
        """Joints of the keyframe pose with the root at the origin (legs as keyed)."""
        if self._rel is None:
            self._rel = joint_positions(self.skeleton, (0.0, 0.0),
                                        keyed_absolute(self.key, self.spin))
        return self._rel

    def set_key(self, link: int, value: float) -> None:
        """One keyed angle changed (a behaviour easing it): the key is copied, not shared,
        and the keyed pose is worked out again."""
        self.key = self.key.copy()
        self.key[link] = value
        self._rel = None

    def relative_com(self) -> np.ndarray:
        return centre_of_mass(self.skeleton, self.relative_joints())

    def relative(self, joint: str) -> np.ndarray:
        return self.relative_joints()[JOINT[joint]]


@dataclass(frozen=True)
class Pose:
    root: tuple[float, float]
    absolute: tuple[float, ...]
    joints: np.ndarray          # JOINT_NAMES order, world px (y up)
    key: np.ndarray             # the pose in keyframe channels (legs as solved)
    com: np.ndarray
    spin: float

    def joint(self, name: str) -> np.ndarray:
        return self.joints[JOINT[name]]


def solve(draft: Draft) -> Pose:
    """IK the targeted legs, run forward kinematics, measure the centre of mass."""
    skel = draft.skeleton
    root = draft.root if draft.root is not None else (0.0, 0.0)
    absolute = keyed_absolute(draft.key, draft.spin)
    for side, target in draft.targets.items():
        thigh, shin = two_link_ik(root, target, skel.length(f"thigh_{side}"),
                                  skel.length(f"shin_{side}"))
        absolute[LINK[f"thigh_{side}"]] = thigh
        absolute[LINK[f"shin_{side}"]] = shin
    joints = joint_positions(skel, root, absolute)
    key = draft.key.copy()
    rel = relative_angles(absolute)
    for side in draft.targets:
        for link in (f"thigh_{side}", f"shin_{side}"):
            keyed = key[LINK[link]]       # the IK angle nearest the keyed one, not wrapped
            key[LINK[link]] = keyed + (rel[LINK[link]] - keyed + 180.0) % 360.0 - 180.0
    return Pose(root, tuple(absolute), joints, key, centre_of_mass(skel, joints), draft.spin)


def foot_points(skeleton: Skeleton, side: str, ankle: tuple[float, float],
                pitch_deg: float, spin_deg: float = 0.0) -> tuple[tuple[float, float], ...]:
    """Heel and toe points of a foot hanging from an ankle with the given pitch."""
    heel_abs = math.radians(HEEL_FLAT_DEG + pitch_deg + spin_deg)
    toe_abs = heel_abs + math.radians(TOE_REST_DEG)
    lh, lt = skeleton.length(f"heel_{side}"), skeleton.length(f"toe_{side}")
    heel = (ankle[0] + lh * math.sin(heel_abs), ankle[1] + lh * math.cos(heel_abs))
    toe = (heel[0] + lt * math.sin(toe_abs), heel[1] + lt * math.cos(toe_abs))
    return heel, toe
