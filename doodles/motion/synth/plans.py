"""Plans a controller makes on entering a state: the swing foot's arc and the flip's spin."""

from __future__ import annotations

from dataclasses import dataclass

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

    def ankle_at(self, t: float) -> tuple[float, float]:
        u = smoothstep((t - self.t0) / max(self.t1 - self.t0, 1e-9))
        a = self.apex_u
        shape = 1.0 - ((a - u) / a) ** 2 if u <= a else 1.0 - ((u - a) / (1.0 - a)) ** 2
        x = self.start[0] + (self.end[0] - self.start[0]) * u
        y = self.start[1] + (self.end[1] - self.start[1]) * u + self.height_px * shape
        return x, y


@dataclass(frozen=True)
class SpinPlan:
    """loops x 360 degrees between t0 and t1 at a constant rate (thesis A.2).

    spin_time_s, the time of one turn, is the average time per drawn loop: the loops'
    share of the drawing time divided by the number of loops.
    """

    t0: float
    t1: float
    total_deg: float
    loops: int

    @property
    def spin_time_s(self) -> float:
        return (self.t1 - self.t0) / max(self.loops, 1)

    def angle_at(self, t: float) -> float:
        u = min(1.0, max(0.0, (t - self.t0) / max(self.t1 - self.t0, 1e-9)))
        return self.total_deg * u
