"""The oriented bounding box of one drawn stroke (thesis 3.2, "Character Sketching").

The thesis finds a sketched character's joints "using the major-axis of oriented bounding
boxes fit to each link" ([Tho2003]). The box's axes are the principal axes of the stroke's
points, taken on points spaced evenly along the pen path so that where the pen went slowly
(many samples) does not pull the axes. Screen pixels, y down; numpy only.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

RESAMPLE_POINTS = 64       # points per stroke for the box and the distances between parts


@dataclass(frozen=True)
class StrokeBox:
    """A stroke's points (resampled) and its oriented bounding box.

    axis is the unit major axis, normal the unit minor axis; half_major >= half_minor.
    ends are the two ends of the box's major axis (its mid-line), the joint candidates.
    """

    points: np.ndarray          # RESAMPLE_POINTS x 2
    centre: np.ndarray
    axis: np.ndarray
    normal: np.ndarray
    half_major: float
    half_minor: float

    @property
    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        reach = self.half_major * self.axis
        return (self.centre - reach, self.centre + reach)

    @property
    def length(self) -> float:
        return 2.0 * self.half_major

    @property
    def roundness(self) -> float:
        """Minor over major extent: 1 for a circle, near 0 for a line."""
        return self.half_minor / self.half_major if self.half_major > 0 else 1.0

    def distance_to(self, point: np.ndarray) -> float:
        """Shortest distance from point to the stroke itself (its resampled points)."""
        return float(np.min(np.hypot(*(self.points - point).T)))


def resample(points: Sequence[Sequence[float]] | np.ndarray,
             count: int = RESAMPLE_POINTS) -> np.ndarray:
    """count points evenly spaced along the polyline through points' (x, y); a new array."""
    xy = np.asarray([(float(p[0]), float(p[1])) for p in points], dtype=float).reshape(-1, 2)
    if len(xy) == 0:
        return np.zeros((0, 2))
    steps = np.hypot(*np.diff(xy, axis=0).T)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    if along[-1] <= 0:
        return np.repeat(xy[:1], count, axis=0)
    at = np.linspace(0.0, along[-1], count)
    return np.column_stack([np.interp(at, along, xy[:, 0]), np.interp(at, along, xy[:, 1])])


def oriented_box(points: Sequence[Sequence[float]]) -> StrokeBox:
    """The principal-axes bounding box of a stroke ((x, y[, t]) points, at least one)."""
    pts = resample(points)
    if len(pts) == 0:
        raise ValueError("an empty stroke has no box")
    mean = pts.mean(axis=0)
    cov = np.cov((pts - mean).T) if len(pts) > 1 else np.zeros((2, 2))
    values, vectors = np.linalg.eigh(cov)             # ascending eigenvalues
    axis = vectors[:, 1] / np.linalg.norm(vectors[:, 1])
    if axis[0] < 0 or (axis[0] == 0 and axis[1] < 0):  # a fixed sign: same input, same box
        axis = -axis
    normal = np.array([-axis[1], axis[0]])
    along, across = (pts - mean) @ axis, (pts - mean) @ normal
    centre = (mean + axis * (along.max() + along.min()) / 2
              + normal * (across.max() + across.min()) / 2)
    return StrokeBox(pts, centre, axis, normal, float(along.max() - along.min()) / 2,
                     float(across.max() - across.min()) / 2)


def fractions_along(points: np.ndarray, start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Each point's position along start -> end: 0 at start, 1 at end (not clamped)."""
    span = end - start
    return (points - start) @ span / max(float(span @ span), 1e-12)
