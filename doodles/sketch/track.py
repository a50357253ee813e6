"""The pen track: raw points in, evenly spaced viewer-coordinate points out.

Thesis 4.2: incoming points closer than a set distance to the previous one are dropped
(jitter). We then resample the kept polyline every `resample_spacing_px` of pen path, so
that a 60 Hz mouse and a 200 Hz pen, slow and fast, give the same geometry, and corner
and curvature tests can use index offsets as distances. Screen y (down) becomes viewer y
(up) here, once, at the edge of the analysis code (SPEC section 3).

Times go through the pen's clock (clock.py, issue 13): from the stroke's first point,
never backwards, long rests bounded, as a loaded session's are. Where the pen rested (no
motion for longer than `pause_s`), the whole rest is placed before the next movement, so a
pause shows as one time gap between two neighbouring resampled points. A point that is not
a number or lies beyond clock.DRAWING_RANGE_PX is ignored. Each call to add() costs
O(1 + distance moved / spacing), at most MAX_SAMPLES_PER_POINT, whatever the input.
"""

from __future__ import annotations

import math

from doodles.config import SketchParams
from doodles.sketch.clock import PenClock, within_range

MAX_SAMPLES_PER_POINT = 200   # bounded work per input point, whatever the input


class PenTrack:
    def __init__(self, params: SketchParams) -> None:
        self.p = params
        self.xs: list[float] = []      # resampled points, viewer coordinates (y up)
        self.ys: list[float] = []
        self.ts: list[float] = []
        self.raw: list[int] = []       # raw index of the input point nearest each sample
        self.gap: list[float] = []     # length of the input step each sample lies on (px):
                                       # where input is sparse, detail finer than this is lost
        self.raw_count = 0
        self.clock = PenClock(params)
        self._kept: tuple[float, float, float, int] | None = None   # last kept point
        self._need = 0.0               # path still to travel before the next sample
        self.finished = False          # pen-up has come
        self.token_cache: dict = {}    # tokens.make_token's last answers
        self.geo_cache: dict = {}      # grammar.Context's last answers (turning, crossings...)
        # the rules analyser's work, a count no other program can disturb (bench/analysis.py,
        # tests/test_rules_cost.py): samples measured (a closing segment's corner search and
        # pieces, each token labelled, each grammar measurement of a token span), and how
        # many measurements (labels and grammar answers) were made rather than remembered
        self.work = 0
        self.measures = 0

    def __len__(self) -> int:
        return len(self.xs)

    def add(self, x: float, y: float, t: float) -> int:
        """Feed one raw point (screen px, y down; seconds). Returns how many samples it made."""
        index = self.raw_count
        self.raw_count += 1
        if not within_range(x, y):     # also NaN and infinities
            return 0
        t = self.clock(t)
        y = -y
        if self._kept is None:
            self._kept = (x, y, t, index)
            self._emit(x, y, t, index)
            self._need = self.p.resample_spacing_px
            return 1
        kx, ky, kt, kindex = self._kept
        dist = math.hypot(x - kx, y - ky)
        if dist < self.p.min_point_distance_px:
            return 0                   # thesis 4.2: jitter; the rest goes on the clock
        made = self._walk(kx, ky, kt, kindex, x, y, t, index, dist)
        self._kept = (x, y, t, index)
        return made

    def trimmed(self, s: int, e: int, params: SketchParams) -> tuple[int, int]:
        """s..e without end_trim_px at the stroke's own ends, where a flick of the pen
        at pen-down or pen-up can turn the path round in a few pixels."""
        cut = int(round(params.end_trim_px / params.resample_spacing_px))
        if e - s <= 4 * cut:
            return s, e
        lo = s + cut if s == 0 else s
        hi = e - cut if self.finished and e == len(self.xs) - 1 else e
        return lo, hi

    def finish(self) -> int:
        """Add the pen-up point as a last sample unless a sample is already close to it."""
        self.finished = True
        if self._kept is None or not self.xs:
            return 0
        kx, ky, kt, kindex = self._kept
        if math.hypot(kx - self.xs[-1], ky - self.ys[-1]) > self.p.resample_spacing_px / 3:
            self._emit(kx, ky, kt, kindex)
            return 1
        return 0

    def _walk(self, ax, ay, at, ai, bx, by, bt, bi, dist) -> int:
        spacing = self.p.resample_spacing_px
        if not math.isfinite(dist):    # cannot happen within the drawing range; never loop
            return 0
        if dist > MAX_SAMPLES_PER_POINT * spacing:
            # no hand moves this far between two samples (a glitch, a far-off point):
            # cover the jump with a bounded number of samples so the work stays bounded
            spacing = dist / MAX_SAMPLES_PER_POINT
            self._need = min(self._need, spacing)
        dt = bt - at
        rested = dt > self.p.pause_s   # the pen sat at a, then moved: the rest goes first
        made = 0
        along = self._need
        xs, ys, ts, raw, gap = self.xs, self.ys, self.ts, self.raw, self.gap   # as _emit
        while along <= dist:
            f = along / dist
            xs.append(ax + f * (bx - ax))
            ys.append(ay + f * (by - ay))
            ts.append(bt if rested else at + f * dt)
            raw.append(ai if f < 0.5 else bi)
            gap.append(dist)
            made += 1
            along += spacing
        self._need = min(along - dist, self.p.resample_spacing_px)
        return made

    def _emit(self, x: float, y: float, t: float, raw_index: int, gap: float = 0.0) -> None:
        self.xs.append(x)
        self.ys.append(y)
        self.ts.append(t)
        self.raw.append(raw_index)
        self.gap.append(gap)
