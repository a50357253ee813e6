"""Two-link leg IK by the cosine law and the geometry of a planted foot (thesis 4.3.2).

World coordinates (y up); angles as in doodles.character.skeleton (0 up, clockwise +).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from doodles.character.skeleton import HEEL_FLAT_DEG, TOE_FLAT_DEG, Skeleton

REACH = 0.9995          # never ask for a perfectly straight leg: the knee would flicker
MAX_LEG_LEAN_DEG = 60.0      # a leg reaching farther out than this pulls the hips sideways
LEAN_SIN = math.sin(math.radians(MAX_LEG_LEAN_DEG))
REACH_PROJECTIONS = 12       # alternating projections onto the legs' rings at most


def direction_deg(dx: float, dy: float) -> float:
    """The skeleton's angle of the vector (dx, dy): atan2(dx, dy) in degrees."""
    return math.degrees(math.atan2(dx, dy))


def two_link_ik(hip: tuple[float, float], target: tuple[float, float], thigh: float,
                shin: float) -> tuple[float, float]:
    """Absolute thigh and shin angles putting the ankle on target, knee forward (+x side).

    Cosine law: the hip angle between the hip-ankle line and the thigh is
    acos((thigh^2 + d^2 - shin^2) / (2 thigh d)). Out of reach the leg points at the target.
    """
    dx, dy = target[0] - hip[0], target[1] - hip[1]
    dist = math.hypot(dx, dy)
    dist = min(max(dist, abs(thigh - shin) + 1e-6), (thigh + shin) * REACH)
    base = direction_deg(dx, dy)
    cos_hip = (thigh * thigh + dist * dist - shin * shin) / (2.0 * thigh * dist)
    hip_angle = math.degrees(math.acos(min(1.0, max(-1.0, cos_hip))))
    thigh_abs = base - hip_angle            # knee towards the facing direction
    tr = math.radians(thigh_abs)
    kx, ky = hip[0] + thigh * math.sin(tr), hip[1] + thigh * math.cos(tr)
    shin_abs = direction_deg(target[0] - kx, target[1] - ky)
    return thigh_abs, shin_abs


def _rotate_cw(px: float, py: float, x: float, y: float, deg: float) -> tuple[float, float]:
    r = math.radians(deg)
    dx, dy = x - px, y - py
    return px + dx * math.cos(r) + dy * math.sin(r), py - dx * math.sin(r) + dy * math.cos(r)


def flat_offsets(skeleton: Skeleton, side: str) -> tuple[float, float, float]:
    """For a flat foot: (heel x - ankle x, toe x - ankle x, ankle height above the heel)."""
    heel, toe = skeleton.length(f"heel_{side}"), skeleton.length(f"toe_{side}")
    hr, tr = math.radians(HEEL_FLAT_DEG), math.radians(TOE_FLAT_DEG)
    heel_dx = heel * math.sin(hr)
    return heel_dx, heel_dx + toe * math.sin(tr), -heel * math.cos(hr)


def planted_ankle(skeleton: Skeleton, side: str, site_x: float, pitch_deg: float,
                  ground: Callable[[float], float]) -> tuple[float, float]:
    """Where the ankle is for a foot planted at site_x (its flat ankle x) with a pitch.

    Pitch > 0 lifts the heel about the toe tip (tiptoe, push-off, the moonwalk's lift);
    pitch < 0 lifts the toes about the heel (heel strike). The pitched foot is then set
    down on the ground under it: as low as it goes with neither heel nor toe below the
    ground, so on a slope, a step or a ledge's edge the lower of the two touches.
    """
    heel_dx, toe_dx, height = flat_offsets(skeleton, side)
    pivot_x = site_x + (toe_dx if pitch_deg >= 0 else heel_dx)
    heel = _rotate_cw(pivot_x, 0.0, site_x + heel_dx, 0.0, pitch_deg)
    toe = _rotate_cw(pivot_x, 0.0, site_x + toe_dx, 0.0, pitch_deg)
    floor = max(ground(heel[0]) - heel[1], ground(toe[0]) - toe[1])
    ax, ay = _rotate_cw(pivot_x, 0.0, site_x, height, pitch_deg)
    return ax, ay + floor


def site_of(skeleton: Skeleton, side: str, heel_pt: tuple[float, float],
            toe_pt: tuple[float, float], pitch_deg: float) -> float:
    """The flat-ankle x of a foot whose lower point (toe or heel) touches the ground."""
    heel_dx, toe_dx, _ = flat_offsets(skeleton, side)
    if pitch_deg >= 0:
        return toe_pt[0] - toe_dx
    return heel_pt[0] - heel_dx


def leg_reach(skeleton: Skeleton, side: str) -> float:
    """How far from the hip a leg puts its ankle on target: a little under straight."""
    return skeleton.leg_length(side) * REACH * 0.999


def leg_fold(skeleton: Skeleton, side: str) -> float:
    """The shortest a leg folds, hip to ankle: |thigh - shin|, 1 % and 0.5 px short of
    the knee folding flat (there its angle changes without bound for the least change)."""
    return abs(skeleton.length(f"thigh_{side}") - skeleton.length(f"shin_{side}")) * 1.01 + 0.5


def hips_within_reach(skeleton: Skeleton, root: tuple[float, float],
                      targets: dict[str, tuple[float, float]],
                      lower: bool = True) -> tuple[float, float]:
    """The hips lowered until every targeted leg can reach its ankle target.

    The hips go down over a foot until the hip-ankle line leans MAX_LEG_LEAN_DEG from
    the vertical, then towards the foot (a leap's trailing foot landing far behind).
    A leg folds no shorter than |thigh - shin|: for strange proportions (very long thighs,
    tiny shins, thesis Figure 6.27) the hips are also kept that far from each ankle target,
    raised first, then moved the least way that keeps every leg within both reaches.
    lower=False: only that least way, with no going down over a foot first (a leg on its
    reach stays straight while the hips come within another's: both end at full reach).
    Hips already within every reach are returned as they are.
    """
    x, y = root
    reach = {s: leg_reach(skeleton, s) for s in targets}
    folded = {s: leg_fold(skeleton, s) for s in targets}
    for side, (ax, ay) in targets.items():
        if abs(x - ax) < folded[side]:
            y = max(y, ay + math.sqrt(folded[side] ** 2 - (x - ax) ** 2))
    for side, (ax, ay) in targets.items():     # lower the hips over a foot ...
        if not lower:
            break
        dx = min(abs(x - ax), reach[side] * LEAN_SIN)
        y = min(y, ay + math.sqrt(reach[side] ** 2 - dx * dx))
    # ... a foot farther out than MAX_LEG_LEAN_DEG draws the hips towards it as well (the
    # projections below), so they never squat to the floor to reach a foot far behind
    for _ in range(REACH_PROJECTIONS):    # alternating projections onto the rings of reach
        moved = False
        for side, (ax, ay) in targets.items():
            d = math.hypot(x - ax, y - ay)
            limit = (folded[side] if d < folded[side]
                     else reach[side] if d > reach[side] + 1e-6 else None)
            if limit is not None and d > 1e-9:
                x, y = ax + (x - ax) * limit / d, ay + (y - ay) * limit / d
                moved = True
        if not moved:
            break
    return x, y


def rings_meet(near: tuple[float, float], a: tuple[float, float], ra: float,
               b: tuple[float, float], rb: float) -> tuple[float, float] | None:
    """Where the circles about a (radius ra) and b (radius rb) cross, the crossing nearer
    `near` (None: they do not cross): hips there hold both legs at those lengths."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    d = math.hypot(dx, dy)
    if d < 1e-9 or d > ra + rb or d < abs(ra - rb):
        return None
    along = (ra * ra - rb * rb + d * d) / (2.0 * d)
    off = math.sqrt(max(ra * ra - along * along, 0.0))
    mx, my = a[0] + dx * along / d, a[1] + dy * along / d
    ends = ((mx - dy * off / d, my + dx * off / d), (mx + dy * off / d, my - dx * off / d))
    return min(ends, key=lambda q: math.hypot(q[0] - near[0], q[1] - near[1]))
