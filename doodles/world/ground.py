"""The ground profile as a function: its height under x, and boxes raised onto it.

A profile is a polyline of (x, y) screen points (y down), x never decreasing; a repeated
x is a vertical step, where the ground is the higher of the two (the smaller y). Boxes
(level props) are solid: the ground goes up one side, over the top and down the other.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Sequence
from contextlib import nullcontext
from functools import lru_cache
from operator import itemgetter

import numpy as np

Profile = tuple[tuple[float, float], ...]
_x_of = itemgetter(0)                       # a profile point's x


def height_at(profile: Sequence[tuple[float, float]], x: float) -> float:
    """Screen y of the ground under x (clamped to the profile's ends)."""
    if x <= profile[0][0]:
        return profile[0][1]
    if x >= profile[-1][0]:
        return profile[-1][1]
    # by key, not over a new list of every x: the synthesis asks ~300 k times a test run
    i = bisect_right(profile, x, key=_x_of) - 1
    (xa, ya), (xb, yb) = profile[i], profile[i + 1]
    if xb == xa:
        return min(ya, yb)
    return ya + (yb - ya) * (x - xa) / (xb - xa)


def heights_at(profile: Sequence[tuple[float, float]], xs: np.ndarray) -> np.ndarray:
    """height_at for every x of xs at once, the same numbers to the last bit (the same
    arithmetic, element by element): a doodle's every point asks it (motion/doodle.py)."""
    px, py, flat, steps = _columns(tuple(profile))
    xs = np.asarray(xs, dtype=float)
    if flat:                               # (one height everywhere: the flat scenes)
        return np.full(xs.shape, py[0])
    i = np.searchsorted(px, xs, side="right") - 1     # as bisect_right
    np.clip(i, 0, len(px) - 2, out=i)
    xa, xb, ya, yb = px[i], px[i + 1], py[i], py[i + 1]
    # inside the profile xa < x < xb (a vertical step's two x are never both); only the
    # clamped ends can divide by a step's zero width, and those are overwritten
    with np.errstate(divide="ignore", invalid="ignore") if steps else nullcontext():
        out = ya + (yb - ya) * (xs - xa) / (xb - xa)
    out[xs >= px[-1]] = py[-1]
    out[xs <= px[0]] = py[0]
    return out


@lru_cache(maxsize=64)
def _columns(profile: Profile) -> tuple[np.ndarray, np.ndarray, bool, bool]:
    """A profile's x and y as arrays, whether it is one height everywhere (or one point),
    and whether it has a vertical step (kept: a scene's profile is asked over and over)."""
    arr = np.asarray(profile, dtype=float).reshape(-1, 2)
    px, py = arr[:, 0].copy(), arr[:, 1].copy()
    return px, py, bool(len(px) < 2 or np.all(py == py[0])), bool(np.any(np.diff(px) == 0))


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
