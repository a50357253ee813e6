"""How much one page holds: exactly what a session file may hold (issue 13).

A session file is refused beyond MAX_POINTS points or MAX_DRAWING_S seconds of drawing
(doodles/io/session.py: the largest session must be read, analysed and performed in
seconds). The app's page obeys the same bounds, counted as the reader counts them (each
stroke's own time on the pen clock, rests shortened: doodles/sketch/clock.py), so every
page it autosaves or saves opens again. A stroke that fills the page ends there, as if the
pen were lifted; the next stroke turns the page like a notebook's: the full page is saved
under its own name (the Open sheet shows it), and the fresh page is the autosave.
"""

from __future__ import annotations

from collections.abc import Sequence

from doodles.config import SketchParams
from doodles.io.session import MAX_DRAWING_S, MAX_POINTS
from doodles.sketch.clock import PenClock, stroke_times

# A stroke begun with less room than this on the page starts on a fresh page instead of
# being cut short at once: about three seconds of a 200 Hz pen.
TURN_ROOM_S = 3.0
TURN_ROOM_POINTS = 600


class PageMeter:
    """Points and drawing seconds on a page, and whether the live stroke still fits."""

    def __init__(self, params: SketchParams) -> None:
        self.params = params
        self._seconds: dict[int, tuple[object, float]] = {}   # per stroke, computed once
        self._clock: PenClock | None = None
        self._base = (0, 0.0)
        self._live_points = 0

    def used(self, strokes: Sequence) -> tuple[int, float]:
        """(points, seconds) of finished strokes (anything with `.points` rows x, y, t)."""
        points, seconds, keep = 0, 0.0, {}
        for record in strokes:
            cached = self._seconds.get(id(record))
            if cached is None or cached[0] is not record:
                times = [float(p[2]) for p in record.points]
                cached = (record, stroke_times(times, self.params)[-1] if times else 0.0)
            keep[id(record)] = cached
            points += len(record.points)
            seconds += cached[1]
        self._seconds = keep
        return points, seconds

    def room_for_a_stroke(self, strokes: Sequence) -> bool:
        points, seconds = self.used(strokes)
        return points + TURN_ROOM_POINTS <= MAX_POINTS and seconds + TURN_ROOM_S <= MAX_DRAWING_S

    def begin(self, strokes: Sequence, t: float) -> None:
        """A stroke starts at time t on a page holding strokes."""
        self._base = self.used(strokes)
        self._clock = PenClock(self.params)
        self._clock(t)
        self._live_points = 1

    def fits(self, t: float) -> bool:
        """One more point at time t: does the page still hold the stroke with it?"""
        if self._clock is None:
            return True
        self._live_points += 1
        now = self._clock(t)
        return (self._base[0] + self._live_points <= MAX_POINTS
                and self._base[1] + now <= MAX_DRAWING_S)

    def end(self) -> None:
        self._clock = None
