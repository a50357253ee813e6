"""BVH (Biovision Hierarchy) export of the character's motion, for Blender and other tools.

The hierarchy is the 16-link skeleton (doodles/character/skeleton.py): one BVH joint per
link, named after it, placed at the link's start joint; the ROOT is the `pelvis` link at
the hip joint with six channels (Xposition Yposition Zposition Zrotation Xrotation
Yrotation), every other joint has the three rotation channels. Links without children
(head, lower arms, toes) end in an End Site at the link's end.

Axes and unit (README.md, "BVH export"): the 2D scene lies in the XY plane, X to the right
(the way the character faces), Y up, Z towards the viewer; everything is in centimetres,
scaled so that the character's leg (thigh + shin) is LEG_CM long. The origin is on the
ground under the character's hip in the first frame. The rest pose (all channels zero)
stands straight: torso and head up, arms and legs down, feet flat, toes forward.

2D links turn only about Z, so the X and Y rotations are always 0. Angles come from the
frames' joint positions (atan2 of each link), so any pose the synthesis makes is exported
exactly; they are unwrapped over time, so a flip's spin keeps turning past 180 degrees
instead of jumping back. No pygame here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from doodles.character.skeleton import (
    END,
    HEEL_FLAT_DEG,
    JOINT_NAMES,
    LINK_NAMES,
    PARENT,
    START,
    TOE_FLAT_DEG,
    Skeleton,
    joint_positions,
)
from doodles.io.atomic import atomic_writer
from doodles.render.progress import Progress

LEG_CM = 90.0            # the character's leg (thigh + shin) in the BVH, centimetres
ROOT_CHANNELS = ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
JOINT_CHANNELS = ("Zrotation", "Xrotation", "Yrotation")
DECIMALS = 6


def rest_angle(link: str) -> float:
    """The link's absolute angle (skeleton.py convention) when every channel is zero."""
    kind = link[:-2] if link[-2:] in ("_l", "_r") else link
    if kind in ("pelvis", "belly", "chest", "head"):
        return 0.0                          # straight up
    if kind == "heel":
        return HEEL_FLAT_DEG
    if kind == "toe":
        return TOE_FLAT_DEG
    return 180.0                            # arms and legs hang straight down


REST_DEG = tuple(rest_angle(link) for link in LINK_NAMES)
CHILDREN = tuple(tuple(j for j, p in enumerate(PARENT) if p == i) for i in range(len(LINK_NAMES)))


@dataclass(frozen=True)
class BvhMapping:
    """Screen px (y down) to BVH cm (y up): X = (x - origin_x) * cm_per_px, and
    Y = (origin_y - y) * cm_per_px."""

    origin_px: tuple[float, float]
    cm_per_px: float

    def to_bvh(self, point: Sequence[float]) -> tuple[float, float]:
        return ((point[0] - self.origin_px[0]) * self.cm_per_px,
                (self.origin_px[1] - point[1]) * self.cm_per_px)

    def to_screen(self, point: Sequence[float]) -> tuple[float, float]:
        return (point[0] / self.cm_per_px + self.origin_px[0],
                self.origin_px[1] - point[1] / self.cm_per_px)


def mapping_for(frames: Sequence, skeleton: Skeleton, ground_y_at) -> BvhMapping:
    """Origin on the ground under the first frame's hip; the leg LEG_CM long."""
    hip_x = float(frames[0].joints["pelvis"][0]) if frames else 0.0
    return BvhMapping((hip_x, float(ground_y_at(hip_x))), LEG_CM / skeleton.leg_length("l"))


def absolute_link_angles(joints: Mapping[str, Sequence[float]]) -> np.ndarray:
    """Each link's absolute angle (degrees, 0 up, 90 forward) from screen joint positions."""
    pts = np.array([joints[name] for name in JOINT_NAMES], dtype=float)
    d = pts[list(END)] - pts[list(START)]
    return np.degrees(np.arctan2(d[:, 0], -d[:, 1]))          # screen y down: world dy = -dy


def local_rotations(frames: Sequence) -> np.ndarray:
    """(frames, links) BVH Z rotations: each link's turn from rest relative to its parent's,
    counter-clockwise positive (skeleton angles grow clockwise), unwrapped over time."""
    absolute = np.array([absolute_link_angles(f.joints) for f in frames])
    absolute = absolute.reshape(-1, len(LINK_NAMES))
    turned = absolute - np.asarray(REST_DEG)
    parent_turn = np.zeros_like(turned)
    for i, parent in enumerate(PARENT):
        if parent >= 0:
            parent_turn[:, i] = turned[:, parent]
    local = -(turned - parent_turn)
    local = (local + 180.0) % 360.0 - 180.0                  # first frame in [-180, 180)
    return np.unwrap(local, axis=0, period=360.0) if len(local) else local


def channel_table(frames: Sequence, mapping: BvhMapping) -> np.ndarray:
    """(frames, 6 + 3 * 15): the MOTION section's numbers in hierarchy order."""
    rotations = local_rotations(frames)
    rows = np.zeros((len(frames), 6 + 3 * (len(LINK_NAMES) - 1)))
    for k, frame in enumerate(frames):
        rows[k, 0:2] = mapping.to_bvh(frame.joints["pelvis"])
    for column, link in zip(channel_columns(), hierarchy_order(), strict=True):
        rows[:, column] = rotations[:, link]
    return rows


def hierarchy_order() -> list[int]:
    """Links depth first from the root, children in skeleton order (the file's order)."""
    order: list[int] = []

    def visit(i: int) -> None:
        order.append(i)
        for child in CHILDREN[i]:
            visit(child)
    visit(0)
    return order


def channel_columns() -> list[int]:
    """The Zrotation column of each link, in hierarchy order."""
    return [3] + [6 + 3 * n for n in range(len(LINK_NAMES) - 1)]


def hierarchy_text(skeleton: Skeleton, cm_per_px: float) -> list[str]:
    """The HIERARCHY section: offsets from the rest pose, in centimetres."""
    rest = joint_positions(skeleton, (0.0, 0.0), REST_DEG) * cm_per_px
    lines = ["HIERARCHY"]

    def fmt(vec) -> str:
        return " ".join(f"{v:.{DECIMALS}f}" for v in (vec[0], vec[1], 0.0))

    def visit(i: int, depth: int) -> None:
        pad = "\t" * depth
        parent = PARENT[i]
        offset = rest[START[i]] - (rest[START[parent]] if parent >= 0 else rest[START[i]])
        head = "ROOT" if parent < 0 else "JOINT"
        channels = ROOT_CHANNELS if parent < 0 else JOINT_CHANNELS
        lines.extend([f"{pad}{head} {LINK_NAMES[i]}", f"{pad}{{",
                      f"{pad}\tOFFSET {fmt(offset)}",
                      f"{pad}\tCHANNELS {len(channels)} {' '.join(channels)}"])
        for child in CHILDREN[i]:
            visit(child, depth + 1)
        if not CHILDREN[i]:
            lines.extend([f"{pad}\tEnd Site", f"{pad}\t{{",
                          f"{pad}\t\tOFFSET {fmt(rest[END[i]] - rest[START[i]])}", f"{pad}\t}}"])
        lines.append(f"{pad}}}")
    visit(0, 0)
    return lines


def write_bvh(frames: Sequence, skeleton: Skeleton, out_path: str | Path, fps: float,
              mapping: BvhMapping, progress: Progress | None = None) -> int:
    """Write the frames as a BVH file (atomically); returns the number of frames."""
    if not frames:
        raise ValueError("no frames to write")
    write_channel_rows(hierarchy_text(skeleton, mapping.cm_per_px),
                       channel_table(frames, mapping), out_path, fps, progress)
    return len(frames)


def write_channel_rows(hierarchy: Sequence[str], table: np.ndarray, out_path: str | Path,
                       fps: float, progress: Progress | None = None) -> None:
    """A HIERARCHY section and its MOTION rows into one file, whole or not at all
    (doodles/io/atomic.py); shared by both skeletons (bvh_mixamo.py)."""
    if not fps > 0 or not math.isfinite(fps):
        raise ValueError("fps must be a positive number")
    with atomic_writer(out_path) as out:
        out.write("\n".join(hierarchy) + "\n")
        out.write(f"MOTION\nFrames: {len(table)}\nFrame Time: {1.0 / fps:.{DECIMALS + 2}f}\n")
        for k, row in enumerate(table):
            out.write(" ".join(f"{v:.{DECIMALS}f}" for v in row) + "\n")
            if progress is not None and (k % 16 == 15 or k == len(table) - 1):
                progress((k + 1) / len(table))
