"""Which stroke is which part of the body (thesis 3.2, "Character Sketching").

"The link connectivity is easily determined using the fact that we are working with a
humanoid character of known topology" (thesis 3.2). Every way of giving the strokes the
seven parts is scored by how badly the parts fail to join where the topology says they
join (head and arms at the top of the body, the leg at its bottom, lower arm at the end of
the upper arm, shin at the end of the thigh, foot under the shin) plus a little for a
head that is not round, a foot that is not flat and a body upside down. The drawing order
plays no part. A branch-and-bound search finds the best assignment and every other one
nearly as good (so the caller can tell an ambiguous drawing from a clear one). With fewer
than seven strokes the missing parts are left out; a part whose parent is missing floats
at a fixed cost, so a half-drawn body is still read as well as it can be.

All distances are in units of the drawing's height (screen px / height px).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from doodles.character.strokebox import StrokeBox, fractions_along

ROLES = ("head", "body", "upper_arm", "lower_arm", "thigh", "shin", "foot")
PARENT_ROLE = {"head": "body", "upper_arm": "body", "lower_arm": "upper_arm",
               "thigh": "body", "shin": "thigh", "foot": "shin"}
SEARCH_ORDER = ("body", "head", "upper_arm", "lower_arm", "thigh", "shin", "foot")  # parents first

FLOAT_GAP = 0.06          # the cost of a part whose parent is not drawn yet (only when
                          # parts are missing: a part this far from any parent floats)
END_REGION = 0.35         # arms join the top 35 % of the body, the thigh its bottom 35 %
UPSIDE_DOWN_WEIGHT = 1.0  # per drawing height the neck is below the hip
HEAD_BELOW_WEIGHT = 1.0   # per drawing height the head's middle is below the neck
HEAD_ROUND_WEIGHT = 0.15  # a head drawn as a line costs this much (heads are round)
FOOT_TILT_WEIGHT = 0.15   # a long foot standing upright costs this much (feet lie flat)
LIMB_ROUND_WEIGHT = 0.3   # per roundness above LIMB_ROUND_FREE an arm or leg part costs this
LIMB_ROUND_FREE = 0.5     # (limbs are long: a round blob is rather a head)
NEAR_MARGIN = 0.04        # assignments this close to the best are kept as rivals

Point = tuple[float, float]


@dataclass
class Fit:
    """One assignment of strokes to parts, its cost and the drawn joints it implies."""

    roles: dict[str, int]
    cost: float
    top: int | None = None                       # which end of the body box is the neck
    gaps: dict[str, float] = field(default_factory=dict)   # role -> gap to its parent
    joints: dict[str, Point] = field(default_factory=dict)  # screen px, as drawn


class _Tables:
    """Distances used over and over by the search, computed once per drawing."""

    def __init__(self, boxes: Sequence[StrokeBox], scale: float) -> None:
        self.boxes, self.scale = boxes, scale
        self.ends = [tuple((float(e[0]), float(e[1])) for e in b.ends) for b in boxes]
        self._region: dict[tuple[int, int, int, int, bool], float] = {}
        self._point: dict[tuple[int, Point], float] = {}

    def to_stroke(self, stroke: int, point: Point) -> float:
        key = (stroke, point)
        if key not in self._point:
            self._point[key] = self.boxes[stroke].distance_to(np.array(point)) / self.scale
        return self._point[key]

    def to_region(self, stroke: int, end: int, body: int, top: int, upper: bool) -> float:
        """Distance from a stroke's end to the top (upper) or bottom part of the body."""
        key = (stroke, end, body, top, upper)
        if key not in self._region:
            box = self.boxes[body]
            hip, neck = box.ends[1 - top], box.ends[top]
            frac = fractions_along(box.points, hip, neck)
            pts = box.points[frac >= 1 - END_REGION] if upper else box.points[frac <= END_REGION]
            gap = np.min(np.hypot(*(pts - np.array(self.ends[stroke][end])).T))
            self._region[key] = float(gap) / self.scale
        return self._region[key]


def _dist(a: Point, b: Point) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def _mid(a: Point, b: Point) -> Point:
    return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)


def _step(t: _Tables, role: str, s: int, fit: Fit) -> float:
    """Add part `role` drawn by stroke s to fit (gap and joints); return its cost."""
    box, ends, joints, roles = t.boxes[s], t.ends[s], fit.joints, fit.roles
    if role == "body":
        assert fit.top is not None          # the search gives a body each of its two tops
        neck, hip = ends[fit.top], ends[1 - fit.top]
        joints.update(neck=neck, pelvis=hip)
        return UPSIDE_DOWN_WEIGHT * max(0.0, neck[1] - hip[1]) / t.scale
    extra = 0.0
    if role in ("upper_arm", "lower_arm", "thigh", "shin"):
        extra = LIMB_ROUND_WEIGHT * max(0.0, box.roundness - LIMB_ROUND_FREE)
    if role == "head":
        extra = HEAD_ROUND_WEIGHT * (1.0 - box.roundness)
        if "body" in roles:
            extra += HEAD_BELOW_WEIGHT * max(0.0, box.centre[1] - joints["neck"][1]) / t.scale
            gap = t.to_stroke(s, joints["neck"])
        else:
            gap = FLOAT_GAP
    elif role in ("upper_arm", "thigh"):
        name = "shoulder" if role == "upper_arm" else "hip_end"
        distal = "elbow_end" if role == "upper_arm" else "knee_end"
        if "body" in roles:
            assert fit.top is not None      # set with the body
            gap, end = min((t.to_region(s, e, roles["body"], fit.top, role == "upper_arm"), e)
                           for e in (0, 1))
            joints[name], joints[distal] = ends[end], ends[1 - end]
        else:
            gap = FLOAT_GAP
    elif role in ("lower_arm", "shin"):
        parent_end = "elbow_end" if role == "lower_arm" else "knee_end"
        joint, distal = ("elbow", "hand") if role == "lower_arm" else ("knee", "ankle")
        parent = PARENT_ROLE[role]
        if parent in roles:
            cands = [joints[parent_end]] if parent_end in joints else list(t.ends[roles[parent]])
            gap, c, e = min((_dist(c, ends[e]) / t.scale, c, e) for c in cands for e in (0, 1))
            joints[joint], joints[distal] = _mid(c, ends[e]), ends[1 - e]
        else:
            gap = FLOAT_GAP
    else:                                           # foot: hangs under the shin's end
        extra = FOOT_TILT_WEIGHT * abs(float(box.axis[1])) * (1.0 - box.roundness)
        if "shin" in roles:
            cands = [joints["ankle"]] if "ankle" in joints else list(t.ends[roles["shin"]])
            gap = min(t.to_stroke(s, c) for c in cands)
        else:
            gap = FLOAT_GAP
    fit.gaps[role] = gap
    return gap + extra


def search(boxes: Sequence[StrokeBox], scale: float) -> list[Fit]:
    """Every assignment within NEAR_MARGIN of the best, best first (one per role map).

    Needs 1 to 7 boxes; with n boxes, 7 - n parts are left out.
    """
    tables = _Tables(boxes, scale)
    leaves: list[Fit] = []
    best = [math.inf]

    def grow(depth: int, fit: Fit, used: frozenset[int], cost: float) -> None:
        if cost > best[0] + NEAR_MARGIN:
            return
        if depth == len(SEARCH_ORDER):
            if len(used) == len(boxes):
                fit.cost = cost
                best[0] = min(best[0], cost)
                leaves.append(fit)
            return
        role = SEARCH_ORDER[depth]
        left_out = depth - len(used)
        if left_out < len(ROLES) - len(boxes):          # this part may be missing
            grow(depth + 1, fit, used, cost)
        for s in range(len(boxes)):
            if s in used:
                continue
            for top in ((0, 1) if role == "body" else (fit.top,)):
                child = Fit({**fit.roles, role: s}, 0.0, top, dict(fit.gaps), dict(fit.joints))
                grow(depth + 1, child, used | {s}, cost + _step(tables, role, s, child))

    grow(0, Fit({}, 0.0), frozenset(), 0.0)
    leaves.sort(key=lambda f: f.cost)
    out, seen = [], set()
    for fit in leaves:
        key = tuple(sorted(fit.roles.items()))
        if fit.cost <= best[0] + NEAR_MARGIN and key not in seen:
            seen.add(key)
            out.append(fit)
    return out
