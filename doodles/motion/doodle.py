"""The literal content of one gesture (thesis A.1): its ends, apex and times, screen px.

What motion parsing reads of a gesture, and the size test every trigger shares (thesis
4.3.1: a step has its apex below jump_threshold and its span below max_step_length).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from doodles.sketch.clock import DRAWING_RANGE_PX
from doodles.sketch.types import Gesture

if TYPE_CHECKING:    # the scene is passed in; world/ is a layer above (tests/test_layers.py)
    from doodles.world.scene import Scene


@dataclass(frozen=True)
class Doodle:
    """The literal content of one gesture (thesis A.1): ends, apex and times, screen px."""

    gesture: Gesture
    x0: float
    x1: float
    apex_x: float
    apex_y: float
    t0: float
    t1: float
    centre: tuple[float, float] = (0.0, 0.0)    # the middle of its drawn points' box (a loop's)
    # the x extent of its drawn top (the points within top_band_px of the highest): a hat's
    # bar, a box drawn as a square arc; a round arc's is a few px about its apex (SPEC 5:
    # the apex is the height the feet clear, along all of the top the child drew)
    top_x: tuple[float, float] = (0.0, 0.0)


def highest(doodles: Sequence[Doodle], scene: Scene) -> Doodle:
    """The doodle whose apex is highest above the ground under it (jump_threshold is a
    height above the local ground, SPEC 5 and issue 8)."""
    return max(doodles, key=lambda d: scene.ground_at(d.apex_x) - d.apex_y)


def span_of(doodles: Sequence[Doodle]) -> float:
    """How far the doodles travel, first start to last end (px, unsigned)."""
    return abs(doodles[-1].x1 - doodles[0].x0)


def is_low(doodles: Sequence[Doodle], scene: Scene) -> bool:
    """The highest apex is below jump_threshold above the ground under it."""
    top = highest(doodles, scene)
    return scene.ground_at(top.apex_x) - top.apex_y < scene.jump_threshold


def step_sized(doodles: Sequence[Doodle], scene: Scene) -> bool:
    """Thesis 4.3.1: apex below jump_threshold and span below max_step_length."""
    return is_low(doodles, scene) and span_of(doodles) < scene.max_step_length


def apex_place(doodles: Sequence[Doodle], scene: Scene) -> float:
    """Where the highest apex lies along the span in drawing order: 0 at the start, 1 at
    the end (0.5 for doodles with no span)."""
    first, last = doodles[0], doodles[-1]
    top = highest(doodles, scene)
    span = last.x1 - first.x0
    where = (top.apex_x - first.x0) / span if span else 0.5
    return min(1.0, max(0.0, where))


def doodle_of(g: Gesture, xs: np.ndarray, ys: np.ndarray, ts: np.ndarray,
              apex_band: float, scene: Scene, top_band_px: float = 8.0) -> Doodle:
    """Ends, apex and times of a gesture, from the raw points.

    The apex is the point highest above the ground under it (on flat ground simply the
    highest; on a hill, not the uphill end); its x is the middle of the points within
    apex_band of the doodle's height from the top, so tremor on a flat top does not throw
    it from one end of the top to the other. Its drawn top (top_x: what a hop's feet clear,
    behaviours.tuck) is the points within top_band_px of the highest: within apex_band (a
    share of the height, 3.4 px for a 68 px hat) a hand-drawn bar sloping by a few px had
    its top end 30-70 px short of the bar's end, and past there the tuck let the feet down
    through the rest of the bar (stress 237 #2: 29 px under it).
    """
    a, b = g.start, g.end
    seg_x, seg_y = xs[a:b + 1], ys[a:b + 1]
    drawn = (np.abs(seg_x) <= DRAWING_RANGE_PX) & (np.abs(seg_y) <= DRAWING_RANGE_PX)
    if not drawn.all():          # points the analyser ignored (clock.py) make no apex
        seg_x, seg_y = seg_x[drawn], seg_y[drawn]
    lift = scene.grounds_at(seg_x) - seg_y
    top = int(np.argmax(lift))
    height = max(float(lift[top] - lift.min()), 0.0)
    near = seg_x[lift >= lift[top] - max(1.0, apex_band * height)]
    bar = seg_x[lift >= lift[top] - max(1.0, top_band_px)]
    centre = (0.5 * float(seg_x.min() + seg_x.max()), 0.5 * float(seg_y.min() + seg_y.max()))
    return Doodle(g, float(xs[a]), float(xs[b]), float(near.mean()), float(seg_y[top]),
                  float(ts[a]), float(ts[b]), centre, (float(bar.min()), float(bar.max())))


def stroke_arrays(stroke: Sequence[Sequence[float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, y and non-decreasing t of a stroke as float arrays (odd clocks clamped)."""
    if len(stroke) == 0:
        empty = np.zeros(0)
        return empty, empty, empty
    arr = np.asarray(stroke, dtype=float).reshape(-1, 3)
    ts = arr[:, 2].copy()
    ts[~np.isfinite(ts)] = -np.inf
    ts = np.maximum.accumulate(ts)
    ts[~np.isfinite(ts)] = 0.0
    return arr[:, 0], arr[:, 1], ts
