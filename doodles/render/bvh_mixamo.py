"""Retarget-ready BVH: the character's motion on a Mixamo / HumanIK named skeleton (issue 18).

`export --skeleton mixamo` (the default) writes this; `--skeleton native` writes bvh.py's
own 16 links. The joints are named as Mixamo and MotionBuilder's HumanIK name them, so
Blender's retargeters (Rokoko, Auto-Rig Pro), Mixamo and HumanIK map them by themselves:

    Hips > Spine > Spine1 > Spine2 > Neck > Head (End Site HeadTop_End)
                            Spine2 > LeftShoulder > LeftArm > LeftForeArm > LeftHand
                            Spine2 > RightShoulder > ... (the same)
    Hips > LeftUpLeg > LeftLeg > LeftFoot > LeftToeBase (End Site LeftToe_End)
    Hips > RightUpLeg > ... (the same)

Our links: Hips is the pelvis link (hip up to belly), Spine the belly, Spine1 the chest,
Head the head link, LeftArm / LeftForeArm the upper and lower arm, LeftUpLeg / LeftLeg the
thigh and shin, LeftFoot the heel link (ankle to heel), LeftToeBase the toe link (heel to
toe). Spine2, Neck, the shoulders and the hands are joints our character has no link for:
Spine2, Neck and Head start at the neck joint, the shoulders at the neck (in 3D the shoulder
runs out sideways to the 3D character's shoulder point, doodles/world/place3d.py), the hand
is a zero-length joint at the hand. In 2D the left and right limbs share the body's plane
(no hip or shoulder width); in 3D they are as wide apart as the 3D character's.

Axes and unit: Y up, the character faces +Z, its left is +X (right-handed), centimetres.
Rest pose (every rotation channel 0, the HIERARCHY offsets): a T-pose, standing straight,
arms straight out to the sides, legs down, feet flat, toes forward. Frame 0 of MOTION is
that T-pose, standing on the ground under the first frame's hip; the motion is frames 1..N
(Blender: frames 2..N+1 when imported at frame 1).

Where: 2D, as bvh.py (the leg 90 cm, the origin on the ground under the first frame's
hip; the scene's forward +x is +Z). 3D, the world itself: BVH = world metres x 100 (X, Y,
Z unchanged), and the root's Yrotation is the heading: a world heading h (atan2(z, x) of
the facing, `heading_deg` of `simulate --json`) is Yrotation = 90 - h degrees.

Channels: the root has Xposition Yposition Zposition and every joint three rotations, in
an order per joint chosen so that its middle angle stays 0 for our motions (no gimbal
lock, one angle moving per joint): Hips Y Z X (heading, then pitch), the spine, legs, head
and feet Z Y X (they bend about X), the upper arms X Y Z (down from the T-pose about Z,
then the swing about X), the forearms Z X Y (the elbow bends about Y in the T-pose's
frame). Angles are unwrapped over time (a flip keeps turning past 180 degrees). Each
rotation is worked out from the frame's joint positions, so the file reproduces them
exactly (doodles/render/bvh_check.py reads it back). No pygame here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.character.skeleton import HEEL_FLAT_DEG, TOE_FLAT_DEG, Skeleton
from doodles.render.bvh import DECIMALS, BvhMapping, write_channel_rows
from doodles.render.progress import Progress

AXES = "XYZ"


@dataclass(frozen=True)
class MixamoJoint:
    """One BVH joint: where its head is (our joint), which of our links turns it (None:
    it turns with its parent), which way that link points at rest, its End Site."""

    name: str
    parent: str | None
    head: str                 # our joint (3D names: hip_l, shoulder_l are the side points)
    link: tuple[str, str] | None     # our link as (start joint, end joint)
    rest: str                 # "up", "down", "heel", "toe", "+x", "-x" (the T-pose)
    order: str                # rotation channel order, e.g. "ZYX": R = Rz @ Ry @ Rx
    end: str | None = None    # End Site: (its name, our joint at it) via END_SITES


def _side(side: str, name: str) -> tuple[MixamoJoint, ...]:
    s = side[0].lower()
    arm = "+x" if s == "l" else "-x"
    return (
        MixamoJoint(f"{side}Shoulder", "Spine2", "neck", None, arm, "ZXY"),
        MixamoJoint(f"{side}Arm", f"{side}Shoulder", f"shoulder_{s}",
                    (f"shoulder_{s}", f"elbow_{s}"), arm, "XYZ"),
        MixamoJoint(f"{side}ForeArm", f"{side}Arm", f"elbow_{s}", (f"elbow_{s}", f"hand_{s}"),
                    arm, "ZXY"),
        MixamoJoint(f"{side}Hand", f"{side}ForeArm", f"hand_{s}", None, arm, "ZXY",
                    end=f"hand_{s}"),
    ) if name == "arm" else (
        MixamoJoint(f"{side}UpLeg", "Hips", f"hip_{s}", (f"hip_{s}", f"knee_{s}"), "down", "ZYX"),
        MixamoJoint(f"{side}Leg", f"{side}UpLeg", f"knee_{s}", (f"knee_{s}", f"ankle_{s}"),
                    "down", "ZYX"),
        MixamoJoint(f"{side}Foot", f"{side}Leg", f"ankle_{s}", (f"ankle_{s}", f"heel_{s}"),
                    "heel", "ZYX"),
        MixamoJoint(f"{side}ToeBase", f"{side}Foot", f"heel_{s}", (f"heel_{s}", f"toe_{s}"),
                    "toe", "ZYX", end=f"toe_{s}"),
    )


# Hierarchy order (depth first), as the file lists them.
MIXAMO_JOINTS: tuple[MixamoJoint, ...] = (
    MixamoJoint("Hips", None, "pelvis", ("pelvis", "belly"), "up", "YZX"),
    MixamoJoint("Spine", "Hips", "belly", ("belly", "chest"), "up", "ZYX"),
    MixamoJoint("Spine1", "Spine", "chest", ("chest", "neck"), "up", "ZYX"),
    MixamoJoint("Spine2", "Spine1", "neck", None, "up", "ZYX"),
    MixamoJoint("Neck", "Spine2", "neck", None, "up", "ZYX"),
    MixamoJoint("Head", "Neck", "neck", ("neck", "head"), "up", "ZYX", end="head"),
    *_side("Left", "arm"), *_side("Right", "arm"),
    *_side("Left", "leg"), *_side("Right", "leg"),
)
MIXAMO_NAMES: tuple[str, ...] = tuple(j.name for j in MIXAMO_JOINTS)
END_SITE_NAMES = {"Head": "HeadTop_End", "LeftHand": "LeftHandEnd", "RightHand": "RightHandEnd",
                  "LeftToeBase": "LeftToe_End", "RightToeBase": "RightToe_End"}
REST_DEG = {"up": 0.0, "down": 180.0, "heel": HEEL_FLAT_DEG, "toe": TOE_FLAT_DEG}
_INDEX = {j.name: i for i, j in enumerate(MIXAMO_JOINTS)}
PARENTS = tuple(-1 if j.parent is None else _INDEX[j.parent] for j in MIXAMO_JOINTS)


# --- rotations ---------------------------------------------------------------------------

def axis_rotation(axis: str, degrees: float) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "X":
        return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "Y":
        return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def euler_of(matrix: np.ndarray, order: str) -> tuple[float, float, float]:
    """(a, b, c) degrees with matrix = R_order[0](a) @ R_order[1](b) @ R_order[2](c), the
    middle angle in [-90, 90] (BVH: the channels applied in their listed order)."""
    i, j, k = (AXES.index(a) for a in order)
    s = 1.0 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    b = math.asin(max(-1.0, min(1.0, s * matrix[i, k])))
    a = math.atan2(-s * matrix[j, k], matrix[k, k])
    c = math.atan2(-s * matrix[i, j], matrix[i, i])
    return math.degrees(a), math.degrees(b), math.degrees(c)


def _near(value: float, previous: float) -> float:
    return value + 360.0 * round((previous - value) / 360.0)


def continuous_euler(matrix: np.ndarray, order: str,
                     previous: Sequence[float] | None) -> tuple[float, float, float]:
    """The Euler angles of matrix nearest the previous frame's (both solutions, each angle
    moved by whole turns), so an angle keeps turning past 180 and never flips branch."""
    a, b, c = euler_of(matrix, order)
    if previous is None:
        return a, b, c
    best, gap = (a, b, c), math.inf
    for cand in ((a, b, c), (a + 180.0, 180.0 - b, c + 180.0)):
        near = (_near(cand[0], previous[0]), _near(cand[1], previous[1]),
                _near(cand[2], previous[2]))
        d = sum(abs(v - p) for v, p in zip(near, previous, strict=True))
        if d < gap:
            best, gap = near, d
    return best


def _rest_direction(rest: str) -> np.ndarray:
    if rest in ("+x", "-x"):
        return np.array([1.0 if rest == "+x" else -1.0, 0.0, 0.0])
    a = math.radians(REST_DEG[rest])
    return np.array([0.0, math.cos(a), math.sin(a)])       # (lateral, up, forward)


# --- poses ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class BodyPose:
    """One frame in BVH space: our joints (cm; hip_l/r and shoulder_l/r included) and the
    heading as the root's Yrotation (degrees; 0 faces +Z)."""

    joints: Mapping[str, np.ndarray]
    yaw_deg: float


def pose_2d(joints_px: Mapping[str, Sequence[float]], mapping: BvhMapping) -> BodyPose:
    """A 2D frame (screen px, y down): forward +x is +Z, up is Y, no side offsets."""
    out = {}
    for name, point in joints_px.items():
        forward, up = mapping.to_bvh(point)
        out[name] = np.array([0.0, up, forward])
    for s in ("l", "r"):
        out[f"hip_{s}"], out[f"shoulder_{s}"] = out["pelvis"], out["neck"]
    return BodyPose(out, 0.0)


def pose_3d(joints_m: Mapping[str, Sequence[float]], heading_deg: float) -> BodyPose:
    """A 3D frame (world metres, y up): x 100, the heading h as Yrotation 90 - h."""
    return BodyPose({k: np.asarray(v, dtype=float) * 100.0 for k, v in joints_m.items()},
                    90.0 - heading_deg)


def world_rotations(pose: BodyPose) -> list[np.ndarray]:
    """Each joint's rotation from the T-pose (BVH space), from its link's direction: the
    heading, then the link's turn about the body's side axis (X) in the body's plane."""
    heading = axis_rotation("Y", pose.yaw_deg)
    out: list[np.ndarray] = []
    for joint, parent in zip(MIXAMO_JOINTS, PARENTS, strict=True):
        if joint.link is None:
            out.append(out[parent] if parent >= 0 else heading)
            continue
        d = heading.T @ (pose.joints[joint.link[1]] - pose.joints[joint.link[0]])
        angle = math.degrees(math.atan2(d[2], d[1]))        # 0 up, 90 forward
        if joint.rest in ("+x", "-x"):                      # out sideways -> down -> swing
            down = axis_rotation("Z", -90.0 if joint.rest == "+x" else 90.0)
            out.append(heading @ axis_rotation("X", angle - 180.0) @ down)
        else:
            out.append(heading @ axis_rotation("X", angle - REST_DEG[joint.rest]))
    return out


def channel_rows(poses: Sequence[BodyPose]) -> np.ndarray:
    """(1 + frames, 3 + 3 * joints): frame 0 the T-pose, then the poses."""
    rows = np.zeros((len(poses) + 1, 3 + 3 * len(MIXAMO_JOINTS)))
    previous: list[tuple[float, float, float] | None] = [None] * len(MIXAMO_JOINTS)
    for k, pose in enumerate(poses, 1):
        rotations = world_rotations(pose)
        rows[k, 0:3] = pose.joints["pelvis"]
        for n, (joint, parent) in enumerate(zip(MIXAMO_JOINTS, PARENTS, strict=True)):
            local = rotations[n] if parent < 0 else rotations[parent].T @ rotations[n]
            previous[n] = continuous_euler(local, joint.order, previous[n])
            rows[k, 3 + 3 * n:6 + 3 * n] = previous[n]
    if poses:
        first = poses[0].joints["pelvis"]
        rows[0, 0:3] = (first[0], 0.0, first[2])
    return rows


def rest_positions(skeleton: Skeleton, scale: float, widths_cm: tuple[float, float]
                   ) -> dict[str, np.ndarray]:
    """Our joints in the T-pose (cm), the hip at the origin; widths: (hip, shoulder) half
    widths, 0 in 2D."""
    hip_w, shoulder_w = widths_cm
    p: dict[str, np.ndarray] = {"pelvis": np.zeros(3)}

    def length(link: str) -> float:
        return skeleton.length(link) * scale

    p["belly"] = p["pelvis"] + length("pelvis") * _rest_direction("up")
    p["chest"] = p["belly"] + length("belly") * _rest_direction("up")
    p["neck"] = p["chest"] + length("chest") * _rest_direction("up")
    p["head"] = p["neck"] + length("head") * _rest_direction("up")
    for s, sign in (("l", 1.0), ("r", -1.0)):
        out = _rest_direction("+x" if s == "l" else "-x")
        p[f"shoulder_{s}"] = p["neck"] + np.array([sign * shoulder_w, 0.0, 0.0])
        p[f"elbow_{s}"] = p[f"shoulder_{s}"] + length(f"upper_arm_{s}") * out
        p[f"hand_{s}"] = p[f"elbow_{s}"] + length(f"lower_arm_{s}") * out
        p[f"hip_{s}"] = np.array([sign * hip_w, 0.0, 0.0])
        p[f"knee_{s}"] = p[f"hip_{s}"] + length(f"thigh_{s}") * _rest_direction("down")
        p[f"ankle_{s}"] = p[f"knee_{s}"] + length(f"shin_{s}") * _rest_direction("down")
        p[f"heel_{s}"] = p[f"ankle_{s}"] + length(f"heel_{s}") * _rest_direction("heel")
        p[f"toe_{s}"] = p[f"heel_{s}"] + length(f"toe_{s}") * _rest_direction("toe")
    return p


def standing_height(rest: Mapping[str, np.ndarray]) -> float:
    """The hip's height over the ground in the T-pose (the lowest foot point on it)."""
    return -min(float(rest[f"{j}_l"][1]) for j in ("heel", "toe", "ankle"))


def hierarchy_text(rest: Mapping[str, np.ndarray]) -> list[str]:
    lines = ["HIERARCHY"]

    def fmt(vec) -> str:
        return " ".join(f"{v:.{DECIMALS}f}" for v in vec)

    children = {j.name: [c for c in MIXAMO_JOINTS if c.parent == j.name] for j in MIXAMO_JOINTS}

    def visit(joint: MixamoJoint, depth: int) -> None:
        pad = "\t" * depth
        parent_head = rest[joint.head] if joint.parent is None \
            else rest[MIXAMO_JOINTS[_INDEX[joint.parent]].head]
        channels = [f"{axis}rotation" for axis in joint.order]
        if joint.parent is None:
            channels = ["Xposition", "Yposition", "Zposition", *channels]
        lines.extend([f"{pad}{'ROOT' if joint.parent is None else 'JOINT'} {joint.name}",
                      f"{pad}{{", f"{pad}\tOFFSET {fmt(rest[joint.head] - parent_head)}",
                      f"{pad}\tCHANNELS {len(channels)} {' '.join(channels)}"])
        for child in children[joint.name]:
            visit(child, depth + 1)
        if joint.end is not None:
            lines.extend([f"{pad}\tEnd Site", f"{pad}\t{{",
                          f"{pad}\t\tOFFSET {fmt(rest[joint.end] - rest[joint.head])}",
                          f"{pad}\t}}"])
        lines.append(f"{pad}}}")
    visit(MIXAMO_JOINTS[0], 0)
    return lines


def write_mixamo_bvh(poses: Sequence[BodyPose], skeleton: Skeleton, scale: float,
                     widths_cm: tuple[float, float], out_path, fps: float,
                     progress: Progress | None = None) -> int:
    """Write the poses (atomically) with the T-pose as frame 0; returns the motion's frames
    (the file holds one more). scale: cm per px of the skeleton's lengths."""
    if not poses:
        raise ValueError("no frames to write")
    rest = rest_positions(skeleton, scale, widths_cm)
    rows = channel_rows(poses)
    rows[0, 1] = standing_height(rest)
    write_channel_rows(hierarchy_text(rest), rows, out_path, fps, progress)
    return len(poses)
