"""What a 3D session holds (no pygame): its finished strokes, as drawn and in the world,
and the redo stack (doodles/app/stage3d.py draws and performs them)."""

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
    """The finished strokes and the redo stack (each stroke one undo step)."""

    def __init__(self) -> None:
        self.strokes: list[Stroke3D] = []
        self.undone: list[Stroke3D] = []
        self.live: list[tuple[float, float, float]] | None = None

    @property
    def can_undo(self) -> bool:
        return bool(self.strokes)

    @property
    def can_redo(self) -> bool:
        return bool(self.undone)

    def motions(self) -> tuple[Motion, ...]:
        return tuple(m for s in self.strokes for m in s.plan.motions)
