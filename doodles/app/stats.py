"""Frame times: percentiles for the report, and drift for the soak bench."""

from __future__ import annotations

import numpy as np


class FrameStats:
    """Seconds per frame, kept as a growing float array (amortised, no per-frame lists)."""

    def __init__(self) -> None:
        self._times = np.zeros(4096)
        self.count = 0

    def add(self, seconds: float) -> None:
        if self.count == len(self._times):
            self._times = np.concatenate([self._times, np.zeros(len(self._times))])
        self._times[self.count] = seconds
        self.count += 1

    def ms(self, start: int = 0, stop: int | None = None) -> np.ndarray:
        return self._times[start : self.count if stop is None else stop] * 1000.0

    def summary(self, start: int = 0) -> dict:
        """{"frames", "frame_ms_p50", "frame_ms_p99"} over frames[start:]."""
        ms = self.ms(start)
        if not len(ms):
            return {"frames": 0, "frame_ms_p50": 0.0, "frame_ms_p99": 0.0}
        return {
            "frames": int(len(ms)),
            "frame_ms_p50": round(float(np.percentile(ms, 50)), 3),
            "frame_ms_p99": round(float(np.percentile(ms, 99)), 3),
        }
