"""Small numpy helpers over a run of resampled points (viewer coordinates, y up)."""

from __future__ import annotations

import math

import numpy as np


def decimate(start: int, end: int, step: int) -> list[int]:
    """Indices start, start+step, ..., always ending exactly at end."""
    if end <= start:
        return [start]
    step = max(1, step)
    idx = list(range(start, end, step))
    if len(idx) > 1 and end - idx[-1] < step / 2:
        idx.pop()                  # no stub at the end: its direction would be noise
    idx.append(end)
    return idx


def path_length(xs: np.ndarray, ys: np.ndarray) -> float:
    return float(np.hypot(_steps(xs), _steps(ys)).sum()) if len(xs) > 1 else 0.0


def _steps(a: np.ndarray) -> np.ndarray:
    """np.diff(a) for a 1-D array (the same subtraction, without np.diff's own checks)."""
    return a[1:] - a[:-1]


def signed_turning_deg(xs: np.ndarray, ys: np.ndarray, cusp_deg: float = 180.0) -> float:
    """Net turning of the tangent along a polyline, counter-clockwise positive (degrees).

    Turns sharper than cusp_deg at one vertex (the pen reversing) are left out.
    """
    dx, dy = _steps(xs), _steps(ys)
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


MAX_PAIRS = 4_000_000   # a pathological scribble: only this many pairs are looked at
ALL_PAIRS_UP_TO = 64     # segments: fewer, and every pair is tested as it comes


def self_intersects(xs: np.ndarray, ys: np.ndarray, max_pairs: int = MAX_PAIRS) -> bool:
    """True if two non-neighbouring pieces of the polyline cross (proper crossings only).

    Two pieces cross only where their bounding boxes meet, so on a long polyline only
    those pairs are tested (found by a sweep along x): the same test on the same pairs,
    without the n^2 / 2 pairs of the whole triangle (a loop's 270 points were 36,000
    pairs and 3 ms, a point's worst). Beyond max_pairs pairs the answer has always been
    read from an even sample of the pairs (in the triangle's order); that stays so.
    """
    n = len(xs) - 1
    if n < 3:
        return False
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    pairs = (n - 1) * (n - 2) // 2                 # the triangle's pairs, j >= i + 2
    some = None if n <= ALL_PAIRS_UP_TO else _candidates(xs, ys, pairs // 4)
    if some is None:                               # every pair, as it always was
        i, j = np.triu_indices(n, k=2)
        if pairs > max_pairs:
            pick = np.linspace(0, pairs - 1, max_pairs).astype(np.int64)
            i, j = i[pick], j[pick]
        return bool(_cross(xs, ys, i, j).any())
    i, j = some
    crossing = _cross(xs, ys, i, j)
    if pairs <= max_pairs:
        return bool(crossing.any())
    return _sampled(i[crossing], j[crossing], n, pairs, max_pairs)


def _cross(xs: np.ndarray, ys: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """For each pair of pieces (i, j), i < j: do they cross properly?"""
    ax, ay, bx, by = xs[:-1], ys[:-1], xs[1:], ys[1:]

    def orient(px, py, qx, qy, rx, ry):
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    d1 = orient(ax[i], ay[i], bx[i], by[i], ax[j], ay[j])
    d2 = orient(ax[i], ay[i], bx[i], by[i], bx[j], by[j])
    d3 = orient(ax[j], ay[j], bx[j], by[j], ax[i], ay[i])
    d4 = orient(ax[j], ay[j], bx[j], by[j], bx[i], by[i])
    return (d1 * d2 < 0) & (d3 * d4 < 0)


BOX_MARGIN_PX = 1e-6     # boxes this close count as meeting (rounding: see _candidates)
LINE_BIN_RAD = 1e-7      # pieces on one line to this much (direction)...
LINE_BIN_PX = 1e-3       # ...and this much (offset) are tested together, boxes or not


def _candidates(xs: np.ndarray, ys: np.ndarray, most: int
                ) -> tuple[np.ndarray, np.ndarray] | None:
    """The pairs of non-neighbouring pieces (i < j - 1) the crossing test can say yes to,
    sorted, without repeats; None where they would be more than `most` (a ruler-straight
    line: then every pair is tested, which costs no more).

    Exactly two kinds: pieces whose bounding boxes meet (a crossing lies in both), and
    pieces on one straight line (samples of one input step lie on one line, to the last
    bit: their side tests are rounding noise, which the test has always read, and may
    read as a crossing wherever along the line the two pieces lie). For any other pair at
    least one side test is certain (far from zero against its rounding error) and says
    no.
    """
    n = len(xs) - 1
    boxes = _boxes_meet(xs, ys, most)
    if boxes is None:
        return None
    line = _same_line(xs, ys, most - len(boxes[0]))
    if line is None:
        return None
    code = np.unique(np.concatenate([boxes[0] * n + boxes[1], line[0] * n + line[1]]))
    return code // n, code % n


def _pairs_within(lo: np.ndarray, hi: np.ndarray, order: np.ndarray, most: int
                  ) -> tuple[np.ndarray, np.ndarray] | None:
    """For each item p of a sorted order, the items at sorted positions [lo[p], hi[p]):
    the pairs (order[p], order[q]) as (smaller, larger); None if more than `most`."""
    counts = np.maximum(hi - lo, 0)
    total = int(counts.sum())
    if total > most:
        return None
    first = np.repeat(np.arange(len(order)), counts)
    offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
    a, b = order[first], order[np.repeat(lo, counts) + offsets]
    return np.minimum(a, b), np.maximum(a, b)


def _boxes_meet(xs: np.ndarray, ys: np.ndarray, most: int
                ) -> tuple[np.ndarray, np.ndarray] | None:
    """Pairs of non-neighbouring pieces whose bounding boxes (grown by BOX_MARGIN_PX)
    meet, by a sweep along the polyline's longer side (None: more than `most` to test)."""
    lo_x = np.minimum(xs[:-1], xs[1:]) - BOX_MARGIN_PX
    hi_x = np.maximum(xs[:-1], xs[1:]) + BOX_MARGIN_PX
    lo_y = np.minimum(ys[:-1], ys[1:]) - BOX_MARGIN_PX
    hi_y = np.maximum(ys[:-1], ys[1:]) + BOX_MARGIN_PX
    if np.ptp(ys) > np.ptp(xs):
        lo_x, hi_x, lo_y, hi_y = lo_y, hi_y, lo_x, hi_x
    order = np.argsort(lo_x, kind="stable")
    starts = lo_x[order]
    # each piece, in order of where it starts, against the later-starting pieces that
    # start before it ends
    found = _pairs_within(np.arange(1, len(order) + 1),
                          np.searchsorted(starts, hi_x[order], side="right"), order, most)
    if found is None:
        return None
    i, j = found
    keep = (j - i >= 2) & (lo_y[i] <= hi_y[j]) & (lo_y[j] <= hi_y[i])
    return i[keep], j[keep]


def _same_line(xs: np.ndarray, ys: np.ndarray, most: int
               ) -> tuple[np.ndarray, np.ndarray] | None:
    """Pairs of non-neighbouring pieces on (nearly) one straight line: binned by
    direction (mod 180 degrees) and offset, neighbouring bins included (None: more than
    `most`)."""
    dx, dy = xs[1:] - xs[:-1], ys[1:] - ys[:-1]
    real = np.flatnonzero(np.hypot(dx, dy) > 0)   # a piece of no length never crosses
    theta = np.arctan2(dy[real], dx[real]) % np.pi
    offset = ys[:-1][real] * np.cos(theta) - xs[:-1][real] * np.sin(theta)
    # a line at almost 180 degrees is also one at almost 0, its offset negated
    wrap = (theta < 2 * LINE_BIN_RAD) | (theta > np.pi - 2 * LINE_BIN_RAD)
    seg = np.concatenate([real, real[wrap]])
    theta = np.concatenate([theta, np.where(theta[wrap] > 1.0, theta[wrap] - np.pi,
                                            theta[wrap] + np.pi)])
    offset = np.concatenate([offset, -offset[wrap]])
    if len(seg) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    tb = np.floor(theta / LINE_BIN_RAD).astype(np.int64)
    cb = np.floor(offset / LINE_BIN_PX).astype(np.int64)
    span = int(cb.max() - cb.min()) + 3
    key = (tb - tb.min()) * span + (cb - cb.min())
    order = np.argsort(key, kind="stable")
    keys = key[order]
    bins = [(keys + dt * span + dc) for dt in (-1, 0, 1) for dc in (-1, 0, 1)]
    bounds = [(np.searchsorted(keys, want, side="left"), np.searchsorted(keys, want, side="right"))
              for want in bins]
    if sum(int(np.maximum(hi - lo, 0).sum()) for lo, hi in bounds) > 2 * most:
        return None                       # each pair is found from both its pieces
    i_all, j_all = [], []
    for lo, hi in bounds:
        found = _pairs_within(lo, hi, order, len(order) ** 2)
        assert found is not None
        i_all.append(seg[found[0]])
        j_all.append(seg[found[1]])
    i, j = np.concatenate(i_all), np.concatenate(j_all)
    i, j = np.minimum(i, j), np.maximum(i, j)
    keep = j - i >= 2
    return i[keep], j[keep]


def _sampled(i: np.ndarray, j: np.ndarray, n: int, pairs: int, max_pairs: int) -> bool:
    """Is any of the pairs (i, j) among the even sample of the triangle's pairs that
    np.linspace(0, pairs - 1, max_pairs).astype(int) picks?"""
    if len(i) == 0:
        return False
    # position of (i, j) in np.triu_indices(n, k=2)'s order
    pos = i * (n - 2) - i * (i - 1) // 2 + (j - i - 2)
    step = (pairs - 1) / (max_pairs - 1)
    guess = np.floor(pos / step).astype(np.int64)
    for shift in (-1, 0, 1, 2):
        k = np.clip(guess + shift, 0, max_pairs - 1)
        picked = np.where(k == max_pairs - 1, pairs - 1, (k.astype(float) * step).astype(np.int64))
        if np.any(picked == pos):
            return True
    return False
