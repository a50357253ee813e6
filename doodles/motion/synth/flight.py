"""The centre of mass in the air: two fitted half-parabolae (thesis 4.3.2, Figure 4.9, A.1).

The CoM leaves the ground where the take-off pose puts it, peaks at the doodle's apex and
comes down where it must be for the feet to land on the doodle's end point. Horizontal
motion is uniform (no air drag), so the CoM passes the apex when its x reaches the apex x.

A parabola leaves the ground at twice its mean vertical speed. When a doodle asks for a
rise too high for its time (limits.py rule 3) the parabola keeps its top but the part near
the ground becomes a straight, constant-speed launch (and fall) at the speed cap: the apex
height and the landing time stay literal, the take-off speed stays drawable.
"""

from __future__ import annotations

from dataclasses import dataclass

from doodles.motion.synth.limits import FLIGHT_SHARE, MAX_SPEED_PX_S

PARABOLA_SLOPE = 2.0            # a parabola's take-off slope over its mean (height/time)


def rise(w: float, slope: float) -> float:
    """Height fraction at time fraction w of a rise ending with zero speed (0 -> 0, 1 -> 1).

    slope >= 2: the half-parabola 1 - (1 - w)^2; 1 <= slope < 2: constant speed `slope`
    until w0 = 2 / slope - 1, then a parabola to the top (the same speed where they meet).
    """
    w = min(1.0, max(0.0, w))
    if slope >= PARABOLA_SLOPE:
        return 1.0 - (1.0 - w) ** 2
    slope = max(slope, 1.0)
    w0 = 2.0 / slope - 1.0
    if w <= w0:
        return slope * w
    return slope * w0 + slope * (w - w0) - 0.5 * slope * (w - w0) ** 2 / (1.0 - w0)


def slope_for(height_px: float, time_s: float,
              max_speed: float = FLIGHT_SHARE * MAX_SPEED_PX_S) -> float:
    """The take-off slope a rise of height_px in time_s may have (parabola when it can)."""
    if height_px <= 1e-9:
        return PARABOLA_SLOPE
    return min(PARABOLA_SLOPE, max_speed * time_s / height_px)


@dataclass(frozen=True)
class FlightPlan:
    """World coordinates (y up); times are the simulation's (s)."""

    t0: float                        # take-off
    t1: float                        # planned ground contact
    t_apex: float
    start: tuple[float, float]       # CoM at take-off
    apex: tuple[float, float]        # CoM at the peak
    end: tuple[float, float]         # CoM at contact
    raised: bool                     # the apex had to be raised above take-off (thesis A.1)
    rise_slope: float = PARABOLA_SLOPE
    fall_slope: float = PARABOLA_SLOPE

    def com_at(self, t: float) -> tuple[float, float]:
        """CoM at time t: rising half-parabola to the apex, then the falling one."""
        span = max(self.t1 - self.t0, 1e-9)
        u = min(1.0, max(0.0, (t - self.t0) / span))
        x = self.start[0] + (self.end[0] - self.start[0]) * u
        if t <= self.t_apex:
            w = (t - self.t0) / max(self.t_apex - self.t0, 1e-9)
            return x, self.start[1] + (self.apex[1] - self.start[1]) * rise(w, self.rise_slope)
        w = (self.t1 - t) / max(self.t1 - self.t_apex, 1e-9)
        return x, self.end[1] + (self.apex[1] - self.end[1]) * rise(w, self.fall_slope)

    def descending(self, t: float) -> bool:
        return t > self.t_apex


def plan_flight(t0: float, t1: float, start: tuple[float, float], end: tuple[float, float],
                apex: tuple[float, float], margin_px: float,
                apex_time_range: tuple[float, float] = (0.25, 0.75)) -> FlightPlan:
    """Fit the two half-parabolae; raise the apex above both ends when it is too low.

    thesis A.1: "if the apex lies below the starting height of the CoM then the target apex
    is readjusted upwards so that it will be above the CoM's starting height".
    """
    floor = max(start[1], end[1]) + margin_px
    raised = apex[1] < floor
    apex_y = max(apex[1], floor)
    dx = end[0] - start[0]
    ratio = 0.5 if abs(dx) < 1e-6 else (apex[0] - start[0]) / dx
    lo, hi = apex_time_range
    ratio = min(hi, max(lo, ratio))
    apex_x = start[0] + dx * ratio
    t_apex = t0 + (t1 - t0) * ratio
    return FlightPlan(t0, t1, t_apex, start, (apex_x, apex_y), end, raised,
                      slope_for(apex_y - start[1], t_apex - t0),
                      slope_for(apex_y - end[1], t1 - t_apex))
