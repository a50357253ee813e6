"""Catmull-Rom interpolation between keyframes (thesis 4.3.2: keyframes treated as a loop)."""

from __future__ import annotations

import numpy as np


def catmull_rom(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray,
                s: float | np.ndarray) -> np.ndarray:
    """The uniform Catmull-Rom spline from p1 (s=0) to p2 (s=1), p0 and p3 its neighbours."""
    s2 = s * s
    s3 = s2 * s
    return 0.5 * (2.0 * p1 + (p2 - p0) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s2
                  + (3.0 * (p1 - p2) + p3 - p0) * s3)


def keyed_between(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray,
                  s: float | np.ndarray) -> np.ndarray:
    """A state's keyed pose: the Catmull-Rom spline from p1 to p2, never past either end
    (a state holding its entry pose, a flip's SPIN holding the tuck CURL reached, would
    otherwise swing through and back; issue 16: the tucked ball opened into a sprawl)."""
    key = catmull_rom(p0, p1, p2, p3, s)
    # np.minimum/np.maximum in this order, not np.clip: bit for bit np.clip's values with
    # array bounds (signed zeros, NaN and inf too: tests/test_interp_clip.py), without its
    # Python wrappers, which cost more than the clip on a pose's few numbers (every keyed
    # pose: issue 11, the default test run's time)
    return np.minimum(np.maximum(key, np.minimum(p1, p2)), np.maximum(p1, p2))


def smoothstep(u: float) -> float:
    """0 -> 0, 1 -> 1 with zero slope at both ends (clamped)."""
    u = min(1.0, max(0.0, u))
    return u * u * (3.0 - 2.0 * u)
