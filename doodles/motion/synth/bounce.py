"""The travel's bounds run through their contacts (seventh outside review, F4).

The way to a far stroke's start is a run of bounds (doodles/motion/timeline.py, travel;
controllers doodles/controllers/travel/), one motion each. A motion's landing brings the
CoM to rest over the feet by its end (fsm.landing_x: thesis A.1, a jump's landing) and a
motion's wind-up starts from rest, so two bounds met in a dead stop: between them the x
speed went 20 -> 0 px a frame in 4 frames and stayed 0 for 2 (`moves`, 8.23-8.30 s): two
jumps, not a run of bounds. A bound followed by another is a bounce: its contact is one
movement over the planted feet, the CoM going on the way it flew, slowed only to
`bounce_keep` of the flight's x speed where the two motions meet, then sped up again to the
next flight's, the feet planted (thesis A.1's LANDING keeps the ground-contact velocity; here
it also goes on into the next take-off).

BoundRun places the CoM along the ground in those contact states (the hips moved, the legs
by IK, as fsm._com_at fits a landing); everything else (the give, the crouch, the push's
rise, the flight) is the controller's. The last bound of a travel lands as a jump does.
"""

from __future__ import annotations

from collections.abc import Callable

from doodles.character.model import Character
from doodles.motion.synth.body import SIDES, Body
from doodles.motion.synth.contact import clear_arms, keep_planted
from doodles.motion.synth.interp import hermite, monotone_rates
from doodles.motion.synth.pose import Draft, Pose, solve
from doodles.motion.synth.registry import ControllerSpec
from doodles.motion.synth.runner import Run
from doodles.motion.types import Motion

TAKE_OFF_LEAD_LEG = 0.5   # the CoM leaves the ground at most this share of the leg past the feet

def glide(x0: float, v0: float, x1: float, v1: float, span: float, s: float) -> float:
    """From x0 (speed v0) to x1 (speed v1) over span, at s in 0 .. 1, never turning back
    (interp.monotone_rates)."""
    d = x1 - x0
    if abs(d) < 1e-9:
        return x0
    a, b = monotone_rates(v0 * span / d, v1 * span / d)
    return x0 + d * float(hermite(0.0, a, 1.0, b, s))


class BoundRun(Run):
    """One bound of the travel. carry_in: the x speed (px/s, along the travel) the bound
    before left the CoM with (None: from standing, or that one came to rest). Its
    controller's param landing_keep (a bounce's) says another bound follows this one's
    landing, keeping that share of the flight's x speed."""

    def __init__(self, motion: Motion, spec: ControllerSpec, character: Character,
                 ground: Callable[[float], float], t_begin: float, body: Body,
                 governed: bool = True, deferred: bool = False,
                 carry_in: float | None = None) -> None:
        self.carry_in = carry_in
        keep = spec.params.get("landing_keep")      # (a bounce's: timeline.travel_controllers)
        self.goes_on = keep is not None
        self.keep = float(keep) if keep is not None else 0.0
        self._take_off: tuple[float, float] | None = None
        super().__init__(motion, spec, character, ground, t_begin, body, governed, deferred)

    @property
    def carry_out(self) -> float | None:
        """The CoM's x speed along the travel at this bound's end (px/s), when it goes on."""
        if not self.goes_on:
            return None
        return self.keep * self._flight_speed()

    def _flight_speed(self) -> float:
        """The x speed of this bound's flight along the travel (px/s): as planned once it
        has taken off, else its length over its flight states' time."""
        fl = self.flight
        if fl is not None:
            return max(0.0, self.dir * (fl.end[0] - fl.start[0]) / max(fl.t1 - fl.t0, 1e-9))
        air = [j for j in range(len(self.kfs)) if self.uses(j, "flight") is not None]
        t0, t1 = self.bounds[air[0]][0], self.bounds[air[-1]][1]
        return abs(self.span) / max(t1 - t0, 1e-9)

    def _along(self, i: int, t: float) -> float | None:
        """Where the CoM is along the ground in a contact state of the bounce (None: as the
        controller places it)."""
        if self.goes_on and self.touchdown is not None and i > self.touchdown[0]:
            # after touch-down: on at the flight's speed, slowing evenly to keep x it
            _, t_c, x_c, _ = self.touchdown
            v = self._flight_speed()
            span = max(self.duration_s - t_c, 1e-9)
            tau = min(max(t - t_c, 0.0), span)
            return x_c + self.dir * (v * tau - (1.0 - self.keep) * v * tau * tau / (2.0 * span))
        if self.carry_in is not None and 0 < self.wind_up and i < self.wind_up:
            # out of the landing before: from its speed up to the flight's at take-off
            end = self.bounds[self.wind_up - 1][1]
            x0 = float(self._start_pose.com[0])
            x1, v1 = self._take_off_of()
            s = min(max(t / max(end, 1e-9), 0.0), 1.0)
            if self.dir * (x1 - x0) <= 1e-6:
                return None
            return glide(x0, self.dir * self.carry_in, x1, self.dir * v1, end, s)
        return None

    def _take_off_of(self) -> tuple[float, float]:
        """Where the CoM leaves the ground and the flight's x speed then: from the landing
        before (carry_in) it speeds up evenly to the flight's over the wind-up, so it leaves
        (carry_in + v1) / 2 x the wind-up's time on, v1 the flight's speed from there to
        the bound's end over its flight states' time."""
        if self._take_off is None:
            assert self.carry_in is not None
            end = self.bounds[self.wind_up - 1][1]
            air = [j for j in range(len(self.kfs)) if self.uses(j, "flight") is not None]
            fly = self.bounds[air[-1]][1] - self.bounds[air[0]][0]
            x0 = float(self._start_pose.com[0])
            way = self.dir * (self.motion.end[0] - x0) - self.carry_in * end / 2.0
            v1 = max(way / max(fly + end / 2.0, 1e-9), 0.0)
            x1 = x0 + self.dir * (self.carry_in + v1) * end / 2.0
            # ... but no farther ahead of the feet than the legs push from (1200 px bounds
            # left 91 px past them: the hips dropped to reach, 39 px a frame, x1.38)
            feet = self.entry_feet[0]
            assert feet is not None
            sites = sum(feet[s].site for s in SIDES) / len(SIDES)
            most = self.param("take_off_lead_leg", TAKE_OFF_LEAD_LEG) * self.skeleton.leg_length(
                self.support)
            if self.dir * (x1 - sites) > most:
                x1 = sites + self.dir * most
            self._take_off = (x1, v1)
        return self._take_off

    def evaluate(self, i: int, t: float, wind: bool = True,
                 carry: bool = True) -> tuple[Pose, Draft]:
        pose, draft = super().evaluate(i, t, wind, carry)
        if len(draft.sites) < len(SIDES):
            return pose, draft
        want = self._along(i, t)
        if want is None:
            return pose, draft
        draft.root = self._com_at(want, draft)
        keep_planted(self, draft)
        return clear_arms(self, solve(draft), draft.placed_arms), draft
