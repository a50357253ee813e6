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
h -> y = UNROLL_GROUND_Y - h * PX_PER_M, the times unchanged. So the motion parser and the
controllers see the doodle as it stands in each plane Q, always going right.
The gestures are the ones found on the SCREEN (thesis 5.1.1: the screen's local minima
start and end them), kept in `Mapped.gestures` with their direction set to "right"
(forward). The unrolled doodle is not analysed again: its shapes are the screen's seen at
another size, and a second analysis could cut it at other points than the screen's
minima, so a motion would end where no gesture end ray meets the ground.
`Mapped.world_at(u)` turns a distance along the unrolled axis back into a ground point.
A gap between strokes (the next stroke starting somewhere else) is a straight segment
from where the last one ended to where the new one starts.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import Config, default_config
from doodles.sketch.analyzer import analyze_stroke
from doodles.sketch.clock import DRAWING_RANGE_PX
from doodles.sketch.types import Gesture
from doodles.world.camera import Camera

PX_PER_M = 130.0            # character pixels per world metre (the default Stick is 1.8 m)
UNROLL_START_X = 200.0      # where the unrolled doodle starts, screen px
UNROLL_GROUND_Y = 620.0     # the unrolled ground, screen px (y down)
MAX_HEIGHT_M = 6.0          # a doodle point above the horizon may meet Q very high: cap it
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
    gestures: tuple[tuple[Gesture, ...], ...] = ()   # per stroke, found on the screen

    @property
    def origin(self) -> np.ndarray:
        """Where the unrolled axis starts on the ground (u = 0)."""
        return self.world_at(0.0)

    def ground_of(self, stroke: int, index: int) -> np.ndarray | None:
        """Where the ray through raw point `index` of `stroke` meets the ground."""
        if self.camera is None or not 0 <= stroke < len(self.raw):
            return None
        pts = self.raw[stroke]
        if not 0 <= index < len(pts):
            return None
        return self.camera.ground_point(pts[index][0], pts[index][1])

    def world_path(self, stroke: int = 0) -> np.ndarray:
        """A mapped stroke's points in the world (n x 3, metres): each in its plane Q."""
        pts = np.asarray(self.strokes[stroke], dtype=float).reshape(-1, 3)
        u = (pts[:, 0] - UNROLL_START_X) / PX_PER_M
        if not self.segments:
            ground = np.column_stack((u, np.zeros_like(u), np.zeros_like(u)))
        else:
            ends = np.array([seg.u0 + seg.length for seg in self.segments])
            k = np.minimum(np.searchsorted(ends, u, side="right"), len(ends) - 1)
            starts = np.array([seg.start for seg in self.segments])[k]
            dirs = np.array([seg.direction for seg in self.segments])[k]
            u0 = np.array([seg.u0 for seg in self.segments])[k]
            ground = starts + (u - u0)[:, None] * dirs
        ground[:, 1] = (UNROLL_GROUND_Y - pts[:, 1]) / PX_PER_M
        return ground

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


def _in_plane(camera: Camera, pts: np.ndarray, start: np.ndarray,
              direction: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(u along Q from start, height) of screen points (n x >=2) in the vertical plane Q."""
    right, up, forward = camera.basis()
    origin = np.asarray(camera.eye, dtype=float)
    rays = (forward * camera.focal_px + np.outer(pts[:, 0] - camera.width / 2.0, right)
            - np.outer(pts[:, 1] - camera.height / 2.0, up))
    rays /= np.linalg.norm(rays, axis=1)[:, None]
    normal = np.array([-direction[2], 0.0, direction[0]])
    denom = rays @ normal
    ok = np.abs(denom) > _PARALLEL
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(ok, float((start - origin) @ normal) / np.where(ok, denom, 1.0), -1.0)
    hit = origin + t[:, None] * rays
    u = (hit - start) @ direction
    h = np.maximum(hit[:, 1], 0.0)
    for i in np.flatnonzero(t <= 0):   # the ray runs along Q (drawn straight into the
        g = camera.ground_point(pts[i, 0], pts[i, 1])   # screen): its ground point
        u[i], h[i] = float((g - start) @ direction), 0.0
    return u, h


def map_strokes(strokes: Sequence[Sequence[Sequence[float]]], camera: Camera,
                config: Config | None = None,
                gestures: Sequence[Sequence[Gesture]] | None = None) -> Mapped:
    """Map screen strokes ([x, y, t] px, y down) into planes Q and unroll them (module doc).

    gestures: each stroke's, when already found (the app analyses while the pen moves);
    by default each stroke is analysed here."""
    config = config or default_config()
    segments: list[Segment] = []
    starts: list[tuple[float, float, float]] = []
    ends: list[tuple[float, float, float]] = []
    out_strokes: list[tuple[tuple[float, float, float], ...]] = []
    raw: list[tuple[tuple[float, float, float], ...]] = []
    found: list[tuple[Gesture, ...]] = []
    u_end = 0.0
    last_end: np.ndarray | None = None
    last_dir = _ground_dir(camera)
    for n, stroke in enumerate(strokes):
        pts = [(float(p[0]), float(p[1]), float(p[2])) for p in stroke]
        raw.append(tuple(pts))
        # a point beyond the drawing range (only a caller that skipped io.session's check
        # can pass one; the analyser ignores it) is mapped from the range's edge, so the
        # ray arithmetic never overflows
        pts = [(min(max(x, -DRAWING_RANGE_PX), DRAWING_RANGE_PX),
                min(max(y, -DRAWING_RANGE_PX), DRAWING_RANGE_PX), t) for x, y, t in pts]
        if not pts:
            out_strokes.append(())
            found.append(())
            continue
        seen = analyze_stroke(pts, config.sketch).gestures if gestures is None else gestures[n]
        mine = [dataclasses.replace(g, direction="right", stroke=n) for g in seen]  # forward
        found.append(tuple(mine))
        spans = [(g.start, g.end) for g in mine] or [(0, len(pts) - 1)]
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
            planes.append((u_end, s, direction, length))
            u_end += length
            last_end, last_dir = e, direction
        arr = np.asarray(pts, dtype=float)
        which = np.minimum(np.searchsorted([b for _, b in spans], np.arange(len(pts))),
                           len(spans) - 1)             # a point belongs to the plane of
        u_all, h_all = np.zeros(len(pts)), np.zeros(len(pts))   # the span it is in or before
        for k, (u0, s, direction, length) in enumerate(planes):
            rows = np.flatnonzero(which == k)
            u, h = _in_plane(camera, arr[rows], s, direction)
            u_all[rows], h_all[rows] = u0 + u, h
            a, b = spans[k]                    # sPt and ePt, even where a ray misses the
            u_all[a], h_all[a] = u0, 0.0       # ground (clamped far away)
            u_all[b], h_all[b] = u0 + length, 0.0
        xs = UNROLL_START_X + u_all * PX_PER_M
        ys = UNROLL_GROUND_Y - np.minimum(h_all, MAX_HEIGHT_M) * PX_PER_M
        out = list(zip(xs.tolist(), ys.tolist(), arr[:, 2].tolist(), strict=True))
        out_strokes.append(tuple(out))
    return Mapped(tuple(out_strokes), tuple(segments), tuple(ends), tuple(starts), camera,
                  tuple(raw), tuple(found))
