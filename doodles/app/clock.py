"""Clocks: real time for the window, virtual time for headless and uncapped runs.

Every input event is stamped with clock.now() when it is read (pygame events carry no
timestamp and get_ticks() is whole milliseconds). A VirtualClock advances by exactly one
frame per frame, so a headless run is deterministic and as fast as the machine allows.
"""

from __future__ import annotations

import time
from typing import Protocol


class Clock(Protocol):
    def now(self) -> float: ...

    def frame_done(self, frame_s: float) -> None: ...


class RealClock:
    """time.perf_counter(); frame_done sleeps to keep at most fps_cap frames a second."""

    def __init__(self, fps_cap: float | None = None) -> None:
        self.period_s = 1.0 / fps_cap if fps_cap else 0.0
        self._next = time.perf_counter()

    def now(self) -> float:
        return time.perf_counter()

    def frame_done(self, frame_s: float) -> None:
        if not self.period_s:
            return
        self._next += self.period_s
        wait = self._next - time.perf_counter()
        if wait > 0:
            time.sleep(wait)
        else:  # running late: do not try to catch up frames
            self._next = time.perf_counter()

    def restart(self) -> None:
        """After a rest (the loop slept for an event): the next frame's period starts now."""
        self._next = time.perf_counter()


class VirtualClock:
    """Time that moves only when told: one frame of 1/fps seconds per frame_done()."""

    def __init__(self, fps: float = 60.0, start_s: float = 0.0) -> None:
        self.period_s = 1.0 / fps
        self.t = start_s

    def now(self) -> float:
        return self.t

    def frame_done(self, frame_s: float) -> None:
        self.t += self.period_s

    def advance(self, seconds: float) -> None:
        self.t += seconds
