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
import mmap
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
        self._next: tuple[np.ndarray, np.ndarray] | None = None   # _store's bigger arrays
        self._copied = 0                      # ...and how many samples they hold so far
        # spans.py's memory of the spans measured from each start (they only read samples
        # already appended, which never change): its last scan, its first side's stray
        self.scans: dict[int, tuple] = {}
        self.strays: dict[int, tuple[int, float]] = {}

    def extend(self, xs: list[float], ys: list[float], ts: list[float],
               end: int | None = None) -> None:
        """Append the track's samples that are new since the last call (up to sample end,
        if given: the stream bounds a point's work, span_parse.STREAM_MOST).

        Each sample is what _append makes of it (the same arithmetic in the same order),
        written out here over local names: every sample of every stroke costs this (4.7 ->
        3.9 us a sample on the loaded 2-core VM, a 27,000-sample chain; issue 14,
        Deliver 6)."""
        first = self.n
        stop = len(xs) if end is None else end
        if first >= stop:
            return
        if first == 0:
            self._append(float(xs[0]), float(ys[0]), float(ts[0]))
            first = 1
        X, Y, T = self.x, self.y, self.t
        cum_len, cum_dx_pos, cum_dx_neg = self.cum_len, self.cum_dx_pos, self.cum_dx_neg
        cum_cross, cum_rest, cum_flat = self.cum_cross, self.cum_rest, self.cum_flat
        cum_turn, cum_abs_turn = self.cum_turn, self.cum_abs_turn
        enter_left, enter_right = self.cum_enter_left, self.cum_enter_right
        set_off = self.set_off
        pause_s = self.pause_s
        hypot, atan2, degrees = math.hypot, math.atan2, math.degrees
        two_pi, pi = 2 * math.pi, math.pi
        flat_lo, flat_hi = FLAT_HEADING_DEG, 180 - FLAT_HEADING_DEG
        last_heading, last = self._heading, self._way
        for i in range(first, stop):
            x, y, t = float(xs[i]), float(ys[i]), float(ts[i])
            h = i - 1
            px, py, pt = X[h], Y[h], T[h]
            X.append(x)
            Y.append(y)
            T.append(t)
            dx, dy = x - px, y - py
            cum_len.append(cum_len[h] + hypot(dx, dy))
            cum_dx_pos.append(cum_dx_pos[h] + (0.0 if 0.0 > dx else dx))
            cum_dx_neg.append(cum_dx_neg[h] + (0.0 if 0.0 > -dx else -dx))
            cum_cross.append(cum_cross[h] + px * y - x * py)
            cum_rest.append(cum_rest[h] + (1.0 if t - pt > pause_s else 0.0))
            j = i - CHORD if i > CHORD else 0
            heading = atan2(y - Y[j], x - X[j])
            level = abs(degrees(heading))
            flat = level <= flat_lo or level >= flat_hi
            cum_flat.append(cum_flat[h] + (1.0 if flat else 0.0))
            turn = 0.0 if i == 1 else (heading - last_heading + pi) % two_pi - pi
            cum_turn.append(cum_turn[h] + turn)
            cum_abs_turn.append(cum_abs_turn[h] + abs(turn))
            k = i - BACK_CHORD if i > BACK_CHORD else 0
            dx_back, dy_back = x - X[k], y - Y[k]
            norm = hypot(dx_back, dy_back)
            cos = dx_back / (1e-9 if 1e-9 > norm else norm)
            way = 1 if cos > 0.5 else -1 if cos < -0.5 else last
            enter_left.append(enter_left[h] + (1.0 if way < 0 <= last else 0.0))
            enter_right.append(enter_right[h] + (1.0 if way > 0 >= last else 0.0))
            if way != last and way != 0:
                set_off[way].append(i)
            last = way
            last_heading = heading
        self._way, self._heading = last, last_heading
        self.n = stop
        self._store(first, stop)

    def _store(self, first: int, stop: int) -> None:
        """Samples first..stop-1 (appended to x and y) into the arrays ax and ay, one
        copy per batch. The arrays grow by doubling, but not all at once: from half full
        on, bigger ones fill beside them, each batch copying eight times its own size of
        the old samples over (and 1,024 more), and take over once they hold them all
        (pcost26: a doubling copied the whole stroke in one point, 12-23 ms on a
        1,000,000-sample stroke, the bench's worst point at 100,000 glitched points;
        issue 14, Deliver 6)."""
        cap = len(self.ax)
        if stop > cap:                # a batch bigger than the room left: grown at once
            size = max(256, cap)
            while size < stop:
                size *= 2
            grown = _floats(size), _floats(size)
            grown[0][:first], grown[1][:first] = self.ax[:first], self.ay[:first]
            self.ax, self.ay = grown
            self._next, self._copied = None, 0
            cap = size
        ax, ay = self.ax, self.ay
        ax[first:stop] = self.x[first:stop]
        ay[first:stop] = self.y[first:stop]
        if self._next is None and stop * 2 > cap:
            self._next, self._copied = (_floats(2 * cap), _floats(2 * cap)), 0
        if self._next is not None:
            nx, ny = self._next
            nx[first:stop], ny[first:stop] = ax[first:stop], ay[first:stop]
            done = self._copied
            upto = min(first, done + 8 * (stop - first) + 1024)
            if upto > done:
                nx[done:upto], ny[done:upto] = ax[done:upto], ay[done:upto]
            self._copied = upto
            if upto >= first:         # every sample is in the bigger arrays: theirs now
                self.ax, self.ay = nx, ny
                self._next, self._copied = None, 0

    def _append(self, x: float, y: float, t: float) -> None:
        i = self.n
        X, Y = self.x, self.y
        X.append(x)
        Y.append(y)
        self.t.append(t)
        self._store(i, i + 1)
        if i == 0:
            for cum in (self.cum_len, self.cum_turn, self.cum_abs_turn, self.cum_dx_pos,
                        self.cum_dx_neg, self.cum_flat, self.cum_cross, self.cum_rest,
                        self.cum_enter_left, self.cum_enter_right):
                cum.append(0.0)
            self.n = 1
            return
        # (written out: every sample costs this; max(u, 0.0) as `0.0 if 0.0 > u else u`,
        # which is what max does)
        h = i - 1
        px, py, pt = X[h], Y[h], self.t[h]
        dx, dy = x - px, y - py
        self.cum_len.append(self.cum_len[h] + math.hypot(dx, dy))
        self.cum_dx_pos.append(self.cum_dx_pos[h] + (0.0 if 0.0 > dx else dx))
        self.cum_dx_neg.append(self.cum_dx_neg[h] + (0.0 if 0.0 > -dx else -dx))
        self.cum_cross.append(self.cum_cross[h] + px * y - x * py)
        self.cum_rest.append(self.cum_rest[h] + (1.0 if t - pt > self.pause_s else 0.0))
        # headings of 9 px chords (i - 3 -> i): tremor at the 3 px spacing does not turn
        # them, and a cusp turns them one way in a few steps rather than by an ambiguous 180
        j = i - CHORD if i > CHORD else 0
        heading = math.atan2(y - Y[j], x - X[j])
        level = abs(math.degrees(heading))
        flat = level <= FLAT_HEADING_DEG or level >= 180 - FLAT_HEADING_DEG
        self.cum_flat.append(self.cum_flat[h] + (1.0 if flat else 0.0))
        turn = 0.0 if i == 1 else (heading - self._heading + math.pi) % (2 * math.pi) - math.pi
        self.cum_turn.append(self.cum_turn[h] + turn)
        self.cum_abs_turn.append(self.cum_abs_turn[h] + abs(turn))
        # runs left and right, with hysteresis (a 15 px chord must point within 60 degrees
        # of the way): each loop is one run backwards (thesis 4.2.5: a loop goes back over
        # itself), however round or slanted; a slow, trembling pen turns a 9 px chord
        # back and forth where a 15 px one holds its way
        k = i - BACK_CHORD if i > BACK_CHORD else 0
        dx_back, dy_back = x - X[k], y - Y[k]
        norm = math.hypot(dx_back, dy_back)
        cos = dx_back / (1e-9 if 1e-9 > norm else norm)
        last = self._way
        way = 1 if cos > 0.5 else -1 if cos < -0.5 else last
        self.cum_enter_left.append(self.cum_enter_left[h] + (1.0 if way < 0 <= last else 0.0))
        self.cum_enter_right.append(self.cum_enter_right[h] + (1.0 if way > 0 >= last else 0.0))
        if way != last and way != 0:
            self.set_off[way].append(i)
        self._way = way
        self._heading = heading
        self.n = i + 1

    def turning(self, a: int, b: int) -> tuple[float, float]:
        """Signed and absolute turning (rad) of the 9 px chords inside a..b."""
        lo = min(a + CHORD, b)
        return (float(self.cum_turn[b] - self.cum_turn[lo]),
                float(self.cum_abs_turn[b] - self.cum_abs_turn[lo]))


def _floats(size: int) -> np.ndarray:
    """An array of `size` floats (not zeroed: Prefix writes each before it is read) in an
    anonymous map, whose 4 KB pages the kernel hands out as they are first written. numpy
    asks for 2 MB pages for an array over 4 MB, and the first write into each such page
    clears all of it at once: 3.7 ms in one point on the loaded VM each time the samples
    reached a new 2 MB of ax and of ay (pcost26: bench/analysis.py's glitches at 100,000
    points; issue 14, Deliver 6: the worst single point)."""
    return np.frombuffer(mmap.mmap(-1, max(1, size) * 8), dtype=np.float64)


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
    """Every span from one of `starts` to sample b measured: one row of FEATURE_NAMES per
    start (span_features is the one-start case, so a span reads the same measured alone or
    with others).

    The measures that scan a span (its top, box, the top's flat share, each side's
    stray) scan the span's own samples, every number the one a plain scan gives (the top
    is the first highest sample, as np.argmax's; each stray's distances are worked out
    element by element alike); the rest comes from the prefix sums. In plain floats where
    the span is short (a numpy call costs what some 60 samples of plain arithmetic do),
    with arrays where it is long. Issue 14, Deliver 6: a span costs its few O(1) look-ups
    and one scan of its samples."""
    # the spans to b from several starts often share their top (the highest sample of
    # the longest is the highest of every one that reaches it): the top -> b side's stray
    # and the top's bends (their arms clipped at the span's start only within 30 px of
    # it) are then one and the same number, worked out once per call
    return np.array(span_rows(p, starts, b, turns, at_start, at_end),
                    dtype=float).reshape(len(starts), len(FEATURE_NAMES))


def span_rows(p: Prefix, starts: Sequence[int], b: int, turns: Turns,
              at_start: Sequence[bool], at_end: bool) -> list[list[float]]:
    """spans_to's rows as plain lists (the parse reads a few of their numbers one by one)."""
    shared: Shared = {}
    return [_span_row(p, a, b, turns, at_start[r], at_end, shared)
            for r, a in enumerate(starts)]


SHORT = 48      # samples: a span or side this short is scanned in plain floats


def _scan(p: Prefix, a: int, b: int) -> tuple[int, float, float, float, float]:
    """The span a..b's top (the first highest sample), its lowest y, its box's x extent,
    and the share of its samples within a sixth of its height of the top.

    Remembered per start (Prefix.scans): the parse measures the spans from one start to
    ends further and further on (its looks every few samples), and a span's scan is its
    last one's extended over the samples since (the top moves only to a higher sample
    further on, the box only grows, the lid's count goes on while the top and the bottom
    stay): the same numbers a scan of the whole span gives."""
    known = p.scans.get(a)
    if known is not None and known[0] <= b:
        b0, apex, ymax, ymin, x_lo, x_hi, lid_count = known
        if b0 == b:
            return apex, ymin, x_lo, x_hi, _lid_share(ymax, ymin, lid_count, b - a + 1)
        # the samples since, each extreme found by the builtins over their slice (pcost26:
        # one C loop each for a Python loop per sample; a span row ~4 % cheaper on the
        # bench's glitches). The same numbers as `if y > ymax: ymax, apex = y, k` sample
        # by sample: the top moves only to a strictly higher sample, the first of the
        # slice's highest (list.index), and min/max keep the running extreme on a tie as
        # `<` does
        ys = p.y[b0 + 1:b + 1]
        xs = p.x[b0 + 1:b + 1]
        top, bottom = ymax, ymin
        high, low = max(ys), min(ys)
        if high > ymax:
            ymax, apex = high, b0 + 1 + ys.index(high)
        if low < ymin:
            ymin = low
        low, high = min(xs), max(xs)
        if low < x_lo:
            x_lo = low
        if high > x_hi:
            x_hi = high
        if ymax == top and ymin == bottom:
            lid = ymax - (ymax - ymin) / 6.0
            lid_count += sum(1 for y in ys if y >= lid)
        else:
            lid_count = _lid_count(p, a, b, ymax, ymin)
    else:
        if b - a < SHORT:
            ys, xs = p.y[a:b + 1], p.x[a:b + 1]
            ymax, ymin = max(ys), min(ys)
            apex = a + ys.index(ymax)
            x_lo, x_hi = min(xs), max(xs)
        else:
            Y, X = p.ay[a:b + 1], p.ax[a:b + 1]
            apex = a + int(Y.argmax())
            ymax, ymin = float(Y[apex - a]), float(Y.min())
            x_lo, x_hi = float(X.min()), float(X.max())
        lid_count = _lid_count(p, a, b, ymax, ymin)
    if len(p.scans) >= SCANS_KEPT:               # the oldest starts: no span reaches back
        for old in sorted(p.scans)[:SCANS_KEPT // 2]:
            del p.scans[old]
    p.scans[a] = (b, apex, ymax, ymin, x_lo, x_hi, lid_count)
    return apex, ymin, x_lo, x_hi, _lid_share(ymax, ymin, lid_count, b - a + 1)


SCANS_KEPT = 256       # starts whose last scan is remembered (a parse uses MAX_SPAN or so)


def _lid_count(p: Prefix, a: int, b: int, ymax: float, ymin: float) -> int:
    """How many samples of a..b lie within a sixth of its height of its top."""
    height = ymax - ymin
    if not height > 0:
        return 0
    lid = ymax - height / 6.0
    if b - a < SHORT:
        return sum(1 for y in p.y[a:b + 1] if y >= lid)
    return int(np.count_nonzero(p.ay[a:b + 1] >= lid))


def _lid_share(ymax: float, ymin: float, count: int, samples: int) -> float:
    return float(count) / samples if ymax - ymin > 0 else 0.0


def _stray(p: Prefix, lo: int, hi: int) -> float:
    """The farthest distance of samples lo..hi from their chord, over the chord's length
    squared (0 for fewer than three samples or a chord under 1 px)."""
    xs, ys = p.x, p.y
    xi, yi = xs[lo], ys[lo]
    dx, dy = xs[hi] - xi, ys[hi] - yi
    chord = math.hypot(dx, dy)
    if hi - lo < 2 or chord < 1.0:
        return 0.0
    if hi - lo < SHORT:
        # (the largest of the distances, a first 0.0 included: what `if d > most` over
        # them keeps, as one comprehension)
        most = max([0.0] + [abs((x - xi) * dy - (y - yi) * dx)
                            for x, y in zip(xs[lo:hi + 1], ys[lo:hi + 1])])
    else:
        most = float(np.abs((p.ax[lo:hi + 1] - xi) * dy - (p.ay[lo:hi + 1] - yi) * dx).max())
    return most / (chord * chord)


def _stray_up(p: Prefix, a: int, apex: int) -> float:
    """_stray of the side from a span's start to its top, remembered per start (the spans
    from one start to further ends often share their top)."""
    known = p.strays.get(a)
    if known is not None and known[0] == apex:
        return known[1]
    if len(p.strays) >= SCANS_KEPT:
        for old in sorted(p.strays)[:SCANS_KEPT // 2]:
            del p.strays[old]
    value = _stray(p, a, apex)
    p.strays[a] = (apex, value)
    return value


Shared = dict[tuple[int, int], tuple[float, float, float]]   # (top, clip) -> its bends, stray


def _span_row(p: Prefix, a: int, b: int, turns: Turns, at_start: bool,
              at_end: bool, shared: Shared) -> list[float]:
    """One span's features: its scan (_scan, _stray) and the prefix sums. Written out
    (no helpers, max(u, v) as `v if v > u else u`, which is what max does) because every
    span the parse looks at costs this: every number is the one the plain formula gives."""
    apex, ymin, x_lo, x_hi, top_flat = _scan(p, a, b)
    lows, highs, corners = turns.lows, turns.highs, turns.corners
    X, Y, T, cum_len = p.x, p.y, p.t, p.cum_len
    x0, y0, x1, y1 = X[a], Y[a], X[b], Y[b]
    right = x1 >= x0
    sign = 1.0 if right else -1.0
    length = cum_len[b] - cum_len[a]
    chord = math.hypot(x1 - x0, y1 - y0)
    ymax = Y[apex]
    xmin, xmax = (x_lo, x_hi) if right else (-x_hi, -x_lo)    # mirrored: x -> -x
    width, height = xmax - xmin, ymax - ymin
    scale = height if height > chord else chord               # max(chord, height, width, 1)
    if width > scale:
        scale = width
    if 1.0 > scale:
        scale = 1.0
    lo = a + CHORD if a + CHORD < b else b                     # p.turning(a, b)
    turn = float(p.cum_turn[b] - p.cum_turn[lo])
    abs_turn = float(p.cum_abs_turn[b] - p.cum_abs_turn[lo])
    back = p.cum_dx_neg[b] - p.cum_dx_neg[a] if right else p.cum_dx_pos[b] - p.cum_dx_pos[a]
    n_seg = b - a if b - a > 1 else 1
    flat = (p.cum_flat[b] - p.cum_flat[a]) / n_seg
    cross = p.cum_cross
    # twice the signed area of the polygon path i..j closed by its chord, mirrored
    if b - a < 2:
        area_all = 0.0
    else:
        c2 = (x1 - x0) ** 2 + (y1 - y0) ** 2
        area_all = 0.5 * ((cross[b] - cross[a]) + (x1 * y0 - x0 * y1)) * sign / \
            (1.0 if 1.0 > c2 else c2)
    xa = X[apex]
    if apex - a < 2:
        area_up = 0.0
    else:
        c2 = (xa - x0) ** 2 + (ymax - y0) ** 2
        area_up = 0.5 * ((cross[apex] - cross[a]) + (xa * y0 - x0 * ymax)) * sign / \
            (1.0 if 1.0 > c2 else c2)
    if b - apex < 2:
        area_down = 0.0
    else:
        c2 = (x1 - xa) ** 2 + (y1 - ymax) ** 2
        area_down = 0.5 * ((cross[b] - cross[apex]) + (x1 * ymax - xa * y1)) * sign / \
            (1.0 if 1.0 > c2 else c2)
    dur = T[b] - T[a]
    if 1e-3 > dur:
        dur = 1e-3
    mean_v = length / dur
    if 1e-6 > mean_v:
        mean_v = 1e-6
    k = (b - a) // 3
    k = 3 if k > 3 else 1 if k < 1 else k                      # min(3, max(1, ...))
    dt = T[a + k] - T[a]
    v_in = (cum_len[a + k] - cum_len[a]) / (dt if dt > 1e-3 else 1e-3) / mean_v
    dt = T[b] - T[b - k]
    v_out = (cum_len[b] - cum_len[b - k]) / (dt if dt > 1e-3 else 1e-3) / mean_v
    n_lows = bisect_left(lows, b) - bisect_right(lows, a)
    n_highs = bisect_left(highs, b) - bisect_right(highs, a)
    n_corners = bisect_left(corners, b) - bisect_right(corners, a)
    if b - a >= 2:
        k_top = apex if apex < b - 1 else b - 1
        if a + 1 > k_top:
            k_top = a + 1
        dt = T[k_top + 1] - T[k_top - 1]
        v_apex = (cum_len[k_top + 1] - cum_len[k_top - 1]) / (dt if dt > 1e-3 else 1e-3) / mean_v
    else:
        v_apex = 1.0
    rests = p.cum_rest[b] - p.cum_rest[a + 1] if b > a + 1 else 0.0
    lo = a + CHORD if a + CHORD < b else b                     # back_runs(p, a, b, sign)
    enter = p.cum_enter_left if right else p.cum_enter_right
    span_len = 1e-6 if 1e-6 > length else length
    hi_y = y1 if y1 > y0 else y0
    lo_y = y1 if y1 < y0 else y0
    # the top's bends and the side after it: one per (top, start's clip) per call
    clip = apex - a if apex - a < BEND_SCALES[1] else BEND_SCALES[1]
    key = (apex, clip)
    known = shared.get(key)
    if known is None:
        known = shared[key] = (bend_at(p, apex, a, b, BEND_SCALES[0]) / 180.0,
                               bend_at(p, apex, a, b, BEND_SCALES[1]) / 180.0,
                               _stray(p, apex, b))
    tip_small, tip_wide, side_down = known
    return [
        math.log(span_len / (1.0 if 1.0 > chord else chord)),
        sign * turn / (2 * math.pi),
        abs_turn / (2 * math.pi),
        (ymax - hi_y) / scale,
        (lo_y - ymin) / scale,
        math.log((1.0 if 1.0 > height else height) / (1.0 if 1.0 > width else width)),
        (sign * xa - xmin) / (1.0 if 1.0 > width else width),
        (y1 - y0) / scale,
        back / span_len,
        flat,
        area_all,
        area_up,
        area_down,
        tip_small,
        tip_wide,
        math.degrees(math.atan2(y1 - y0, abs(x1 - x0))) / 90.0,
        math.log((1.0 if 1.0 > length else length) / 100.0),
        rests,
        math.log(1e-3 if 1e-3 > v_in else v_in),
        math.log(1e-3 if 1e-3 > v_out else v_out),
        n_lows / 4.0,
        n_highs / 4.0,
        float(enter[b] - enter[lo]) / 4.0,
        n_corners / 4.0,
        math.log(1e-3 if 1e-3 > v_apex else v_apex),
        _stray_up(p, a, apex),
        side_down,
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
