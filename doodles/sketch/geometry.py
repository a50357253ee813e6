"""Small numpy helpers over a run of resampled points (viewer coordinates, y up)."""

from __future__ import annotations

import math

import numpy as np


def decimate(start: int, end: int, step: int) -> np.ndarray:
    """Indices start, start+step, ..., always ending exactly at end."""
    if end <= start:
        return np.array([start], dtype=np.int64)
    step = max(1, step)
    idx = np.arange(start, end, step, dtype=np.int64)
    if len(idx) > 1 and end - idx[-1] < step / 2:
        idx = idx[:-1]             # no stub at the end: its direction would be noise
    return np.append(idx, end)


def path_length(xs: np.ndarray, ys: np.ndarray) -> float:
    return float(np.hypot(np.diff(xs), np.diff(ys)).sum()) if len(xs) > 1 else 0.0


def signed_turning_deg(xs: np.ndarray, ys: np.ndarray, cusp_deg: float = 180.0) -> float:
    """Net turning of the tangent along a polyline, counter-clockwise positive (degrees).

    Turns sharper than cusp_deg at one vertex (the pen reversing) are left out.
    """
    dx, dy = np.diff(xs), np.diff(ys)
    keep = (dx != 0) | (dy != 0)
    dx, dy = dx[keep], dy[keep]
    if len(dx) < 2:
        return 0.0
    cross = dx[:-1] * dy[1:] - dy[:-1] * dx[1:]
    dot = dx[:-1] * dx[1:] + dy[:-1] * dy[1:]
    turns = np.degrees(np.arctan2(cross, dot))
    return float(turns[np.abs(turns) <= cusp_deg].sum())


def undirected_angle_deg(dx: float, dy: float) -> float:
    """Slope angle in [0, 180): 0 horizontal, 45 "/", 90 vertical, 135 "\\"."""
    return math.degrees(math.atan2(dy, dx)) % 180.0


def self_intersects(xs: np.ndarray, ys: np.ndarray) -> bool:
    """True if two non-neighbouring pieces of the polyline cross (proper crossings only)."""
    n = len(xs) - 1
    if n < 3:
        return False
    ax, ay, bx, by = xs[:-1], ys[:-1], xs[1:], ys[1:]
    i, j = np.triu_indices(n, k=2)
    if len(i) == 0:
        return False
    if len(i) > 4_000_000:  # a pathological scribble: sample the pairs rather than stall
        pick = np.linspace(0, len(i) - 1, 4_000_000).astype(np.int64)
        i, j = i[pick], j[pick]

    def orient(px, py, qx, qy, rx, ry):
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    d1 = orient(ax[i], ay[i], bx[i], by[i], ax[j], ay[j])
    d2 = orient(ax[i], ay[i], bx[i], by[i], bx[j], by[j])
    d3 = orient(ax[j], ay[j], bx[j], by[j], ax[i], ay[i])
    d4 = orient(ax[j], ay[j], bx[j], by[j], bx[i], by[i])
    return bool(np.any((d1 * d2 < 0) & (d3 * d4 < 0)))
