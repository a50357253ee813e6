"""The cached layers of the picture: the scene's background and the ink baked onto it.

Each frame starts by blitting one opaque window-sized surface (scene + every stroke so
far); only what moves (the character, the trail, the pen) is drawn on top. A new stroke
segment is added to the cached surface as it is drawn; a recognised doodle is repainted
once, in its colour with its marker shape. The cache is rebuilt only on resize, undo,
clear and open.

The work is bounded by the drawing's points, never by the numbers in them (issue 13): a
point far away (a stroke through x = 1e9 in a file) is clamped to a band round the window
before it reaches pygame, and markers are found per point, not per pixel of pen path.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np
import pygame

from doodles.config import AppParams
from doodles.render.doodle import draw_marker, marker_indices, paint_gesture, polyline
from doodles.render.draw import draw_scene
from doodles.sketch.types import Gesture
from doodles.world.scene import Scene

from . import palette
from .live import StrokeRecord

__all__ = ["InkLayer", "View", "draw_marker", "marker_indices"]  # the 3D stage uses them

# Window pixels are clamped to this far outside the window (pygame takes C ints; a segment
# to a point farther away is drawn towards the clamped point, which is off screen anyway).
PX_LIMIT = 1 << 20


class View:
    """Scene pixels to window pixels: uniform scale, centred (letterboxed)."""

    def __init__(self, scene_size: tuple[int, int], window_size: tuple[int, int]) -> None:
        sw, sh = scene_size
        ww, wh = window_size
        self.window_size = window_size
        self.scale = min(ww / sw, wh / sh)
        self.offset = ((ww - sw * self.scale) / 2.0, (wh - sh * self.scale) / 2.0)
        self.rect = pygame.Rect(
            round(self.offset[0]),
            round(self.offset[1]),
            round(sw * self.scale),
            round(sh * self.scale),
        )

    def to_scene(self, x: float, y: float) -> tuple[float, float]:
        return (x - self.offset[0]) / self.scale, (y - self.offset[1]) / self.scale

    def px(self, x: float, y: float) -> tuple[int, int]:
        return (
            _clamp_px(x * self.scale + self.offset[0] + 0.5),
            _clamp_px(y * self.scale + self.offset[1] + 0.5),
        )

    def px_many(self, points: np.ndarray) -> list[tuple[int, int]]:
        """Many scene points (n x >=2) to window pixels, in one numpy step."""
        arr = np.asarray(points, dtype=float)
        arr = arr.reshape(-1, arr.shape[-1] if len(arr) else 2)
        with np.errstate(invalid="ignore", over="ignore"):
            xy = np.nan_to_num(arr[:, :2] * self.scale + self.offset, nan=0.0)
        xy = np.rint(np.clip(xy, -PX_LIMIT, PX_LIMIT)).astype(int)
        return list(map(tuple, xy.tolist()))


def _clamp_px(value: float) -> int:
    if value != value:  # NaN
        return 0
    return int(min(max(value, -PX_LIMIT), PX_LIMIT))


class InkLayer:
    """Background and strokes, cached in one opaque surface the size of the window."""

    def __init__(self, scene: Scene, view: View, params: AppParams) -> None:
        self.scene: Scene | None = scene
        self.view, self.params = view, params
        self.background = (
            pygame.Surface(view.window_size).convert()
            if pygame.display.get_surface()
            else pygame.Surface(view.window_size)
        )
        self.background.fill(palette.LETTERBOX)
        draw_scene(self.background.subsurface(view.rect), scene, view.scale)
        self.surface = self.background.copy()

    @classmethod
    def over(cls, surface: pygame.Surface, view: View, params: AppParams) -> InkLayer:
        """Ink painted straight onto `surface` (the 3D stage's background, seen through
        `view`), with no scene of its own behind it."""
        layer = cls.__new__(cls)
        layer.scene, layer.view, layer.params = None, view, params
        layer.background = layer.surface = surface
        return layer

    def width(self, px: float) -> int:
        return max(1, int(round(px * self.view.scale)))

    def rebuild(
        self,
        strokes: Iterable[StrokeRecord],
        live: Sequence[tuple[float, float, float]] = (),
        live_gestures: Sequence[Gesture] = (),
    ) -> None:
        """Repaint every stroke (after undo, clear, open)."""
        self.surface.blit(self.background, (0, 0))
        for record in strokes:
            self.paint_stroke(record.points, record.gestures)
        if live:
            self.paint_stroke(np.asarray(live, dtype=float).reshape(-1, 3), live_gestures)

    def paint_stroke(self, points: np.ndarray, gestures: Sequence[Gesture]) -> None:
        pts = self.view.px_many(points)
        self._polyline(pts, palette.INK, self.width(self.params.ink_width_px))
        for gesture in gestures:
            self.paint_gesture(points, gesture)

    def add_segment(self, a: Sequence[float], b: Sequence[float]) -> None:
        """One new piece of the stroke being drawn, in plain ink."""
        w = self.width(self.params.ink_width_px)
        pa, pb = self.view.px(a[0], a[1]), self.view.px(b[0], b[1])
        pygame.draw.line(self.surface, palette.INK, pa, pb, w)
        pygame.draw.circle(self.surface, palette.INK, pb, max(1, w // 2))

    def add_dot(self, a: Sequence[float]) -> None:
        w = self.width(self.params.ink_width_px)
        pygame.draw.circle(self.surface, palette.INK, self.view.px(a[0], a[1]), max(1, w // 2))

    def mark_start(self, a: Sequence[float], colour) -> None:
        """Where a stroke began, ringed in the colour of the character it drives (a scene of
        several characters, issue 18)."""
        w = self.width(self.params.gesture_width_px)
        pygame.draw.circle(self.surface, colour, self.view.px(a[0], a[1]), 2 * w,
                           max(2, w // 2))

    def paint_gesture(self, points: np.ndarray, gesture: Gesture) -> None:
        """A recognised doodle: thick line in its colour, its marker shape along it."""
        lo, hi = max(0, gesture.start), min(len(points) - 1, gesture.end)
        if hi <= lo:
            return
        part = np.asarray(points[lo : hi + 1], dtype=float)
        paint_gesture(self.surface, self.view.px_many(part), part, gesture.kind,
                      self.width(self.params.gesture_width_px), self.params.marker_spacing_px)

    def _polyline(self, pts: list[tuple[int, int]], colour, width: int) -> None:
        polyline(self.surface, pts, colour, width)
