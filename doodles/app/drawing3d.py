"""What a 3D session holds (no pygame): its finished strokes, as drawn and in the world,
and the undo and redo snapshots (doodles/app/stage3d.py draws and performs them)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from doodles.motion.types import Motion
from doodles.world.camera import Camera
from doodles.world.plan3d import Plan3D


@dataclass(frozen=True)
class Stroke3D:
    """One finished stroke: as drawn (scene px, under `camera`) and in the world."""

    points: tuple[tuple[float, float, float], ...]
    camera: Camera
    path: np.ndarray
    plan: Plan3D

    def point_list(self) -> list[list[float]]:
        return [list(p) for p in self.points]


@dataclass(frozen=True)
class Seen:
    points: tuple[tuple[float, float, float], ...]


class Drawing3D:
    """The finished strokes and undo/redo as snapshots, like the 2D Drawing (each stroke
    one step, and a clear one step too: undo brings a cleared page back)."""

    def __init__(self, undo_levels: int = 50) -> None:
        self.strokes: list[Stroke3D] = []
        self.live: list[tuple[float, float, float]] | None = None
        self.undo_levels = undo_levels
        self._undo: list[tuple[Stroke3D, ...]] = []
        self._redo: list[tuple[Stroke3D, ...]] = []

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        return bool(self._redo)

    def change(self, strokes: list[Stroke3D]) -> None:
        """A new page (a stroke added, a clear): one undo step."""
        self._undo.append(tuple(self.strokes))
        del self._undo[: -self.undo_levels]
        self._redo.clear()
        self.strokes = list(strokes)

    def adopt(self, strokes: list[Stroke3D]) -> None:
        """A page taken over (Drawing.adopt): undo takes its strokes back one at a time."""
        self.strokes = list(strokes)
        self._undo = [tuple(self.strokes[:n]) for n in range(len(self.strokes))]
        del self._undo[: -self.undo_levels]
        self._redo = []

    def undo(self) -> bool:
        if not self._undo:
            return False
        self._redo.append(tuple(self.strokes))
        self.strokes = list(self._undo.pop())
        return True

    def redo(self) -> bool:
        if not self._redo:
            return False
        self._undo.append(tuple(self.strokes))
        self.strokes = list(self._redo.pop())
        return True

    def motions(self) -> tuple[Motion, ...]:
        return tuple(m for s in self.strokes for m in s.plan.motions)
