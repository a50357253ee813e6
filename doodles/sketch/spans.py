"""Cut candidates and span features for the parse analyser (issue 14; thesis 4.2, 7.1).

The front end (PenTrack: filtered, resampled, y up) is kept. Instead of deciding where the
stroke is cut, it proposes *candidates*: points where a gesture may begin or end. Those are
the rough segmentation's vertical turns (thesis 4.2.2), bends at two scales (the inscribed-
angle idea of 4.2.3, here simply the turn between the arms of 3 and 10 samples either side)
and pen rests (pauses, which split shuffle steps, thesis 6.1.4). Every stretch of stroke
between two candidates is a *span*; `SpanFeatures` measures it with a handful of scale-free
numbers, each O(1) from prefix sums (the apex search is one slice), on the span mirrored to
left-to-right so a doodle and its mirror image read the same by construction.

All indices here are indices into the resampled track.
"""

from __future__ import annotations

import math
from bisect import bisect_left, bisect_right
from collections.abc import Sequence
from typing import Protocol

import numpy as np

CHORD = 3                      # samples in a heading chord (9 px)
BACK_CHORD = 5                 # samples in the chord that tells which way the pen runs (15 px)
BEND_SCALES = (3, 10)          # samples either side: 9 px and 30 px at 3 px spacing
FLAT_HEADING_DEG = 18.0        # a pen moving within this of level is "flat"
CANDIDATE_BEND_DEG = 35.0      # a local maximum of bend at least this sharp is a candidate


class Prefix:
    """Prefix sums over the resampled track, one sample appended at a time (O(1) each).

    Plain lists of floats (what a span's measures read, one number at a time: a float
    list's item and its arithmetic cost a fraction of a numpy scalar's), and the samples'
    x and y also as arrays (`ax[:n]`, `ay[:n]`, grown by doubling) for the few measures
    that scan a span. cum_turn[i] is the turning of the 9 px chords up to the one ending
    at sample i.
    """

    FIELDS = ("x", "y", "t", "cum_len", "cum_turn", "cum_abs_turn", "cum_dx_pos",
              "cum_dx_neg", "cum_flat", "cum_cross", "cum_rest", "cum_enter_left",
              "cum_enter_right")

    def __init__(self, pause_s: float) -> None:
        self.pause_s = pause_s
        self.n = 0
        self._heading = 0.0
        self._way = 0          # which way the pen runs (BACK_CHORD): -1 left, +1 right, 0 not yet
        self.set_off: dict[int, list[int]] = {-1: [], 1: []}   # samples where a run began
        self.x: list[float] = []
        self.y: list[float] = []
        self.t: list[float] = []
        self.cum_len: list[float] = []
        self.cum_turn: list[float] = []
        self.cum_abs_turn: list[float] = []
        self.cum_dx_pos: list[float] = []
        self.cum_dx_neg: list[float] = []
        self.cum_flat: list[float] = []
        self.cum_cross: list[float] = []
        self.cum_rest: list[float] = []
        self.cum_enter_left: list[float] = []
        self.cum_enter_right: list[float] = []
        self.ax = np.zeros(0)
        self.ay = np.zeros(0)

    def extend(self, xs: list[float], ys: list[float], ts: list[float]) -> None:
        """Append the track's samples that are new since the last call."""
        for i in range(self.n, len(xs)):
            self._append(float(xs[i]), float(ys[i]), float(ts[i]))

    def _append(self, x: float, y: float, t: float) -> None:
        i = self.n
        if i >= len(self.ax):
            cap = max(256, 2 * len(self.ax))
            for name in ("ax", "ay"):
                grown = np.zeros(cap)
                grown[:i] = getattr(self, name)[:i]
                setattr(self, name, grown)
        self.ax[i], self.ay[i] = x, y
        self.x.append(x)
        self.y.append(y)
        self.t.append(t)
        if i == 0:
            for cum in (self.cum_len, self.cum_turn, self.cum_abs_turn, self.cum_dx_pos,
                        self.cum_dx_neg, self.cum_flat, self.cum_cross, self.cum_rest,
                        self.cum_enter_left, self.cum_enter_right):
                cum.append(0.0)
            self.n = 1
            return
        px, py, pt = self.x[i - 1], self.y[i - 1], self.t[i - 1]
        dx, dy = x - px, y - py
        self.cum_len.append(self.cum_len[i - 1] + math.hypot(dx, dy))
        self.cum_dx_pos.append(self.cum_dx_pos[i - 1] + max(dx, 0.0))
        self.cum_dx_neg.append(self.cum_dx_neg[i - 1] + max(-dx, 0.0))
        self.cum_cross.append(self.cum_cross[i - 1] + px * y - x * py)
        self.cum_rest.append(self.cum_rest[i - 1] + (1.0 if t - pt > self.pause_s else 0.0))
        # headings of 9 px chords (i - 3 -> i): tremor at the 3 px spacing does not turn
        # them, and a cusp turns them one way in a few steps rather than by an ambiguous 180
        j = max(0, i - CHORD)
        heading = math.atan2(y - self.y[j], x - self.x[j])
        level = abs(math.degrees(heading))
        flat = level <= FLAT_HEADING_DEG or level >= 180 - FLAT_HEADING_DEG
        self.cum_flat.append(self.cum_flat[i - 1] + (1.0 if flat else 0.0))
        turn = 0.0 if i == 1 else (heading - self._heading + math.pi) % (2 * math.pi) - math.pi
        self.cum_turn.append(self.cum_turn[i - 1] + turn)
        self.cum_abs_turn.append(self.cum_abs_turn[i - 1] + abs(turn))
        # runs left and right, with hysteresis (a 15 px chord must point within 60 degrees
        # of the way): each loop is one run backwards (thesis 4.2.5: a loop goes back over
        # itself), however round or slanted; a slow, trembling pen turns a 9 px chord
        # back and forth where a 15 px one holds its way
        k = max(0, i - BACK_CHORD)
        dx_back, dy_back = x - self.x[k], y - self.y[k]
        cos = dx_back / max(math.hypot(dx_back, dy_back), 1e-9)
        way = 1 if cos > 0.5 else -1 if cos < -0.5 else self._way
        left, right = way < 0 <= self._way, way > 0 >= self._way
        self.cum_enter_left.append(self.cum_enter_left[i - 1] + (1.0 if left else 0.0))
        self.cum_enter_right.append(self.cum_enter_right[i - 1] + (1.0 if right else 0.0))
        if way != self._way and way != 0:
            self.set_off[way].append(i)
        self._way = way
        self._heading = heading
        self.n = i + 1

    def turning(self, a: int, b: int) -> tuple[float, float]:
        """Signed and absolute turning (rad) of the 9 px chords inside a..b."""
        lo = min(a + CHORD, b)
        return (float(self.cum_turn[b] - self.cum_turn[lo]),
                float(self.cum_abs_turn[b] - self.cum_abs_turn[lo]))


FEATURE_NAMES = (
    "log_ratio",        # log(arclength / chord): 0 for a ruled line
    "turn",             # net turning / 360, signed, on the mirrored span (ccw +)
    "abs_turn",         # total absolute turning / 360 (wiggle)
    "rise",             # height of the top above the higher end / scale
    "dip",              # depth of the bottom below the lower end / scale
    "aspect",           # box height / box width (log)
    "apex_pos",         # where the top lies along the box, 0..1 left to right
    "end_drop",         # (end y - start y) / scale
    "back",             # backward travel / arclength
    "flat",             # share of the path moving within 18 deg of level
    "area",             # signed area between path and chord / chord^2 (bow of the whole)
    "bow_up",           # the same for the start -> apex side (mirrored: + bulges up-left)
    "bow_down",         # ... and the apex -> end side
    "tip_small",        # bend at the apex, 9 px arms (deg / 180)
    "tip_wide",         # bend at the apex, 30 px arms (deg / 180)
    "slope",            # chord's angle from level / 90, signed (+ climbing)
    "size",             # log(arclength / 100 px)
    "rests",            # number of pen rests strictly inside the span
    "speed_in",         # pen speed over the first 9 px / the span's mean speed (log)
    "speed_out",        # ... over the last 9 px
    "lows",             # rough low turns strictly inside / 4
    "highs",            # rough high turns strictly inside / 4
    "back_runs",        # runs backwards (against the chord's way) / 4: one per loop
    "corners",          # bends of 60 degrees or more at 30 px strictly inside / 4
    "speed_apex",       # pen speed at the top / the span's mean speed (log): a corner slows it
    "side_up",          # the start -> top side's farthest stray from its chord / its chord:
    "side_down",        # ... and the top -> end side's (0: ruled straight, as a spike's)
    "top_flat",         # share of the path within a sixth of the height of the top (a hat's lid)
    "at_start",         # the span begins the stroke
    "at_end",           # the span ends the stroke (known only at pen-up)
)


class Turns(Protocol):
    """Where the front end saw the pen turn (span_parse.CandidateFinder)."""
    lows: list[int]       # rough low turns (samples, ascending)
    highs: list[int]      # rough high turns
    corners: list[int]    # sharp bends


def span_features(p: Prefix, a: int, b: int, turns: Turns, at_start: bool,
                  at_end: bool) -> np.ndarray:
    """The span a..b measured (FEATURE_NAMES), mirrored so that it runs left to right."""
    return spans_to(p, [a], b, turns, [at_start], at_end)[0]


def spans_to(p: Prefix, starts: Sequence[int], b: int, turns: Turns,
             at_start: Sequence[bool], at_end: bool) -> np.ndarray:
    """Every span from one of `starts` to sample b measured at once: one row of
    FEATURE_NAMES per start (span_features is the one-start case, so a span reads the
    same measured alone or with others).

    The measures that scan a span (its top, box, the top's flat share, each side's
    stray) are a handful of array operations over the window from the earliest start to
    b for all the spans together: the top and the box from running maxima and minima
    taken backwards from b, the strays and the flat share over the window masked to each
    span. The rest comes from the prefix sums, one span at a time in plain floats."""
    rows = len(starts)
    a0 = min(starts)
    X, Y = p.ax[a0:b + 1], p.ay[a0:b + 1]
    width_w = b - a0 + 1
    off = np.asarray(starts, dtype=np.intp) - a0
    y_hi = np.maximum.accumulate(Y[::-1])[::-1]        # the top of each span i..b
    y_lo = np.minimum.accumulate(Y[::-1])[::-1]
    x_hi = np.maximum.accumulate(X[::-1])[::-1]
    x_lo = np.minimum.accumulate(X[::-1])[::-1]
    # the first sample at its span's top (np.argmax's choice): the first sample from i on
    # that is as high as everything after it
    cols = np.arange(width_w)
    firsts = np.minimum.accumulate(np.where(Y >= y_hi, cols, width_w)[::-1])[::-1]
    top = firsts[off]                                   # apex offsets
    ymax, ymin = y_hi[off], y_lo[off]
    height = ymax - ymin
    inside = cols[None, :] >= off[:, None]
    flat_top = np.count_nonzero(inside & (Y[None, :] >= (ymax - height / 6.0)[:, None]), axis=1)
    # each side's stray (start -> top, top -> end), both sides of every span at once
    strays = _strays(X, Y, np.concatenate((off, top)),
                     np.concatenate((top, np.full(rows, width_w - 1))), cols)
    stray_up, stray_down = strays[:rows], strays[rows:]
    out = np.empty((rows, len(FEATURE_NAMES)))
    for r in range(rows):
        o, t = int(off[r]), int(top[r])
        out[r] = _span_row(p, a0 + o, b, a0 + t, float(ymin[r]), float(x_lo[o]),
                           float(x_hi[o]), turns, at_start[r], at_end,
                           float(flat_top[r]) / (b - a0 - o + 1) if height[r] > 0 else 0.0,
                           float(stray_up[r]), float(stray_down[r]))
    return out


def _strays(X: np.ndarray, Y: np.ndarray, lo: np.ndarray, hi: np.ndarray,
            cols: np.ndarray) -> np.ndarray:
    """Per row, the farthest distance of the window's samples lo..hi from their chord,
    over the chord's length (0 for fewer than three samples or a chord under 1 px)."""
    xi, yi = X[lo], Y[lo]
    dx, dy = X[hi] - xi, Y[hi] - yi
    far = np.abs((X[None, :] - xi[:, None]) * dy[:, None]
                 - (Y[None, :] - yi[:, None]) * dx[:, None])
    far = np.where((cols[None, :] >= lo[:, None]) & (cols[None, :] <= hi[:, None]), far, 0.0)
    most = far.max(axis=1)
    out = np.zeros(len(lo))
    for r in range(len(lo)):
        chord = math.hypot(float(dx[r]), float(dy[r]))
        if hi[r] - lo[r] >= 2 and chord >= 1.0:
            out[r] = float(most[r]) / (chord * chord)
    return out


def _span_row(p: Prefix, a: int, b: int, apex: int, ymin: float, x_lo: float, x_hi: float,
              turns: Turns, at_start: bool, at_end: bool, top_flat: float, stray_up: float,
              stray_down: float) -> list[float]:
    """One span's features from its scanned measures and the prefix sums."""
    lows, highs = turns.lows, turns.highs
    X, Y, T, cum_len = p.x, p.y, p.t, p.cum_len
    x0, y0, x1, y1 = X[a], Y[a], X[b], Y[b]
    sign = 1.0 if x1 >= x0 else -1.0
    length = cum_len[b] - cum_len[a]
    chord = math.hypot(x1 - x0, y1 - y0)
    ymax = Y[apex]
    xmin, xmax = (x_lo, x_hi) if sign > 0 else (-x_hi, -x_lo)    # mirrored: x -> -x
    width, height = xmax - xmin, ymax - ymin
    scale = max(chord, height, width, 1.0)
    turn, abs_turn = p.turning(a, b)
    back = p.cum_dx_neg[b] - p.cum_dx_neg[a] if sign > 0 else p.cum_dx_pos[b] - p.cum_dx_pos[a]
    n_seg = max(1, b - a)
    flat = (p.cum_flat[b] - p.cum_flat[a]) / n_seg
    cross = p.cum_cross

    def area(i: int, j: int) -> float:
        # twice the signed area of the polygon path i..j closed by its chord, mirrored
        if j - i < 2:
            return 0.0
        s = (cross[j] - cross[i]) + (X[j] * Y[i] - X[i] * Y[j])
        c2 = max((X[j] - X[i]) ** 2 + (Y[j] - Y[i]) ** 2, 1.0)
        return 0.5 * s * sign / c2

    dur = max(T[b] - T[a], 1e-3)
    mean_v = max(length / dur, 1e-6)
    k = min(3, max(1, (b - a) // 3))

    def speed(i: int, j: int) -> float:
        return (cum_len[j] - cum_len[i]) / max(T[j] - T[i], 1e-3)

    v_in = speed(a, a + k) / mean_v
    v_out = speed(b - k, b) / mean_v
    n_lows = bisect_left(lows, b) - bisect_right(lows, a)
    n_highs = bisect_left(highs, b) - bisect_right(highs, a)
    n_corners = bisect_left(turns.corners, b) - bisect_right(turns.corners, a)
    k_top = max(a + 1, min(b - 1, apex))
    v_apex = speed(k_top - 1, k_top + 1) / mean_v if b - a >= 2 else 1.0
    rests = p.cum_rest[b] - p.cum_rest[a + 1] if b > a + 1 else 0.0
    return [
        math.log(max(length, 1e-6) / max(chord, 1.0)),
        sign * turn / (2 * math.pi),
        abs_turn / (2 * math.pi),
        (ymax - max(y0, y1)) / scale,
        (min(y0, y1) - ymin) / scale,
        math.log(max(height, 1.0) / max(width, 1.0)),
        (sign * X[apex] - xmin) / max(width, 1.0),
        (y1 - y0) / scale,
        back / max(length, 1e-6),
        flat,
        area(a, b),
        area(a, apex),
        area(apex, b),
        bend_at(p, apex, a, b, BEND_SCALES[0]) / 180.0,
        bend_at(p, apex, a, b, BEND_SCALES[1]) / 180.0,
        math.degrees(math.atan2(y1 - y0, abs(x1 - x0))) / 90.0,
        math.log(max(length, 1.0) / 100.0),
        rests,
        math.log(max(v_in, 1e-3)),
        math.log(max(v_out, 1e-3)),
        n_lows / 4.0,
        n_highs / 4.0,
        back_runs(p, a, b, sign) / 4.0,
        n_corners / 4.0,
        math.log(max(v_apex, 1e-3)),
        stray_up,
        stray_down,
        top_flat,
        1.0 if at_start else 0.0,
        1.0 if at_end else 0.0,
    ]


def back_runs(p: Prefix, a: int, b: int, sign: float) -> float:
    """How many times the pen set off backwards inside a..b (its first chord excluded)."""
    lo = min(a + CHORD, b)
    cum = p.cum_enter_left if sign > 0 else p.cum_enter_right
    return float(cum[b] - cum[lo])


def bend_at(p: Prefix, i: int, a: int, b: int, k: int) -> float:
    """Bend (degrees, 0..180) at sample i between arms of k samples, kept inside a..b."""
    lo = i - k if i - k > a else a
    hi = i + k if i + k < b else b
    if lo == i or hi == i:
        return 0.0
    X, Y = p.x, p.y
    xi, yi = X[i], Y[i]
    ux, uy = xi - X[lo], yi - Y[lo]
    vx, vy = X[hi] - xi, Y[hi] - yi
    nu, nv = math.hypot(ux, uy), math.hypot(vx, vy)
    if nu < 1e-9 or nv < 1e-9:
        return 0.0
    c = (ux * vx + uy * vy) / (nu * nv)
    return math.degrees(math.acos(1.0 if c > 1.0 else -1.0 if c < -1.0 else c))
