"""Plans a controller makes on entering a state: the swing foot's arc and the flip's spin."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import ClassVar

from doodles.motion.synth.interp import smoothstep


@dataclass(frozen=True)
class ArcPlan:
    """The drawn arc stretched so it starts at the swing foot (thesis A.3, Figure A.6).

    The ankle moves from `start` to `end`; on top of that straight line it rises by
    `height_px` along two half-parabolae that peak where the doodle peaked (apex_u: 0 at
    the doodle's start, 1 at its end), so an early apex (tiptoe) or a late one (stomp)
    shapes the foot's path as it shaped the doodle.
    """

    t0: float
    t1: float
    start: tuple[float, float]
    end: tuple[float, float]
    site: float
    height_px: float
    apex_u: float
    start_pitch: float = 0.0         # the foot's pitch as it leaves and as it lands
    end_pitch: float = 0.0

    def progress(self, t: float) -> float:
        return smoothstep((t - self.t0) / max(self.t1 - self.t0, 1e-9))

    def ankle_at(self, t: float) -> tuple[float, float]:
        u = self.progress(t)
        a = self.apex_u
        shape = 1.0 - ((a - u) / a) ** 2 if u <= a else 1.0 - ((u - a) / (1.0 - a)) ** 2
        x = self.start[0] + (self.end[0] - self.start[0]) * lift_and_set(u)
        y = self.start[1] + (self.end[1] - self.start[1]) * u + self.height_px * shape
        return x, y


BACK_UP_T = 0.25     # a step backwards' foot leaves the ground over this share of its time
BACK_BLEND_PX = 2.0  # ... its path the higher of just clear and its arc, blended over this
BACK_FLAT_U = (0.3, 0.7, 0.92)   # ... flat between the first two shares of its
                                # progress, toes down by the third


@dataclass(frozen=True)
class BackArcPlan(ArcPlan):
    """A step backwards (travelling leftwards: the character faces right): the foot leaves
    the ground in front, goes back under the body with its lower point (heel or toe) just
    clear of the ground (clear_px above it), rises behind it, from where it passes the
    support foot (passing_u), to its top late in the swing (apex_u), and reaches down from
    there, toes first. A forward step's arc played backwards lifted the foot highest under
    the body, the knee thrown 22-48 px out in front of the hips at the swing's top while
    the foot went back (issue 16).

    Its pitch is planned too (pitch_at): it turns flat as it leaves, passes under the body
    flat (its ankle as low as it can be with the foot clear of the ground) and points its
    toes down only as it reaches back. `lows` is how far the ankle is above the foot's
    lower point at that pitch, sampled evenly over the swing's progress (planning.plan_arc
    works it out from the foot). A foot passing under the hips higher than it must bends
    the knee forwards: with the hips over the support foot the leg IK has no other way to
    shorten the leg (issue 16's outside review: 25-40 px in front of the hips there; now
    23-24 for a walk, the least with the sole 10 px up and the support leg straight).
    """

    clear_px: float = 0.0
    passing_u: float = 0.0
    reach_pitch: float = 0.0         # the pitch its toes point down to as it reaches back
    lows: tuple[float, ...] = (0.0, 0.0)
    SAMPLES: ClassVar[int] = 32      # lows has SAMPLES + 1 values, u = 0 .. 1

    @staticmethod
    def pitch_between(start: float, reach: float, end: float, u: float) -> float:
        """The foot's pitch at progress u of a swing leaving at `start` and landing at
        `end`: it turns flat as it leaves (by BACK_FLAT_U[0] of the swing), points its toes
        down to `reach` as it reaches back (from BACK_FLAT_U[1] to BACK_FLAT_U[2]) and
        turns to `end` as it lands, so it passes under the body flat."""
        a, b, c = BACK_FLAT_U
        toe = reach + (end - reach) * smoothstep((u - c) / (1.0 - c))
        return start * (1.0 - smoothstep(u / a)) + toe * smoothstep((u - b) / (c - b))

    def pitch_at(self, t: float) -> float:
        return self.pitch_between(self.start_pitch, self.reach_pitch, self.end_pitch,
                                  self.progress(t))

    @staticmethod
    def leg_drop(thigh: float, shin: float, ahead: float, knee: float) -> float | None:
        """How far below the hip the ankle is with the ankle `ahead` px and the knee `knee`
        px in front of it (a leg bent knee forwards, as the leg IK bends it), or None if no
        such leg reaches there. The same leg with the hip higher has its knee farther back."""
        if abs(knee) > thigh or abs(ahead - knee) > shin:
            return None
        return math.sqrt(thigh * thigh - knee * knee) + math.sqrt(
            shin * shin - (ahead - knee) ** 2)

    def shaped(self, height_px: float, passing_u: float) -> BackArcPlan:
        """This plan with its top's height and the progress it rises from."""
        return replace(self, height_px=height_px, passing_u=passing_u)

    def low_at(self, u: float) -> float:
        """The ankle's height above the foot's lower point at progress u (0..1)."""
        k = min(max(u, 0.0), 1.0) * (len(self.lows) - 1)
        j = min(int(k), len(self.lows) - 2)
        return self.lows[j] + (self.lows[j + 1] - self.lows[j]) * (k - j)

    def clear_over_line(self, u: float) -> float:
        """How far above the straight line from start to end the ankle is with the foot's
        lower point clear_px above the ground (the line joins the planted ankles, each its
        lower point on the ground)."""
        ground = (1.0 - u) * self.lows[0] + u * self.lows[-1]
        return self.low_at(u) - ground + self.clear_px

    def ankle_at(self, t: float) -> tuple[float, float]:
        u, a = self.progress(t), self.apex_u
        x = self.start[0] + (self.end[0] - self.start[0]) * lift_and_set(u)
        y = self.start[1] + (self.end[1] - self.start[1]) * u
        # just clear of the ground: up off it at once (over the first BACK_UP_T of the
        # time), down onto it where it no longer goes along it (the last LIFT_ZONE) ...
        up = smoothstep((t - self.t0) / (BACK_UP_T * max(self.t1 - self.t0, 1e-9)))
        clear = self.clear_over_line(u) * up * smoothstep((1.0 - u) / LIFT_ZONE)
        # ... or higher: rising from where the foot passes the support foot to the top,
        # then down onto the ground
        if u > a:
            lift = self.height_px * (1.0 - ((u - a) / (1.0 - a)) ** 2)
        else:
            lift = self.height_px * smoothstep((u - self.passing_u)
                                               / max(a - self.passing_u, 1e-9))
        # the higher of the two, smoothly (BACK_BLEND_PX): 0 where both are
        blend = math.hypot(clear - lift, BACK_BLEND_PX)
        return x, y + 0.5 * (clear + lift + blend - BACK_BLEND_PX)


LIFT_ZONE = 0.15     # of a swing, the first and last part where the foot goes up and down


def lift_and_set(u: float) -> float:
    """How far along the swing foot has gone: as u, except near the ends, where it eases
    to no forward speed, so a foot leaves and meets the ground going up and down, not
    skimming along it (issue 3: a foot on the ground moves less than 1 px a frame).
    f(s) = 3 s^3 - 2 s^4 joins u with the same value and slope at the zone's edge; its
    speed grows as s^2 while the foot rises as s, so the foot is clear of the ground before
    it goes along it (issue 16: foot skate; it was 2 s^2 - s^3)."""
    d = LIFT_ZONE
    if u < d:
        s = u / d
        return d * (3 * s ** 3 - 2 * s ** 4)
    if u > 1.0 - d:
        s = (1.0 - u) / d
        return 1.0 - d * (3 * s ** 3 - 2 * s ** 4)
    return u


@dataclass(frozen=True)
class SpinPlan:
    """loops x 360 degrees from t0 to t1 (thesis A.2), the turn speeding up and slowing down.

    spin_time_s, the time of one turn, is the average time per drawn loop: the spinning
    states' share of the drawing time divided by the number of loops. The rate is steady
    between t_full and t_ease and ramps linearly before and after (the tuck starts and
    ends the turn: limits.py rule 3), so the body never starts or stops turning with a jerk.
    """

    t0: float
    t1: float
    total_deg: float
    loops: int
    t_full: float | None = None          # full rate from here ...
    t_ease: float | None = None          # ... to here

    @property
    def spin_time_s(self) -> float:
        return (self.t1 - self.t0) / max(self.loops, 1)

    def _ramps(self) -> tuple[float, float]:
        full = self.t0 if self.t_full is None else min(max(self.t_full, self.t0), self.t1)
        ease = self.t1 if self.t_ease is None else min(max(self.t_ease, full), self.t1)
        return full, ease

    def rate_deg_s(self) -> float:
        """The steady rate (degrees per second, signed)."""
        full, ease = self._ramps()
        span = 0.5 * (full - self.t0) + (ease - full) + 0.5 * (self.t1 - ease)
        return self.total_deg / max(span, 1e-9)

    def angle_at(self, t: float) -> float:
        full, ease = self._ramps()
        rate = self.rate_deg_s()
        t = min(max(t, self.t0), self.t1)
        up = min(t, full) - self.t0
        angle = 0.5 * rate * up * up / max(full - self.t0, 1e-9) if full > self.t0 else 0.0
        angle += rate * max(0.0, min(t, ease) - full)
        if t > ease:
            down, span = t - ease, max(self.t1 - ease, 1e-9)
            angle += rate * (down - 0.5 * down * down / span)
        return self.total_deg if t >= self.t1 else angle
