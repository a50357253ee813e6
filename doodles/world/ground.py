"""The ground profile as a function: its height under x, and boxes raised onto it.

A profile is a polyline of (x, y) screen points (y down), x never decreasing; a repeated
x is a vertical step, where the ground is the higher of the two (the smaller y). Boxes
(level props) are solid: the ground goes up one side, over the top and down the other.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Sequence

Profile = tuple[tuple[float, float], ...]


def height_at(profile: Sequence[tuple[float, float]], x: float) -> float:
    """Screen y of the ground under x (clamped to the profile's ends)."""
    if x <= profile[0][0]:
        return profile[0][1]
    if x >= profile[-1][0]:
        return profile[-1][1]
    i = bisect_right([p[0] for p in profile], x) - 1
    (xa, ya), (xb, yb) = profile[i], profile[i + 1]
    if xb == xa:
        return min(ya, yb)
    return ya + (yb - ya) * (x - xa) / (xb - xa)


def highest_between(profile: Sequence[tuple[float, float]], x0: float, x1: float) -> float:
    """The smallest screen y (the highest ground) anywhere in [x0, x1]."""
    ys = [height_at(profile, x0), height_at(profile, x1)]
    ys += [y for x, y in profile if x0 <= x <= x1]
    return min(ys)


def with_box(profile: Profile, x0: float, x1: float, height_px: float) -> Profile:
    """The profile with a solid box over [x0, x1], its top `height_px` above the highest
    ground under it."""
    top = highest_between(profile, x0, x1) - height_px
    left = [p for p in profile if p[0] < x0]
    right = [p for p in profile if p[0] > x1]
    edge: tuple[tuple[float, float], ...] = (
        (x0, height_at(profile, x0)), (x0, top), (x1, top), (x1, height_at(profile, x1)))
    if not left:
        edge = edge[1:]                 # the box starts at the profile's left end
    if not right:
        edge = edge[:-1]
    return (*left, *edge, *right)
