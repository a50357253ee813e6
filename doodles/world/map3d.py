"""From a 2D doodle on the screen to a doodle in the 3D world (thesis 5.1; SPEC section 7).

World: metres, y up, ground y = 0 (doodles/world/camera.py). The 3D mode is flat ground
only (a level's boxes and slopes are not used in 3D yet).

Mapping (thesis 5.1.1, Figures 5.2 and 5.3):
  1. each stroke is split into gestures by the unchanged 2D sketch analyser; a gesture's
     start and end are local minima of the stroke on the screen;
  2. those two points go to the ground by the ray from the eye through them (sPt, ePt);
  3. sPt and ePt span the vertical plane Q; every other point of the gesture is the
     intersection of its ray (the near-far line through it) with Q, giving a distance u
     along Q from sPt and a height h above the ground.

Ambiguities (thesis 5.1.2), resolved as the thesis's prototype does:
  * Gestures (Figure 5.4): a stroke is ALWAYS read as gestures between consecutive local
    minima, each in its own vertical plane Q. A spike is a spike (a stiff walk or stomping
    jump in Q), never two line gestures along the ground.
  * Direction (Figure 5.5): ALL TRAVEL IS FORWARD. Each gesture's direction of travel is
    sPt -> ePt and the character always faces it; two arcs drawn in opposite directions
    are two forward steps with a sharp turn between them, never a backward step. Even
    a gesture drawn right-to-left on the screen becomes forward travel.

The 3D doodle is handed to the 2D synthesis "unrolled": all the planes Q laid end to end
along one straight forward axis, u in metres -> x = UNROLL_START_X + u * PX_PER_M screen px,
h -> y = UNROLL_GROUND_Y - h * PX_PER_M, the times unchanged. So the 2D analyser and
motion parser see exactly the doodle as it stands in each plane Q, always going right.
`Mapped.world_at(u)` turns a distance along the unrolled axis back into a ground point.
A gap between strokes (the next stroke starting somewhere else) is a straight segment
from where the last one ended to where the new one starts.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import Config, default_config
from doodles.sketch.analyzer import analyze_stroke
from doodles.world.camera import Camera

PX_PER_M = 130.0            # character pixels per world metre (the default Stick is 1.8 m)
UNROLL_START_X = 200.0      # where the unrolled doodle starts, screen px
UNROLL_GROUND_Y = 620.0     # the unrolled ground, screen px (y down)
_PARALLEL = 1e-6


@dataclass(frozen=True)
class Segment:
    """One straight piece of the path on the ground: from `start`, `length` m along `dir`."""

    u0: float                      # distance along the unrolled axis where it starts (m)
    start: tuple[float, float, float]
    direction: tuple[float, float, float]   # unit, horizontal
    length: float
    gesture: bool = True           # False: a gap between strokes

    def point(self, u: float) -> np.ndarray:
        return np.asarray(self.start) + (u - self.u0) * np.asarray(self.direction)


@dataclass(frozen=True)
class Mapped:
    strokes: tuple[tuple[tuple[float, float, float], ...], ...]   # unrolled, px, y down
    segments: tuple[Segment, ...]
    gesture_ends: tuple[tuple[float, float, float], ...]   # ePt of every gesture, in order
    gesture_starts: tuple[tuple[float, float, float], ...]
    camera: Camera | None = None
    raw: tuple[tuple[tuple[float, float, float], ...], ...] = ()   # the screen strokes

    def ground_of(self, stroke: int, index: int) -> np.ndarray | None:
        """Where the ray through raw point `index` of `stroke` meets the ground."""
        if self.camera is None or not 0 <= stroke < len(self.raw):
            return None
        pts = self.raw[stroke]
        if not 0 <= index < len(pts):
            return None
        return self.camera.ground_point(pts[index][0], pts[index][1])

    def world_at(self, u: float) -> np.ndarray:
        """The ground point at distance u (m) along the unrolled axis."""
        if not self.segments:
            return np.array([u, 0.0, 0.0])
        for seg in self.segments:
            if u < seg.u0 + seg.length:
                return seg.point(u)
        return self.segments[-1].point(u)


def heading_of(direction: Sequence[float]) -> float:
    """Heading angle (radians) of a horizontal direction: atan2(z, x)."""
    return math.atan2(direction[2], direction[0])


def _ground_dir(camera: Camera) -> np.ndarray:
    right, _, _ = camera.basis()
    flat = np.array([right[0], 0.0, right[2]])
    n = float(np.linalg.norm(flat))
    return flat / n if n > 1e-9 else np.array([1.0, 0.0, 0.0])


def _in_plane(camera: Camera, sx: float, sy: float, start: np.ndarray,
              direction: np.ndarray) -> tuple[float, float]:
    """(u along Q from start, height) of screen point (sx, sy) in the vertical plane Q."""
    origin, ray = camera.ray(sx, sy)
    normal = np.array([-direction[2], 0.0, direction[0]])
    denom = float(ray @ normal)
    if abs(denom) > _PARALLEL:
        t = float((start - origin) @ normal) / denom
        if t > 0:
            hit = origin + t * ray
            return float((hit - start) @ direction), max(float(hit[1]), 0.0)
    # the ray runs along Q (a gesture drawn straight into the screen): its ground point
    hit = camera.ground_point(sx, sy)
    return float((hit - start) @ direction), 0.0


def map_strokes(strokes: Sequence[Sequence[Sequence[float]]], camera: Camera,
                config: Config | None = None) -> Mapped:
    """Map screen strokes ([x, y, t] px, y down) into planes Q and unroll them (module doc)."""
    config = config or default_config()
    segments: list[Segment] = []
    starts: list[tuple[float, float, float]] = []
    ends: list[tuple[float, float, float]] = []
    out_strokes = []
    raw = []
    u_end = 0.0
    last_end: np.ndarray | None = None
    last_dir = _ground_dir(camera)
    for stroke in strokes:
        pts = [tuple(float(v) for v in p) for p in stroke]
        raw.append(tuple(pts))
        if not pts:
            out_strokes.append(())
            continue
        gestures = list(analyze_stroke(pts, config.sketch).gestures)
        spans = [(g.start, g.end) for g in gestures] or [(0, len(pts) - 1)]
        planes = []            # (u0, start point, direction) per span
        for a, b in spans:
            s = camera.ground_point(pts[a][0], pts[a][1])
            e = camera.ground_point(pts[b][0], pts[b][1])
            if last_end is None:
                last_end = s
            gap = float(np.linalg.norm(s - last_end))
            if gap > 1e-6:
                gdir = (s - last_end) / gap
                segments.append(Segment(u_end, tuple(last_end), tuple(gdir), gap, False))
                u_end += gap
            length = float(np.linalg.norm(e - s))
            direction = (e - s) / length if length > 1e-6 else last_dir
            segments.append(Segment(u_end, tuple(s), tuple(direction), length))
            starts.append(tuple(s))
            ends.append(tuple(e))
            planes.append((u_end, s, direction))
            u_end += length
            last_end, last_dir = e, direction
        out = []
        k = 0
        for j, (sx, sy, t) in enumerate(pts):
            while k + 1 < len(spans) and j > spans[k][1]:
                k += 1
            u0, s, direction = planes[k]
            u, h = _in_plane(camera, sx, sy, s, direction)
            out.append((UNROLL_START_X + (u0 + u) * PX_PER_M,
                        UNROLL_GROUND_Y - h * PX_PER_M, t))
        out_strokes.append(tuple(out))
    return Mapped(tuple(out_strokes), tuple(segments), tuple(ends), tuple(starts), camera,
                  tuple(raw))
