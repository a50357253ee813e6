"""Rough segmentation (thesis 4.2.2): split where the pen turns from up to down or back.

A turn counts only once the pen has come back `vertical_hysteresis_px` from its extreme,
so tremor does not split a line; the boundary is placed at the extreme itself. O(1) per
sample: the running extreme and the opposite extreme since then are all that is kept.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

Ys = Sequence[float] | np.ndarray   # the samples' heights, a list or an array


class RoughSegmenter:
    def __init__(self, hysteresis_px: float) -> None:
        self.h = hysteresis_px
        self.direction = 0          # +1 rising, -1 falling, 0 not yet known
        self.extreme = 0            # index of the highest (rising) / lowest (falling) point
        self.opposite = 0           # index of the lowest / highest point since the extreme
        self.lo = 0                 # before a direction is known: lowest and highest so far
        self.hi = 0

    def push(self, i: int, ys: Ys) -> int | None:
        """Sample i has arrived; return a new boundary index if a turn is now certain."""
        y = ys[i]
        if self.direction == 0:
            if y < ys[self.lo]:
                self.lo = i
            if y > ys[self.hi]:
                self.hi = i
            if y - ys[self.lo] >= self.h:
                return self._start(+1, self.lo, i, ys)
            if ys[self.hi] - y >= self.h:
                return self._start(-1, self.hi, i, ys)
            return None
        d = self.direction
        if (y - ys[self.extreme]) * d > 0:
            self.extreme = self.opposite = i
            return None
        if (y - ys[self.opposite]) * d < 0:
            self.opposite = i
        if (ys[self.extreme] - y) * d >= self.h:
            boundary = self.extreme
            self.direction = -d
            self.extreme = self.opposite
            self.opposite = i
            # the new extreme may itself be at i; keep scanning from here
            return boundary
        return None

    def _start(self, direction: int, first_turn: int, i: int, ys: Ys) -> int | None:
        self.direction = direction
        self.extreme = self.opposite = i
        return first_turn if first_turn > 0 else None
