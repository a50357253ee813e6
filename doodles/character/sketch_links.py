"""From recognised parts to the 16-link character file (thesis 3.2, "Character Sketching").

"The body is automatically subdivided into three separate links and the foot is also
automatically subdivided into heel and toes ... assuming that the toes are 15% of the
length of the foot. Links belonging to the arm or leg are mirrored to create the second
arm and leg" (thesis 3.2). Link lengths are the drawing's. The skeleton's foot
(doodles/character/skeleton.py) is an ankle-to-heel link and a heel-to-toe-tip link along
the sole, so the drawn foot gives their lengths by the ankle's height over the sole and
the sole's length, and the 15 % is where its stroke is cut: the front 15 % of the foot is
drawn by the toe link, the rest by the heel link.

Each link's drawing is the child's stroke expressed in the link's own frame, in units of
the link's length: a point p becomes (along, across) = ((p - start) . u, (p - start) . v)
/ length, u the unit vector start -> end and v = (-u_y, u_x) (screen px, y down). The
renderer puts it back with the animated joints, so the drawing is carried and turned by
its bone.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from doodles.character.skeleton import DEFAULT_MASSES, HEEL_FLAT_DEG
from doodles.character.strokebox import fractions_along, resample

TOE_SHARE = 0.15            # thesis 3.2: "the toes are 15% of the length of the foot"
MIN_ANKLE_RATIO = 0.12      # the ankle is at least this share of the foot above the sole
MIN_TOE_RATIO = 0.3         # the sole reaches at least this share of the foot ahead of the heel
STANDING_PX = (140.0, 380.0)  # a drawn character is scaled into this standing height
POINT_SPACING_PX = 4.0      # the strokes are kept with points this far apart
# characters/default.yaml's lengths: masses scale with length from its masses
REFERENCE_LINKS = {"pelvis": 28, "belly": 28, "chest": 30, "head": 34, "upper_arm": 42,
                   "lower_arm": 40, "thigh": 56, "shin": 56, "heel": 12, "toe": 14}
DRAWING_STYLE = {"colour": [40, 40, 60], "far_colour": [120, 120, 150], "width_px": 3,
                 "head_radius_ratio": 0.42}
# link kind -> (start joint, end joint) in the drawn pose
LINK_JOINTS = {"pelvis": ("pelvis", "belly"), "belly": ("belly", "chest"),
               "chest": ("chest", "neck"), "head": ("neck", "head"),
               "upper_arm": ("neck", "elbow"), "lower_arm": ("elbow", "hand"),
               "thigh": ("pelvis", "knee"), "shin": ("knee", "ankle"),
               "heel": ("ankle", "heel"), "toe": ("heel", "toe")}

Point = np.ndarray


def _unit(v: np.ndarray) -> np.ndarray:
    return v / max(float(np.linalg.norm(v)), 1e-9)


def foot_frame(foot: np.ndarray, ankle: Point) -> tuple[np.ndarray, np.ndarray, bool]:
    """The foot's forward unit axis, its downward normal, and whether it points right."""
    axis = _unit(np.linalg.eigh(np.cov((foot - foot.mean(axis=0)).T))[1][:, 1])
    ahead = (foot - ankle) @ axis
    if ahead.max() < -ahead.min():         # the toes are the far end from the ankle
        axis = -axis
    normal = np.array([-axis[1], axis[0]])
    if normal[1] < 0:
        normal = -normal
    return axis, normal, bool(axis[0] >= 0)


def foot_joints(foot: np.ndarray, ankle: Point) -> tuple[Point, Point, Point]:
    """Heel and toe-tip joints of the skeleton's flat foot fitted to the drawn foot, and
    the back end of the foot (where the toe share is measured from)."""
    axis, normal, _ = foot_frame(foot, ankle)
    length = float(np.ptp(foot @ axis))
    height = max(float(((foot - ankle) @ normal).max()), MIN_ANKLE_RATIO * length)
    back_tan = math.tan(math.radians(HEEL_FLAT_DEG - 180.0))   # the heel link leans back
    heel = ankle + height * normal - height * back_tan * axis
    ahead = max(float(((foot - ankle) @ axis).max()), MIN_TOE_RATIO * length - height * back_tan)
    toe = ankle + height * normal + ahead * axis
    back = ankle + float(((foot - ankle) @ axis).min()) * axis
    return heel, toe, back


def full_joints(points: dict[str, np.ndarray], drawn: dict[str, tuple[float, float]]) -> dict:
    """Every skeleton joint of the drawn pose (screen px): the drawn ones plus crown,
    belly, chest (the body in thirds), heel and toe."""
    j = {k: np.asarray(v, dtype=float) for k, v in drawn.items()}
    hip, neck = j["pelvis"], j["neck"]
    j["belly"], j["chest"] = hip + (neck - hip) / 3, hip + 2 * (neck - hip) / 3
    head = points["head"]
    up = _unit(head.mean(axis=0) - neck)
    j["head"] = neck + float(((head - neck) @ up).max()) * up
    j["heel"], j["toe"], j["foot_back"] = foot_joints(points["foot"], j["ankle"])
    return j


def link_of_points(part: str, pts: np.ndarray, joints: dict) -> list[str]:
    """Which link draws each point of a part's stroke (the body in thirds, the foot 85/15)."""
    if part == "body":
        frac = fractions_along(pts, joints["pelvis"], joints["neck"])
        return ["pelvis" if f < 1 / 3 else "belly" if f < 2 / 3 else "chest" for f in frac]
    if part == "foot":
        frac = fractions_along(pts, joints["foot_back"], joints["toe"])
        return ["toe" if f >= 1 - TOE_SHARE else "heel" for f in frac]
    return [part] * len(pts)


def runs(labels: Sequence[str]) -> list[tuple[str, int, int]]:
    """(label, first, last) of each run of equal labels; each run overlaps the next by one
    point so that the pieces of a stroke still meet."""
    out, start = [], 0
    for i in range(1, len(labels) + 1):
        if i == len(labels) or labels[i] != labels[start]:
            out.append((labels[start], start, min(i, len(labels) - 1)))
            start = i
    return out


def local_points(pts: np.ndarray, start: Point, end: Point) -> list[list[float]]:
    """Points in the link frame start -> end, in units of its length (module docstring)."""
    span = end - start
    length = max(float(np.linalg.norm(span)), 1e-9)
    u = span / length
    v = np.array([-u[1], u[0]])
    rel = pts - start
    along, across = rel @ u / length, rel @ v / length
    return [[round(float(a), 4), round(float(c), 4)] for a, c in zip(along, across, strict=True)]


def link_drawings(points: dict[str, np.ndarray], joints: dict) -> dict[str, list]:
    """drawing.strokes: link kind -> polylines of (along, across) in the link's frame."""
    out: dict[str, list] = {kind: [] for kind in LINK_JOINTS}
    for part, pts in points.items():
        for link, first, last in runs(link_of_points(part, pts, joints)):
            if last > first:
                start, end = (joints[n] for n in LINK_JOINTS[link])
                out[link].append(local_points(pts[first:last + 1], start, end))
    return {k: v for k, v in out.items() if v}


def link_lengths(joints: dict) -> dict[str, float]:
    """Each kind of link's drawn length (px), scaled into STANDING_PX."""
    links = {k: float(np.linalg.norm(joints[b] - joints[a])) for k, (a, b) in LINK_JOINTS.items()}
    standing = (links["heel"] * math.cos(math.radians(HEEL_FLAT_DEG - 180.0)) + links["thigh"]
                + links["shin"] + 3 * links["pelvis"] + links["head"])
    factor = min(max(standing, STANDING_PX[0]), STANDING_PX[1]) / standing
    return {k: round(v * factor, 2) for k, v in links.items()}


def character_mapping(strokes: Sequence, result, name: str) -> dict:
    """The character file's mapping for a recognised drawing (sketch.build_character)."""
    from doodles.character.sketch import recognise_parts
    spaced = {part: _spaced(strokes[i]) for part, i in result.parts.items()}
    ankle = np.asarray(result.joints["ankle"])
    if not foot_frame(spaced["foot"], ankle)[2]:      # facing left: the 2D character faces right
        strokes = [[(-p[0], *p[1:]) for p in s] for s in strokes]
        result = recognise_parts(strokes)
        spaced = {part: _spaced(strokes[i]) for part, i in result.parts.items()}
    joints = full_joints(spaced, result.joints)
    links = link_lengths(joints)
    masses = {k: round(DEFAULT_MASSES[k] * links[k] / REFERENCE_LINKS[k], 3) for k in links}
    mapping = {"name": name, "links": links, "masses": masses, "rest_pose": {},
               "drawing": {**DRAWING_STYLE, "strokes": link_drawings(spaced, joints)}}
    from doodles.character.model import character_from_dict, checked_character
    character_from_dict(checked_character(mapping, f"character {name!r}"), name)
    return mapping


def _spaced(stroke: Sequence[Sequence[float]]) -> np.ndarray:
    pts = np.asarray([(float(p[0]), float(p[1])) for p in stroke])
    length = float(np.sum(np.hypot(*np.diff(pts, axis=0).T))) if len(pts) > 1 else 0.0
    return resample(pts, max(8, int(length / POINT_SPACING_PX) + 1))
