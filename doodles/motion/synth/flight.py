"""The centre of mass in the air: two fitted half-parabolae (thesis 4.3.2, Figure 4.9, A.1).

The CoM leaves the ground where the take-off pose puts it, peaks at the doodle's apex and
comes down where it must be for the feet to land on the doodle's end point. Horizontal
motion is uniform (no air drag), so the CoM passes the apex when its x reaches the apex x;
a hop over a drawn top (x_rates, planning.x_rates) instead rises beside the top's near
end, goes across at the top and comes down beside its far end, steady at both ends (the
hat is drawn over the thing to hop over: review 7 F3), still peaking over the apex.

Both halves are true parabolae, whatever the doodle asks: a rise too high for its time is
not flattened into a straight launch (that peaks in a point, like a rocket); the speed
governor (governor.py) slows such a jump down instead, so its apex stays literal and its
flight a parabola.
"""

from __future__ import annotations

from dataclasses import dataclass

from doodles.motion.synth.interp import eased_way


def rise(w: float) -> float:
    """Height fraction at time fraction w of a half-parabola ending with zero speed."""
    w = min(1.0, max(0.0, w))
    return 1.0 - (1.0 - w) ** 2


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
    # the CoM's speed along the ground at take-off and at touch-down, in shares of its
    # mean: (1, 1) uniform (no air drag); a hop over a drawn top rises and comes down
    # slower and goes across faster (planning.x_rates; interp.eased_way between)
    x_rates: tuple[float, float] = (1.0, 1.0)

    def com_at(self, t: float) -> tuple[float, float]:
        """CoM at time t: rising half-parabola to the apex, then the falling one."""
        span = max(self.t1 - self.t0, 1e-9)
        u = min(1.0, max(0.0, (t - self.t0) / span))
        x = self.start[0] + (self.end[0] - self.start[0]) * self.along(u)
        if t <= self.t_apex:
            w = (t - self.t0) / max(self.t_apex - self.t0, 1e-9)
            return x, self.start[1] + (self.apex[1] - self.start[1]) * rise(w)
        w = (self.t1 - t) / max(self.t1 - self.t_apex, 1e-9)
        return x, self.end[1] + (self.apex[1] - self.end[1]) * rise(w)

    def descending(self, t: float) -> bool:
        return t > self.t_apex

    def along(self, u: float) -> float:
        """The share of the way along the ground at time share u (com_at)."""
        return along(u, self.x_rates)

    def x_speed(self, t: float) -> float:
        """The CoM's speed along the ground at time t (px/s, signed)."""
        span = max(self.t1 - self.t0, 1e-9)
        u = min(1.0, max(0.0, (t - self.t0) / span))
        rate = 1.0 if self.x_rates == (1.0, 1.0) else eased_way(u, *self.x_rates)[1]
        return (self.end[0] - self.start[0]) / span * rate


def along(u: float, rates: tuple[float, float]) -> float:
    """The share of the way along the ground at time share u: u for rates (1, 1), else
    interp.eased_way with those rates at its ends (steady there)."""
    if rates == (1.0, 1.0):
        return u
    return eased_way(u, *rates)[0]


def _time_at(share: float, rates: tuple[float, float]) -> float:
    """The time share at which along() reaches `share` (it only rises: bisection)."""
    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if along(mid, rates) < share:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def plan_flight(t0: float, t1: float, start: tuple[float, float], end: tuple[float, float],
                apex: tuple[float, float], margin_px: float,
                apex_time_range: tuple[float, float] = (0.25, 0.75),
                x_rates: tuple[float, float] = (1.0, 1.0)) -> FlightPlan:
    """Fit the two half-parabolae; raise the apex above both ends when it is too low.

    thesis A.1: "if the apex lies below the starting height of the CoM then the target apex
    is readjusted upwards so that it will be above the CoM's starting height". The CoM
    peaks as it passes over the apex (x_rates: FlightPlan.x_rates).
    """
    floor = max(start[1], end[1]) + margin_px
    raised = apex[1] < floor
    apex_y = max(apex[1], floor)
    dx = end[0] - start[0]
    ratio = 0.5 if abs(dx) < 1e-6 else (apex[0] - start[0]) / dx
    lo, hi = apex_time_range
    ratio = min(hi, max(lo, ratio))
    if x_rates != (1.0, 1.0):
        ratio = min(hi, max(lo, _time_at(ratio, x_rates)))
    apex_x = start[0] + dx * along(ratio, x_rates)
    t_apex = t0 + (t1 - t0) * ratio
    return FlightPlan(t0, t1, t_apex, start, (apex_x, apex_y), end, raised, x_rates)
