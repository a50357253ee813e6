"""Reading a BVH file back and posing it by forward kinematics, to check an export.

A small, general reader (any channel order, 3D rotations, End Sites), independent of the
writer in bvh.py: it knows nothing of the 2D skeleton. `bvh_joint_positions` maps its
result back onto the skeleton's joints (screen px), so a test or tool can compare an
exported file with the frames it came from; `mixamo_joint_positions` does the same for the
Mixamo-named skeleton (bvh_mixamo.py). No pygame here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from doodles.character.skeleton import END, JOINT_NAMES, LINK_NAMES, START


@dataclass
class BvhJoint:
    name: str
    parent: int                      # index into BvhFile.joints; -1 for the ROOT
    offset: np.ndarray
    channels: tuple[str, ...]
    end_site: np.ndarray | None = None
    first_column: int = 0


@dataclass
class BvhFile:
    joints: list[BvhJoint] = field(default_factory=list)
    frame_time: float = 0.0
    frames: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))

    def index(self, name: str) -> int:
        return next(i for i, j in enumerate(self.joints) if j.name == name)


def parse_bvh(text: str) -> BvhFile:
    """HIERARCHY and MOTION sections into joints and a (frames, channels) array."""
    tokens = text.split()
    out, pos, column, in_end = BvhFile(), 0, 0, False
    stack: list[int] = []
    while tokens[pos] != "MOTION":
        word = tokens[pos]
        if word in ("ROOT", "JOINT"):
            parent = stack[-1] if stack else -1
            out.joints.append(BvhJoint(tokens[pos + 1], parent, np.zeros(3), ()))
            pos += 2
        elif word == "End":
            in_end, pos = True, pos + 2
        elif word == "{":
            stack.append(len(out.joints) - 1) if not in_end else None
            pos += 1
        elif word == "}":
            if in_end:
                in_end = False
            else:
                stack.pop()
            pos += 1
        elif word == "OFFSET":
            vec = np.array([float(v) for v in tokens[pos + 1:pos + 4]])
            if in_end:
                out.joints[-1].end_site = vec
            else:
                out.joints[-1].offset = vec
            pos += 4
        elif word == "CHANNELS":
            count = int(tokens[pos + 1])
            joint = out.joints[-1]
            joint.channels = tuple(tokens[pos + 2:pos + 2 + count])
            joint.first_column, column = column, column + count
            pos += 2 + count
        else:
            pos += 1                                     # HIERARCHY
    count = int(tokens[pos + 2])                         # MOTION Frames: N Frame Time: T
    out.frame_time = float(tokens[pos + 5])
    values = np.array([float(v) for v in tokens[pos + 6:]])
    out.frames = values.reshape(count, column) if count else np.zeros((0, column))
    return out


def read_bvh(path: str | Path) -> BvhFile:
    return parse_bvh(Path(path).read_text(encoding="ascii"))


def _axis_rotation(axis: str, degrees: float) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "X":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "Y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def world_positions(bvh: BvhFile, frame: int) -> dict[str, np.ndarray]:
    """Every joint's head, and '<name>.end' for End Sites, in the file's units."""
    rotations: list[np.ndarray] = []
    out: dict[str, np.ndarray] = {}
    row = bvh.frames[frame]
    for joint in bvh.joints:
        local_r, local_t = np.eye(3), joint.offset.copy()
        for k, channel in enumerate(joint.channels):
            value = row[joint.first_column + k]
            if channel.endswith("position"):
                local_t["XYZ".index(channel[0])] += value
            else:                                        # BVH: rotations applied in order
                local_r = local_r @ _axis_rotation(channel[0], value)
        if joint.parent < 0:
            head, rot = local_t, local_r
        else:
            parent = bvh.joints[joint.parent]
            head = out[parent.name] + rotations[joint.parent] @ local_t
            rot = rotations[joint.parent] @ local_r
        rotations.append(rot)
        out[joint.name] = head
        if joint.end_site is not None:
            out[joint.name + ".end"] = head + rot @ joint.end_site
    return out


def bvh_joint_positions(bvh: BvhFile, frame: int, mapping) -> dict[str, tuple[float, float]]:
    """The skeleton's joints (screen px) posed by the file: a link's BVH joint is its start
    joint, an End Site its end. `mapping` is the export's BvhMapping."""
    world = world_positions(bvh, frame)
    joints: dict[str, tuple[float, float]] = {}
    for i, link in enumerate(LINK_NAMES):
        joints[JOINT_NAMES[START[i]]] = mapping.to_screen(world[link][:2])
        if link + ".end" in world:
            joints[JOINT_NAMES[END[i]]] = mapping.to_screen(world[link + ".end"][:2])
    return joints


def mixamo_joint_positions(bvh: BvhFile, frame: int) -> dict[str, np.ndarray]:
    """Our joints (BVH cm; hip_l/r and shoulder_l/r too) posed by a Mixamo-named file
    (doodles/render/bvh_mixamo.py): each BVH joint's head is one of our joints, an End
    Site another. Where several BVH joints share a head (the neck) the first names it."""
    from doodles.render.bvh_mixamo import MIXAMO_JOINTS
    world = world_positions(bvh, frame)
    joints: dict[str, np.ndarray] = {}
    for joint in MIXAMO_JOINTS:
        joints.setdefault(joint.head, world[joint.name])
        if joint.end is not None:
            joints.setdefault(joint.end, world[joint.name + ".end"])
    return joints
