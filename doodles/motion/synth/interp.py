"""Interpolation: Catmull-Rom between keyframes (thesis 4.3.2: keyframes treated as a loop),
the cubic Hermite between two ends with given rates, and smoothstep."""

from __future__ import annotations

import math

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


def hermite(p0: float | np.ndarray, m0: float | np.ndarray, p1: float | np.ndarray,
            m1: float | np.ndarray, u: float) -> float | np.ndarray:
    """The cubic Hermite from p0 (u=0) to p1 (u=1) with rates m0 and m1 per unit of u (a
    rate per second times the span in seconds). The one cubic for every move planned
    from a given speed to another: a landing's glide to rest, a bound's carried speed, a
    cartwheel's limb swings."""
    u2 = u * u
    u3 = u2 * u
    return ((2.0 * u3 - 3.0 * u2 + 1.0) * p0 + (u3 - 2.0 * u2 + u) * m0
            + (-2.0 * u3 + 3.0 * u2) * p1 + (u3 - u2) * m1)


def eased_way(u: float, m0: float, m1: float) -> tuple[float, float]:
    """The quintic from 0 (u=0) to 1 (u=1) with rates m0 and m1 per unit of u at its ends
    and no acceleration there, and its rate at u: a move that starts and ends at steady
    speeds (a hop's flight along the ground: flight.FlightPlan.x_rates; the cubic
    hermite's speed still changes at its ends, and a landing then lost its speed)."""
    u2 = u * u
    u3 = u2 * u
    u4, u5 = u3 * u, u3 * u2
    way = (10.0 * u3 - 15.0 * u4 + 6.0 * u5 + m0 * (u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5)
           + m1 * (-4.0 * u3 + 7.0 * u4 - 3.0 * u5))
    rate = (30.0 * u2 - 60.0 * u3 + 30.0 * u4 + m0 * (1.0 - 18.0 * u2 + 32.0 * u3 - 15.0 * u4)
            + m1 * (-12.0 * u2 + 28.0 * u3 - 15.0 * u4))
    return way, rate


def monotone_rates(m0: float, m1: float) -> tuple[float, float]:
    """Rates (in units of the chord, so a straight run is 1, 1) cut to Fritsch and
    Carlson's bound (none against the chord, their length at most 3), so that the
    Hermite between the ends never turns back."""
    m0, m1 = max(m0, 0.0), max(m1, 0.0)
    norm = math.hypot(m0, m1)
    if norm > 3.0:
        m0, m1 = 3.0 * m0 / norm, 3.0 * m1 / norm
    return m0, m1


def smoothstep(u: float) -> float:
    """0 -> 0, 1 -> 1 with zero slope at both ends (clamped)."""
    u = min(1.0, max(0.0, u))
    return u * u * (3.0 - 2.0 * u)
