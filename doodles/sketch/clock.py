"""The pen's clock and its reach: raw points in, stroke time and checked places out.

Issue 13 (never hang): the work after this (resampled samples, motion frames, GIF frames)
grows with time and distance, so a clock or a coordinate that is absurd must not reach it.
Every way a stroke comes in goes through here: a session file as it is loaded
(doodles/io/session.py), `pipeline.analyze`, and the app's own pen point by point
(PenTrack). A replay and the live drawing therefore see the same times.

Times (thesis 4.3.2: the time taken to draw is the time taken to move, so only what is
absurd is cut):
  * a stroke's time runs from its first point, whatever the clock's origin (a Unix epoch,
    a month of uptime), so no digits are lost to a large origin;
  * it never runs backwards: a backwards, repeated or non-finite time is the latest time
    so far (as the analyser always did);
  * a step longer than pause_s is a rest (the pen still on the glass). It stays a pause
    (at least pause_s, so it still splits a line into shuffle steps, thesis 6.1.4), but a
    stroke's rests together add at most rest_max_s beyond that: one long rest counts up to
    pause_s + rest_max_s, later ones as bare pauses. An hour with the pen down is not an
    hour of standing still;
  * a session whose steps are mostly rests was not timed in seconds (milliseconds written
    as seconds, a clock run on to 1e300): it is read in its unit, or at a pen's sample
    rate (seconds_per_tick), so it plays for as long as it was drawn, not a pause per
    point. The app's own pen counts seconds, so its live clock (PenClock) never scales;
  * in a session, the wait between two strokes counts at most rest_max_s (the app's replay
    waits less still, app.stroke_gap_max_s).
Places: a point farther than DRAWING_RANGE_PX from the origin on either axis is no
drawing; a file is refused for it (io/session.py), the live pen ignores it like a point
that is not a number. It is a guard, not a setting: the largest screens are ~8000 px wide.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from doodles.config import SketchParams

Point = tuple[float, float, float]
# Far beyond any screen, and small enough that nothing downstream overflows or takes long:
# a jump as tall as this is still planned and played in well under a second.
DRAWING_RANGE_PX = 20_000.0


class PenClock:
    """One stroke's clock: feed raw times in order, get stroke times (s from its start)."""

    def __init__(self, params: SketchParams) -> None:
        self.pause_s = params.pause_s
        self.rest_max_s = params.rest_max_s
        self.latest_raw = -math.inf    # the latest raw time so far (the clock's "now")
        self.now = 0.0                 # ...and its stroke time
        self.rested = 0.0              # rest beyond pause_s counted so far (<= rest_max_s)

    def __call__(self, raw: float) -> float:
        raw = float(raw)
        if not math.isfinite(raw):
            return self.now
        if self.latest_raw == -math.inf:   # the first point with a time: stroke time 0
            self.latest_raw = raw
            return self.now
        step = raw - self.latest_raw       # may be inf (1e308 - -1e308): still a rest
        if step <= 0.0 or step != step:
            return self.now
        self.latest_raw = raw
        if step > self.pause_s:
            extra = min(step - self.pause_s, self.rest_max_s - self.rested)
            self.rested += extra
            step = self.pause_s + extra
        self.now += step
        return self.now


# A session's clock counting something other than seconds (seconds_per_tick): a drawn stroke
# has dozens of steps; one with fewer says nothing of the clock (two points an hour apart
# are a real rest).
UNITS_MIN_STEPS = 4
UNITS = (1e3, 1e6, 1e9)              # milliseconds, microseconds, nanoseconds
NOMINAL_STEP_S = 1.0 / 60.0          # the slowest pens' sample period (60 Hz)


def seconds_per_tick(strokes: Sequence[Sequence[float]], params: SketchParams) -> float:
    """Seconds per tick of the clock that timed these strokes' points (each a list of raw
    times): 1, unless most of the steps are rests. No pen rests at most of its samples (one
    that reports only as it moves still reports every few px), so such a clock does not
    count seconds: it counts milliseconds, micro- or nanoseconds when dividing by one of
    UNITS brings its median step under pause_s (the smallest such unit); any other (a clock
    run on to 1e300) is scaled so its median step is NOMINAL_STEP_S. Its rhythm is kept
    either way, pauses included (thesis 4.3.2: drawing time is motion time); read as
    seconds, every step was a pause and a 2 s stroke played for 26 s."""
    steps: list[float] = []
    for times in strokes:
        finite = [float(t) for t in times if math.isfinite(t)]
        stroke = [b - a for a, b in zip(finite, finite[1:], strict=False) if b > a]
        if len(stroke) >= UNITS_MIN_STEPS:
            steps += stroke
    if not steps:
        return 1.0
    steps.sort()
    median = steps[(len(steps) - 1) // 2]          # the lower median: a step there was
    if median <= params.pause_s or not math.isfinite(median):
        return 1.0
    for unit in UNITS:
        if median / unit <= params.pause_s:
            return 1.0 / unit
    return NOMINAL_STEP_S / median


def in_seconds(times: Sequence[float], scale: float, origin: float) -> list[float]:
    """Raw times as seconds since origin (a raw time), at `scale` seconds per tick."""
    if scale == 1.0:
        return [float(t) for t in times]
    return [(float(t) - origin) * scale for t in times]


def stroke_times(times: Sequence[float], params: SketchParams) -> list[float]:
    """A stroke's raw times, in seconds, as stroke times (PenClock over all of them)."""
    clock = PenClock(params)
    return [clock(t) for t in times]


def clocked(times: Sequence[float], params: SketchParams) -> list[float]:
    """stroke_times kept at the stroke's own start (its first finite time; 0 if none): for
    callers whose times are on a session's timeline (the app's strokes)."""
    first = next((float(t) for t in times if math.isfinite(t)), 0.0)
    return [first + t for t in stroke_times(times, params)]


def session_strokes(strokes: Sequence[Sequence[Sequence[float]]],
                    params: SketchParams) -> tuple[tuple[Point, ...], ...]:
    """Strokes on one timeline from 0: each stroke's own time (stroke_times) after the
    previous stroke's end plus the wait between them, at most rest_max_s. Applying it
    again changes nothing."""
    out: list[tuple[Point, ...]] = []
    offset = 0.0
    previous_raw_end: float | None = None
    scale, origin = session_clock(strokes, params)
    for stroke in strokes:
        if not len(stroke):
            out.append(())
            continue
        raw = in_seconds([p[2] for p in stroke], scale, origin)
        first = next((t for t in raw if math.isfinite(t)), None)
        if previous_raw_end is not None and first is not None:
            gap = first - previous_raw_end
            offset += min(gap, params.rest_max_s) if gap > 0 else 0.0
        times = stroke_times(raw, params)
        out.append(tuple((float(p[0]), float(p[1]), offset + t)
                         for p, t in zip(stroke, times, strict=True)))
        offset += times[-1]
        ends = [t for t in raw if math.isfinite(t)]
        if ends:
            previous_raw_end = max(ends)
    return tuple(out)


def session_clock(strokes: Sequence[Sequence[Sequence[float]]],
                  params: SketchParams) -> tuple[float, float]:
    """(seconds per tick, the first finite raw time) of a session's strokes' clock."""
    scale = seconds_per_tick([[p[2] for p in s] for s in strokes], params)
    origin = next((float(p[2]) for s in strokes for p in s if math.isfinite(p[2])), 0.0)
    return scale, origin


def within_range(x: float, y: float) -> bool:
    """Is (x, y) a place one can draw (finite, within DRAWING_RANGE_PX on both axes)?"""
    return abs(x) <= DRAWING_RANGE_PX and abs(y) <= DRAWING_RANGE_PX
