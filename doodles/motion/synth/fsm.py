"""The controller FSM (thesis 4.3.2, Appendix A): one motion, planned once, posed at any time.

States follow each other in the YAML's order. A state ends when its share of the
motion's time is used up, or earlier on its event (`until: contact`: the feet touch the
ground while coming down; `until: loops`: the spin is done); what is left of the motion
is then shared out among the remaining states, so the motion lasts exactly its time.
Each state's interpolation starts from the pose the previous state really ended in, so
nothing pops, within a motion or between motions.

The motion runs on its own clock, tau from 0 to duration_s. Planning walks every state
once, in order (`planning_steps`, a pose at a time): where each starts and ends, its
entry pose and feet, its event's time (found by bisection, not by whoever looks when).
After that the motion is a function of tau alone, so it can be posed at any time, in any
order, and gives the same pose however often and at whatever rate it is looked at. The
public `Run` (runner.py) maps playback time onto this clock.
"""

from __future__ import annotations

import copy
import math
from bisect import bisect_left
from collections.abc import Callable, Generator, Iterator

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import LINK
from doodles.motion.synth import planning
from doodles.motion.synth.behaviours import BEHAVIOURS, TUCK_FOLD_LEG, Ctx, clamp_reach
from doodles.motion.synth.body import SIDE_NAMES, SIDES, Body, Foot, clearance
from doodles.motion.synth.contact import (
    HOLD_FROM_LEG,
    clear_arms,
    clear_floor,
    hold_low_feet,
    keep_planted,
    touched_down,
)
from doodles.motion.synth.flight import FlightPlan
from doodles.motion.synth.ik import leg_fold, site_of
from doodles.motion.synth.interp import hermite, keyed_between, smoothstep
from doodles.motion.synth.keyframes import mirrored
from doodles.motion.synth.plans import ArcPlan, SpinPlan
from doodles.motion.synth.pose import Draft, Pose, foot_points, solve
from doodles.motion.synth.registry import ControllerSpec
from doodles.motion.synth.wheel import WheelPlan, plan_wheel
from doodles.motion.types import Motion

MIN_DURATION_S = 1e-3        # a motion drawn in no time still takes this long
MAX_DURATION_S = 120.0       # ...and one "drawn" longer (only a caller that skipped the pen's
                             # clock, doodles/sketch/clock.py, can pass one) takes this long:
                             # planning and the governor's trial sample the motion's own time
EVENT_BISECTIONS = 10        # an event is timed to 1/1024 of its state's length
SEAM_BLEND_S = 0.12          # the hips ease from the last motion into this one over this long
# after touch-down the hips keep the contact's fall and absorb it (_carried; thesis A.1
# LANDING; issue 16: no stop dead, along the ground nor down)
LANDING_STOP_S = 0.035       # the fall slows by e every this long (62 % kept a 60 fps frame),
LANDING_STOP_BY = 3.0        # ... or sooner, so that this many of them pass by the motion's end
LANDING_CARRY_LEG = 0.4      # the hips going on at most this share of the leg below the keys
LANDING_FOLD_LEG = 0.45      # ... and never lower than this share of the leg over the ankles
LANDING_LET_GO = 1.0         # what a foot held back before it was caught, let go by 1 / this
                             # of its way (_carried): over a third of a hop's five-frame
                             # follow-through it dropped the hips 16-22 px in one frame (the
                             # sixth outside review's F2: 13 of 24 tuning hop landings)
LANDING_FIT_STEPS = 3        # the hips moved this many times at most to put the CoM on its way
LANDING_FIT_PX = 0.05        # ... until it is this close
WIND_UP_GRID_S = 1.0 / 120.0  # a wind-up's CoM is followed at this step (_wind_up_floor)
# the sink after touch-down, re-timed so that the fall only slows (_plan_sink; thesis A.1
# LANDING keeps the ground-contact velocity and absorbs it; sixth outside review F2, F3)
SINK_GRID_S = 1.0 / 120.0    # the CoM's height as the landing places it, sampled this often
SINK_WINDOW_S = 0.6          # ... over at most this long after touch-down
SINK_POWER = 2.0             # the fall slows at an even rate to the bottom, as fast as it came,
SINK_MIN_S = 0.07            # ... over at least this long (slowing faster first: (1 - u)^p),
SINK_BOTTOM_PX = 0.25        # within this of its lowest, the CoM is at the bottom
SINK_SLOWER = 1.1            # the curve's time lengthened by this until the knees can follow,
SINK_MAX_POWER = 8.0         # ... slowing faster first, (1 - u)^p, p at most this
SINK_HIPS_FINER = 4          # the hips' lowest looked for this much finer where they turn up
SINK_SHARE_MIN = 0.5         # the CoM's share of the hips' fall at contact, at least (_com_share)
# the links above the hips: in an absorbing landing they are keyed from rest (_absorbing)
UPPER_BODY = [LINK[name] for name in ("pelvis", "belly", "chest", "head")] + [
    LINK[f"{arm}_{side}"] for arm in ("upper_arm", "lower_arm") for side in SIDES]
PUSH_MAX_POWER = 3.0         # the push-off's hips rise as s^p, p at most this (_plan_push)


def slowing(u: float, m: float, most: float = planning.LANDING_MAX_POWER) -> float:
    """The way (0 .. 1) gone by u (0 .. 1) of a landing's time, leaving at m times the
    average speed and arriving at rest, never turning back: the cubic from that speed to
    none, or, for m >= 2 (where the cubic would overshoot), (1 - u)^m, slowing faster
    from as near that speed as m <= most allows (landing_x, _sunk)."""
    if m >= 2.0:
        return 1.0 - (1.0 - u) ** min(m, most)
    return float(hermite(0.0, m, 1.0, 0.0, u))    # rising (m < 2: no overshoot)


def absorbed(u: float, m: float, most: float = SINK_MAX_POWER) -> float:
    """The sink's way (0 .. 1) gone by u (0 .. 1) of its time (_plan_sink, _sunk), leaving
    at m times the average speed and arriving at rest: for m >= 2 as `slowing`; for
    1 <= m < 2 (the landing's time too short to slow evenly from the contact speed all
    the way down, SINK_POWER) the contact speed kept for 2/m - 1 of the time, then slowed
    at an even rate to rest, the least braking at the bottom a fall that never speeds up
    can have (thesis A.1 LANDING keeps the ground-contact velocity, then absorbs it).
    The cubic (`slowing`) kept the speed and braked hardest at the bottom, 6 - 2m against
    m of this: a leap drawn with 0.064 s left after touch-down and played at x1.04 fell
    11.6, 8.9, 5.1 px a frame and stopped dead at the seam with its recovery (tuning 151,
    tests/test_landing_flow.py). Under m = 1 the fall must speed up: the cubic."""
    if m >= 2.0 or m < 1.0:
        return slowing(u, m, most)
    kept = 2.0 / m - 1.0
    if u <= kept:
        return m * u
    w = (u - kept) / (1.0 - kept)
    return m * kept + m * (1.0 - kept) * (w - 0.5 * w * w)


class ControllerRun:
    """One motion performed by its controller from `body`, over duration_s of its own clock."""

    def __init__(self, motion: Motion, spec: ControllerSpec, character: Character,
                 ground: Callable[[float], float], body: Body, duration_s: float,
                 whole_spin: bool = False) -> None:
        self.motion, self.spec, self.ground = motion, spec, ground
        self.skeleton = character.skeleton
        # the head is drawn as a circle about the middle of its link (render/draw.py): a
        # body upside down keeps that circle, not only its joints, off the ground
        self.head_radius_px = character.skeleton.length("head") * float(
            character.drawing.get("head_radius_ratio", 0.42))
        self.duration_s = min(max(duration_s, MIN_DURATION_S), MAX_DURATION_S) \
            if math.isfinite(duration_s) else MIN_DURATION_S
        self.span = motion.end[0] - motion.start[0]
        rightward = motion.direction == "right" if self.span == 0 else self.span > 0
        self.dir = 1.0 if rightward else -1.0
        self.swing = self._choose_swing(body)
        self.support = self.other(self.swing)
        # travelling leftwards the character (facing right) goes backwards: a state may
        # name its own keyframe for that (issue 16: not the forward cycle reversed)
        keys = [spec.keyframes[s.backward if self.dir < 0 and s.backward else s.keyframe]
                for s in spec.states]
        self.kfs = [mirrored(k) if self.swing == "r" else k for k in keys]   # authored: swing = l
        self.authored = [k.copy() for k in self.kfs]      # (kfs: as far as they are reached)
        count = len(keys)
        self.limited: set[int] = set()
        # the spinning states' keys whole (limits.py rule 1 not applied to them): a flip
        # the governor will slow anyway keeps its whole tuck (planning.spin_outruns_drawing)
        self.whole_spin = whole_spin
        self.bounds: list[tuple[float, float]] = []     # each state's planned span
        self.ends = [0.0] * count                         # ... and when it really ended
        need = planning.flight_share_needed(self, body)
        self.fractions = planning.state_fractions(self, need)
        self.whole_spin = whole_spin or planning.spin_outruns_drawing(self, need)
        self.bounds = planning.schedule(self, 0, 0.0)
        self.first_bounds = list(self.bounds)          # (as first planned: behaviours.tuck)
        self._lean = self._take_off_lean(body)        # (_take_off_cap)
        # what each state starts from (filled in as planning reaches it)
        self.entry_keys: list[np.ndarray | None] = [body.pose.key] + [None] * (count - 1)
        self.entry_feet = [copy.deepcopy(body.feet)] + [None] * (count - 1)
        self.hold_roots = [body.pose.root] + [None] * (count - 1)
        self.next_keys: list[np.ndarray | None] = [None] * count   # each one's Catmull p3
        self.event_at: list[float | None] = [None] * count
        self.start_root = body.pose.root
        # the wind-up: the states before the first flight, or a cartwheel's turn over its
        # hands (none in a motion that never leaves its feet)
        self.wind_up = next((j for j in range(count) if self.uses(j, "flight") is not None
                             or self.uses(j, "wheel") is not None), 0)
        self._wind_grids: dict[int, tuple[list[float], np.ndarray]] = {}
        self.flight: FlightPlan | None = None     # plans, made on entering a state
        self.arc: ArcPlan | None = None
        self.spin: SpinPlan | None = None
        self.wheel: WheelPlan | None = None       # a cartwheel over its hands (wheel.py)
        self.flight_state: int | None = None            # ... the flight's, on entering this
        self.landing_sites: dict[str, float] = {}
        # after the flight touches down: (its state, when, the CoM's x then, where it rests)
        self.touchdown: tuple[int, float, float, float] | None = None
        # the feet in the air at touch-down that behaviours.tuck held up, and by how much
        # (px above the keyed foot): the state after lets them down from there
        self.tuck_lifts: dict[str, float] = {}
        self.state = 0                      # the state of the pose last asked for
        self.last_feet = body.feet
        self.end_body: Body | None = None
        self.posed: dict[float, tuple[Pose, Draft, int]] = {}   # poses kept by a trial
        # the last trial's samples (its taus, and the joints there: n x J x 2): the motion's
        # path on its own clock for a reader that must not pose it again in one frame
        # (the 3D turn paced by the body, doodles/world/perform3d.py)
        self.sampled: tuple[np.ndarray, np.ndarray] | None = None
        self._ends: list[float] | None = None
        self._start_pose = body.pose
        self._planning: Iterator[None] | None = None
        self._absorb: tuple[float, float] | None = None   # after touch-down (_absorb_of)
        # the fall's carry held back by the free feet when each state began (_carried)
        self.carry_held_px = [0.0] * count
        self._push: tuple[int, float, float, float] | None = None   # the push-off (_plan_push)
        self._sink: tuple[np.ndarray, np.ndarray, float, float, float, float] | None = None
        # the lowest the hips have been (y up) on the sink's grid while its CoM target does
        # not rise (_plan_sink, _sunk)
        self._sink_hips: tuple[np.ndarray, np.ndarray] | None = None
        # a recovery (param settle_weight): the CoM goes straight from where the last move
        # left it to over the feet as the body stands, never back and forth (issue 16:
        # rising out of a deep landing crouch, the trunk coming upright drew it 2-5 px back;
        # stepping up from feet apart, the lifted knee carried it 3-5 px past the feet). A
        # first state standing on the support foot alone (step-together) takes it over that
        # foot by its end (the balance rule: the weight on the foot that stays, before the
        # other steps up beside it; walking's momentum, not a slow topple) and holds it there
        planted = tuple(s for s in SIDES if body.feet[s].planted)
        self._settle_by = self.duration_s
        if ((self.uses(0, "plant_feet") or {}).get("feet") == "support"
                or self.uses(0, "support_leg") is not None) and body.feet[self.support].planted:
            planted, self._settle_by = (self.support,), self.bounds[0][1]
        self._settle_x: tuple[float, float] | None = None
        if self.param("settle_weight", 0.0) and planted:
            sites = sum(body.feet[s].site for s in planted) / len(planted)
            stand = planning.rest_offset(self, self.kfs[-1], planted)
            self._settle_x = (float(body.pose.com[0]), sites + stand)

    # --- set-up -----------------------------------------------------------------------
    def _take_off_lean(self, body: Body) -> tuple[float, float, float] | None:
        """For a flight over a drawn top, the way it leaves the ground, along over up (its
        speed along the ground at take-off, x_rates' share of the drawn span over the
        planned flight time, over the rise to the drawn height in half of it), and the
        support foot's ankle (x, y) it pushes from (_take_off_cap); None otherwise."""
        first = next((j for j in range(len(self.spec.states))
                      if self.uses(j, "flight") is not None), None)
        m = self.motion
        if first is None or m.top is None or not body.feet[self.support].planted:
            return None
        last = self.run_of(first, "flight")
        if not planning.over_top(self, first, last):
            return None
        air = self.bounds[last][1] - self.bounds[first][0]
        height = -m.apex[1] - self.ground(m.apex[0])
        if air <= 0.0 or height <= 0.0:
            return None
        along = planning.x_rates(self, first, last)[0] * abs(self.span) / air
        up = 2.0 * height / (0.5 * air)
        ankle = body.feet[self.support].ankle
        return along / up, float(ankle[0]), float(ankle[1])

    @staticmethod
    def other(side: str) -> str:
        return "r" if side == "l" else "l"

    def param(self, name: str, default: float) -> float:
        return float(self.spec.params.get(name, default))

    def _choose_swing(self, body: Body) -> str:
        """The foot in the air, else the one behind (in the travel direction), else alternate."""
        feet = body.feet
        for side in SIDES:
            if not feet[side].planted:
                return side
        gap = (feet["l"].site - feet["r"].site) * self.dir
        if abs(gap) < 1.0:
            return self.other(body.last_swing)
        return "l" if gap < 0 else "r"

    def uses(self, i: int, name: str) -> dict | None:
        """The parameters state i runs behaviour `name` with, or None if it does not."""
        for bname, params in self.spec.states[i].behaviours:
            if bname == name:
                return params
        return None

    def run_of(self, i: int, name: str) -> int:
        """The last state of the consecutive run of states from i that use a behaviour."""
        j = i
        while j + 1 < len(self.spec.states) and self.uses(j + 1, name) is not None:
            j += 1
        return j

    # --- planning: every state once, in order -------------------------------------------
    @property
    def planned(self) -> bool:
        return self._ends is not None

    def planning_steps(self) -> Iterator[None]:
        """Plan the motion, yielding after each pose it needs (the app spreads it over
        frames); a second call goes on where the first left off."""
        if self._planning is None:
            self._planning = self._plan()
        yield from self._planning

    def plan_now(self) -> None:
        for _ in self.planning_steps():
            pass

    def _plan(self) -> Iterator[None]:
        last = len(self.kfs) - 1
        pose = self._start_pose
        for i in range(last + 1):
            yield from self._enter(i, pose)
            event = self.event_at[i]
            end = event if event is not None else self.bounds[i][1]
            end = self.duration_s if i == last else end
            pose, draft = self.evaluate(i, end)
            yield
            self._exit(i, end, pose, draft)
        yield from self._plan_sink()      # (the last pose is the same with it or without)
        self.end_body = Body(pose, self.last_feet, self.swing)
        self._ends = self.ends

    def _enter(self, i: int, pose: Pose) -> Generator[None, None, None]:
        if self.uses(i, "wheel") is not None and self.wheel is None:
            self.wheel = plan_wheel(self, i, pose)      # (its keys' spread, before rule 1)
        planning.limit_keys(self, i, pose)
        if self.uses(i, "flight") is not None and self.flight is None:
            self.flight, self.landing_sites = planning.plan_landing(self, i, pose)
            self.flight_state = i
        if self.uses(i, "spin") is not None and self.spin is None:
            self.spin = planning.plan_spin(self, i)
        if self.uses(i, "swing_arc") is not None and self.arc is None:
            self.arc = planning.plan_arc(self, i, pose)
        self.next_keys[i] = self.kfs[(i + 1) % len(self.kfs)]   # as it is while i plays
        if i == len(self.kfs) - 1 and self.param("end_still", 0.0):
            self.next_keys[i] = self.entry_keys[i]   # Catmull-Rom: arrives with no speed
        if (i + 1 == self.wind_up and i > 0 and self.uses(i + 1, "wheel") is None
                and not self._spins(i + 1)):
            yield from self._plan_push(i)
        if i < self.wind_up:                 # a wind-up: where its CoM goes, unheld
            yield from self._wind_grid_steps(i)
        if self.spec.states[i].until and i < len(self.kfs) - 1:
            self.event_at[i] = yield from self._event_time(i)

    def _spins(self, i: int) -> bool:
        """Does the flight from state i spin (a flip, a cartwheel)?"""
        return any(self.uses(j, "spin") is not None for j in range(i, self.run_of(i, "flight") + 1))

    def _plan_push(self, i: int) -> Generator[None, None, None]:
        """The push-off (state i, the last before the flight): its hips rise from where
        the crouch left them to where its keyframe stands them as s^p, slowly first and
        fastest as the feet leave the ground, p set so that they leave at the flight's
        own upward speed (planning.take_off_speed), at most PUSH_MAX_POWER: keyed along
        the spline they rose 2-4 px a frame, slowing, and the first frame in the air
        jumped 15-22 px (issue 16). The legs (IK, feet planted) extend to follow. (A flip's
        push-off is its arms' swing: keyed, its hips as they were.)"""
        start, end = self.bounds[i]
        r0 = self.hold_roots[i]
        assert r0 is not None                        # set leaving the state before
        pose, _ = self.evaluate(i, end, wind=False)
        yield
        rise = float(pose.root[1]) - float(r0[1])
        speed = planning.take_off_speed(self, i, float(pose.com[1]))
        if rise > 1e-6 and speed > 0.0:
            power = min(max(speed * (end - start) / rise, 1.0), PUSH_MAX_POWER)
            self._push = (i, float(r0[1]), float(pose.root[1]), power)

    def _event_time(self, i: int) -> Generator[None, None, float | None]:
        """When state i's event first holds within the state (None: not before its end),
        by bisection over the state's time span; yields after each pose it tries."""
        lo, hi = self.bounds[i]
        pose, _ = self.evaluate(i, hi)
        yield
        if not self._event(i, hi, pose):
            return None
        for _ in range(EVENT_BISECTIONS):
            mid = 0.5 * (lo + hi)
            pose, _ = self.evaluate(i, mid)
            yield
            if self._event(i, mid, pose):
                hi = mid
            else:
                lo = mid
        return hi

    def _event(self, i: int, t: float, pose: Pose) -> bool:
        until = self.spec.states[i].until
        if until == "contact" and self.flight is not None and self.flight.descending(t):
            return touched_down(self, pose)
        if until == "loops" and self.spin is not None:     # the full-rate turns are done
            done = abs(self.spin.angle_at(self.spin.t_ease or self.spin.t1))
            return abs(self.spin.angle_at(t)) >= done - 1e-9 and t < self.bounds[i][1] - 1e-9
        return False

    def _exit(self, i: int, t: float, pose: Pose, draft: Draft) -> None:
        """Record the feet and pose at the end of state i: what state i + 1 starts from."""
        feet = {}
        landing = self.spec.states[i].until == "contact"
        # a leap (lands_on: lead) plants only its lead foot; the other, even brushing the
        # ground (a gap's rim), comes down beside it after
        lead_only = (self.uses(i, "flight") or {}).get("lands_on") == "lead"
        for side in SIDES:
            pitch = float(pose.key[LINK[f"heel_{side}"]])
            ankle = tuple(pose.joint(f"ankle_{side}"))
            if side in draft.sites:
                feet[side] = Foot(True, draft.sites[side], ankle, pitch)
            elif (landing and clearance(pose, self.ground, (side,)) < 2.0
                  and not (lead_only and side not in self.landing_sites)):
                site = site_of(self.skeleton, side, tuple(pose.joint(f"heel_{side}")),
                               tuple(pose.joint(f"toe_{side}")), pitch)
                feet[side] = Foot(True, site, ankle, pitch)
            else:
                feet[side] = Foot(False, ankle[0], ankle, pitch)
        self.last_feet = feet
        self.ends[i] = t
        if i + 1 < len(self.kfs):
            self.carry_held_px[i + 1] = draft.carry_held_px
        if landing and self.flight is not None and self.touchdown is None:
            sides = tuple(self.landing_sites) or SIDES
            sites = [self.landing_sites.get(s, feet[s].site) for s in sides]
            if any(self.uses(j, "swing_arc") is not None for j in range(i + 1, len(self.kfs))):
                sites.append(self.motion.end[0])    # a step after it: to between the feet
            rest = sum(sites) / len(sites) + planning.end_offset(self, sides)
            self.touchdown = (i, t, float(pose.com[0]), rest)
            assert draft.root is not None
            for side in draft.tucked:
                if not feet[side].planted and side in draft.targets:
                    keyed = draft.root[1] + float(draft.relative(f"ankle_{side}")[1])
                    tucked = draft.unfolded.get(side, draft.targets[side])   # (the tuck's)
                    self.tuck_lifts[side] = max(tucked[1] - keyed, 0.0)
            self._absorb = self._absorb_of(t)
        if i + 1 < len(self.kfs):
            if t < self.bounds[i][1] - 1e-9:            # ended early on its event: the
                self.bounds = planning.schedule(self, i + 1, t)   # rest share what is left
            # the next state starts from this one's keyed legs, not from the fall carried
            # on below them (which goes on over it, _carried: else counted twice)
            self.entry_keys[i + 1] = (self.evaluate(i, t, carry=False)[0].key
                                      if self._carrying(i, t)
                                      else self._unheld(i, self._untucked(i, pose, draft),
                                                        draft, feet))
            self.entry_feet[i + 1] = feet
            self.hold_roots[i + 1] = pose.root

    def _untucked(self, i: int, pose: Pose, draft: Draft) -> np.ndarray:
        """The key the state after state i starts from: the pose it ended in, but between two
        states that tuck the legs the tuck lifted as keyed (the tuck lifts them again, by as
        much, so nothing pops): the flight was planned, its feet at the apex at the top,
        with the keys as keyed (planning.key_at), and a leg tucked at the end of ASCENT
        carried into DESCENT's keys put the feet 3-4 px above the apex at the top; a free
        foot tucked in the push-off was lifted twice as the flight began (20 px at once)."""
        if self.uses(i, "tuck") is None or self.uses(i + 1, "tuck") is None:
            return pose.key
        key = pose.key.copy()
        for side in draft.tucked:
            for link in (LINK[f"thigh_{side}"], LINK[f"shin_{side}"]):
                key[link] = draft.key[link]
        return key

    # --- posing ---------------------------------------------------------------------------
    def spin_at(self, t: float) -> float:
        return self.spin.angle_at(t) if self.spin else 0.0

    def landing_site(self, state: int, side: str) -> float | None:
        """Where a landing planned a foot to come down, for a state after the take-off."""
        if self.flight_state is None or state < self.flight_state:
            return None
        return self.landing_sites.get(side)

    @property
    def plan(self) -> FlightPlan | None:
        """The flight plan, once the pose last asked for has taken off (for displays)."""
        if self.flight_state is None or self.state < self.flight_state:
            return None
        return self.flight

    def evaluate(self, i: int, t: float, wind: bool = True,
                 carry: bool = True) -> tuple[Pose, Draft]:
        """The pose of state i at time t: interpolated keyframe, then the behaviours
        (wind=False: a wind-up's hips as the behaviours put them, see _toward_travel;
        carry=False: a landing's hips without the fall carried on, see _carried)."""
        start, end = self.bounds[i]
        s = min(1.0, max(0.0, (t - start) / max(end - start, 1e-9)))
        p1 = self.entry_keys[i]
        p0 = p1 if i == 0 else self.entry_keys[i - 1]
        p3 = self.next_keys[i]
        assert p0 is not None and p1 is not None and p3 is not None   # set entering state i
        if self._absorbing(i):
            key = p1 + (self.kfs[i] - p1) * (1.0 - (1.0 - s) ** 2)
            up = UPPER_BODY     # (eased in: the arms follow the hips down, _absorbing)
            key[up] = p1[up] + (self.kfs[i][up] - p1[up]) * smoothstep(s)
        elif self._absorbing(i - 1) and self.param("landing_hold", 0.0):
            # the crouch held a beat where the absorb stopped (issue 16: it rose at once,
            # then held, then the recovery stood up): only what the keyframe changes from
            # the landing's (a moving hold: head, arms), eased in and out; limited to the
            # landing's short time, the crouch went on down 6-10 px a frame here
            key = p1 + (self.authored[i] - self.authored[i - 1]) * smoothstep(s)
        else:
            key = keyed_between(p0, p1, self.kfs[i], p3, s)
        draft = Draft(self.skeleton, key)
        for name, params in self.spec.states[i].behaviours:
            BEHAVIOURS[name](Ctx(self, i, t, s, params), draft)
        if draft.root is None:              # a state with no placement holds the hips still
            draft.root = self.hold_roots[i]
        elif i == 0 and SEAM_BLEND_S > 0:
            # the hips ease from where the last motion left them to where this one wants
            # them: near a straight leg a 2 px jump of the hips bends the knee 9 px in a
            # frame (a stiff walk's end into a walk); done by the first state's end
            w = smoothstep((t - start) / max(min(SEAM_BLEND_S, end - start), 1e-9))
            r0 = self.hold_roots[0]
            assert r0 is not None                    # the body's own, from the start
            eased = (r0[0] + (draft.root[0] - r0[0]) * w, r0[1] + (draft.root[1] - r0[1]) * w)
            folded = clamp_reach(draft, eased, draft.targets)    # never lower than the legs
            draft.root = folded if folded[1] > eased[1] else eased   # fold (a held crouch)
        if self._push is not None and self._push[0] == i and draft.sites:
            _, y0, y1, power = self._push          # the push-off's rise (_plan_push)
            assert draft.root is not None
            draft.root = clamp_reach(draft, (draft.root[0], y0 + (y1 - y0) * s ** power),
                                     draft.targets)
        if wind and i < self.wind_up and draft.sites:
            keyed = draft.root
            draft.root = self._toward_travel(i, t, draft)
            if draft.root != keyed and self._lean is not None and draft.tucked:
                self._retuck(i, t, s, draft)
        if draft.tucked and draft.tuck_root is not None:
            # (before the landing's placements, which solve the body with the targets set)
            self._tucked_follow(draft)
        if carry and self.touchdown is not None and i > self.touchdown[0] and draft.sites:
            # a step after the landing (a skip's onto the spike's end) rises out of it by
            # the step's end (else, the stepping foot planted, its hold on the hips let go
            # and they dropped 13 px in an instant: the skip slowed x1.5)
            rise = 1.0 - smoothstep(s) if self.uses(i, "swing_arc") is not None else 1.0
            draft.root = self._carried(i, t, draft, rise)
            if draft.tucked and draft.tuck_root is not None:
                self._tucked_follow(draft)      # (down with the hips, before the CoM's fit)
        if self.touchdown is not None and i > self.touchdown[0] and draft.sites:
            draft.root = self._com_at(self.landing_x(t), draft)
            if carry and self._sink is not None:
                draft.root = self._sunk(t, draft)
            if carry:
                self._free_feet_clear(draft)
        if self._settle_x is not None and draft.sites:
            x0, x1 = self._settle_x
            w = smoothstep(t / max(self._settle_by, 1e-9))
            draft.root = self._com_at(x0 + (x1 - x0) * w, draft)
        # once, last, after whatever placed the hips: within reach of the planted feet
        keep_planted(self, draft)
        before = dict(draft.targets)
        hold_low_feet(self, i, t, draft)
        draft.unheld = {side: at for side, at in before.items()
                        if side not in draft.sites and draft.targets.get(side) != at
                        and self._folded_past(draft, side)}
        self._free_in_range(draft)
        pose = solve(draft)
        free = tuple(side for side in SIDES if side not in draft.sites)
        if free:                              # feet in the air: never through the floor
            pose = clear_floor(self, draft, pose, free)
        return clear_arms(self, pose, draft.placed_arms), draft

    def _retuck(self, i: int, t: float, s: float, draft: Draft) -> None:
        """The tuck (behaviours.tuck) done again at the hips a wind-up before a flight over
        a drawn top has moved (_toward_travel, _take_off_cap): its lift depends on where
        the foot is under the bar, and followed from where the hips were keyed a free foot
        held 51 px up behind the near post dropped 46 px as the flight began (the flight's
        tuck is made at the flight's own hips), a 140 x 100 hat's hop slowed x8."""
        for side in draft.tucked:
            draft.targets.pop(side, None)
        draft.tucked, draft.tuck_root = set(), None
        params = self.uses(i, "tuck")
        BEHAVIOURS["tuck"](Ctx(self, i, t, s, params or {}), draft)

    def _unheld(self, i: int, key: np.ndarray, draft: Draft,
                feet: dict[str, Foot]) -> np.ndarray:
        """The key the next state starts from, with a free leg that contact.hold_low_feet
        held nearer the hips than the leg folds (it could not follow: drawn farther out,
        _free_in_range) as it was before the hold: the next state holds it again, from
        there, by as much. Started from the drawn leg, it was held twice, once by each
        state: thighs' free foot (110 px thigh on a 23 px shin), too low to leave the hold
        band in a hop's wind-up, jumped by the hold's lag (20 px) and its knee 43 px the
        instant the push-off began (review 9 N1). A leg that reaches its held target
        starts the next state from it, as it did (the default body's skip holds its free
        foot so into DRIVE: from the leg before the hold, it dipped 17 px lower). A foot
        that comes down as the state ends (a landing) starts the next one planted where it
        is drawn, and one tucked on into a state that tucks from its keyed leg
        (_untucked)."""
        retucked = (draft.tucked if self.uses(i, "tuck") is not None
                    and self.uses(i + 1, "tuck") is not None else set())   # (_untucked)
        still = {side: at for side, at in draft.unheld.items()
                 if not feet[side].planted and side not in retucked}
        if not still:
            return key
        free = Draft(self.skeleton, draft.key, draft.spin, draft.root, still)
        solved = solve(free).key
        key = key.copy()
        for side in still:
            for link in (LINK[f"thigh_{side}"], LINK[f"shin_{side}"]):
                key[link] = solved[link]
        return key

    def _fold(self, side: str) -> float:
        """The shortest a leg folds, hip to ankle (ik.leg_fold)."""
        return leg_fold(self.skeleton, side)

    def _folded_past(self, draft: Draft, side: str) -> bool:
        """Is the foot's target nearer the hips than its leg folds?"""
        assert draft.root is not None
        return math.dist(draft.root, draft.targets[side]) < self._fold(side)

    def _free_in_range(self, draft: Draft) -> None:
        """A free foot's target no nearer the hips than its leg folds (|thigh - shin|,
        1 % and 0.5 px short of it, as ik.hips_within_reach's `folded`), out along the line
        from the hips, where the leg IK draws it anyway. At the fold itself the knee's
        angle changes without bound for the least change of the ankle's distance (as a
        straight leg's does, ik.REACH): thighs' free foot, passing under its hips in a
        hop's wind-up, swung the knee 12 px in a 500th of a second (x2.2 slower, hop card
        R). A body whose thigh and shin are about equal never folds that short."""
        assert draft.root is not None
        hx, hy = draft.root
        for side, (ax, ay) in list(draft.targets.items()):
            if side in draft.sites:
                continue
            fold = self._fold(side)
            d = math.hypot(ax - hx, ay - hy)
            if d < fold and d > 1e-9:
                draft.unfolded[side] = (ax, ay)
                draft.targets[side] = (hx + (ax - hx) * fold / d, hy + (ay - hy) * fold / d)

    @staticmethod
    def _tucked_follow(draft: Draft) -> None:
        """The feet the tuck lifted (behaviours.tuck) moved with the hips where the push-off
        moved them after it (its rise, the wind-up's weight kept toward the travel), or the
        landing's fall carried on (_carried), before the CoM is fitted to its way:
        the tuck's target is the keyed foot lifted, and the keyed foot hangs from the hips.
        Held where the tuck put them, a free foot tucked in the push-off jumped by the
        push's lowering of the hips (16-18 px in a 240th of a second) the moment its lift
        began, and the governor slowed the hop for it (tuning 073, 180, 181: x1.02-1.10)."""
        assert draft.root is not None and draft.tuck_root is not None
        dx, dy = draft.root[0] - draft.tuck_root[0], draft.root[1] - draft.tuck_root[1]
        if abs(dx) + abs(dy) < 1e-9:
            return
        for side in draft.tucked:
            x, y = draft.targets[side]
            draft.targets[side] = (x + dx, y + dy)
        draft.tuck_root = draft.root

    def _toward_travel(self, i: int, t: float, draft: Draft) -> tuple[float, float]:
        """The hips of a wind-up (a state before the flight) moved so that the body's
        weight never goes back against the travel (issue 16): along the travel the CoM is
        never behind the farthest it has been since the motion began (its start
        included). The keyframes are drawn facing right, travelling right; leftwards (the
        character still facing right) their forward crouch, the push-off's lean and the
        heels rising about the toes lurched the CoM 20-60 px the wrong way before the
        flight, and a flip's arms swinging up drew it back 8-10 px either way. Where the
        solved CoM would be behind, the hips take it up to there: the legs (IK, feet
        planted) lean the way the body will fly, the keyframes pose the rest."""
        assert draft.root is not None                # the behaviours placed the hips
        com = solve(draft).com
        cap = self._take_off_cap(float(com[1]))
        floor = min(self._wind_up_floor(i, t), cap)
        along = float(com[0]) * self.dir
        if floor <= along <= cap:
            return draft.root
        return self._com_at(min(max(along, floor), cap) * self.dir, draft)

    def _take_off_cap(self, com_y: float) -> float:
        """How far along the travel (dir * x) a wind-up's CoM at height com_y may be before
        a flight over a drawn top (a hop's over its bar): no farther ahead of the support
        foot's ankle than the flight's own way at take-off leans (thesis A.1: the legs push
        the CoM along the way it flies, the foot under the line of the push): the flight
        leaves beside the near post at planning.OVER_RATE of its speed along the ground (0:
        straight up) and rises at full speed, so its push is (nearly) straight up. Keyed, the
        push-off leaned
        the hips 37-45 px past a 140 x 140 hat's near post before the feet left, and the
        body rose through the bar's first half (38-81 px under it: issue 16). inf for
        every other flight."""
        lean = self._lean
        if lean is None:
            return math.inf
        ratio, ankle_x, ankle_y = lean
        return ankle_x * self.dir + ratio * max(com_y - ankle_y, 0.0)

    def _wind_up_floor(self, i: int, t: float) -> float:
        """The farthest along the travel (dir * x) the wind-up's CoM gets, as the
        behaviours place the hips, from the motion's start to time t of state i: sampled
        every WIND_UP_GRID_S of each wind-up state (planned once a state is entered)."""
        best = float(self._start_pose.com[0]) * self.dir
        for j in range(i + 1):
            times, most = self._wind_grid(j)
            if j < i:
                best = max(best, float(most[-1]))
                continue
            k = bisect_left(times, t + 1e-12) - 1
            if k >= 0:
                best = max(best, float(most[k]))
        return best

    def _wind_grid(self, j: int) -> tuple[list[float], np.ndarray]:
        """State j's grid: its times and the farthest along the travel by each."""
        kept = self._wind_grids.get(j)
        if kept is None:                      # (planning makes it on entering state j)
            for _ in self._wind_grid_steps(j):
                pass
            kept = self._wind_grids[j]
        return kept

    def _wind_grid_steps(self, j: int) -> Generator[None, None, None]:
        """Plan state j's grid (the wind-up's CoM as the behaviours place the hips, every
        WIND_UP_GRID_S), yielding after each pose like the rest of the planning, so the
        app spreads it over frames with the rest (it was a burst of 13-57 poses, up to
        16 ms, inside one planning step)."""
        start, end = self.bounds[j]
        n = max(2, math.ceil((end - start) / WIND_UP_GRID_S) + 1)
        times = [float(x) for x in np.linspace(start, end, n)]
        along = []
        for x in times:
            along.append(float(self.evaluate(j, x, wind=False)[0].com[0]) * self.dir)
            yield
        self._wind_grids[j] = (times, np.maximum.accumulate(np.array(along)))

    def _absorbing(self, i: int) -> bool:
        """Is state i the one a flight touches down into on both feet, not spinning (a
        flip lands out of its tuck: along the spline, as its legs open)? Its keyframe is
        reached straight from the touch-down pose, fast first and slowly last (1 - (1 -
        s)^2, not the Catmull-Rom spline through the flight's keys): the crouch goes on
        down at the contact's speed and slows into the keyframe (thesis A.1 LANDING
        absorbs the ground-contact velocity; issue 16's fourth outside review: keyed
        along the spline, the crouch slowed after touch-down, sank faster again and
        stopped dead, the hips dropping 12, 7, 5, 6, 8, 10, 8 px a frame). That is the
        legs' (A.1: "legs controlled by IK as CoM continues downward, maintaining ground
        contact velocity"): the trunk, head and arms (UPPER_BODY) go to theirs eased in and
        out from the touch-down pose, so at contact they move with the hips and swing after,
        as the fall slows. Fast first too, the arms swung down at their fastest just as the
        hips fell at the contact speed (the sink keeps it, _plan_sink): a 100 px jump drawn
        in 0.5 s had a hand's top speed 40.0 px per 1/60 s (main 36.7, its hips slowing at
        once), and the governor slowed it x1.086 (tests/test_motion_as_drawn.py).
        The state after it may hold the crouch (param landing_hold; evaluate): a
        follow-through held a beat (jump.yaml), out of which the next move or the recovery
        rises once."""
        return (i >= 0 and self.touchdown is not None and i == self.touchdown[0] + 1
                and len(self.landing_sites) == len(SIDES) and self.spin is None)

    def _carrying(self, i: int, t: float) -> bool:
        """Does state i, at time t, carry the landing's fall on (_carried)?"""
        return (self._absorb is not None and self.touchdown is not None
                and i > self.touchdown[0] and t > self.touchdown[1])

    def _absorb_of(self, t_c: float) -> tuple[float, float]:
        """The fall carried on after a touch-down at t_c (_carried), made once: how deep
        (px, + down on screen) and its time constant (s)."""
        assert self.flight is not None
        h = 1e-3
        a, b = self.flight.com_at(t_c - h), self.flight.com_at(t_c)
        fall = (b[1] - a[1]) / h                     # its speed at contact (px/s)
        # the time the fall takes to slow is the same however fast it comes (a deeper give
        # for a faster fall, up to the legs' reach): stopping within the reach by slowing
        # sooner stopped a 33 px a frame stomp dead in 8 ms (review 5, F2: it kept 0.14-0.4
        # of its fall in the first frame on the ground); a landing drawn too short for it
        # slows sooner, so that the knees have given by the motion's end (the next move or
        # the recovery rises from there)
        stop = min(LANDING_STOP_S, (self.duration_s - t_c) / LANDING_STOP_BY)
        deep = LANDING_CARRY_LEG * self.skeleton.leg_length(self.support)
        depth = max(-deep, min(deep, fall * stop))
        return depth, max(stop, 1e-6)

    def _carried(self, i: int, t: float, draft: Draft,
                 share: float = 1.0) -> tuple[float, float]:
        """The hips after touch-down (state i at time t): where the behaviours put them,
        plus the flight's fall at contact carried on and absorbed (thesis A.1 LANDING
        keeps the ground-contact velocity). Along the ground the CoM is on its own way
        (landing_x).

        The knees give as deep as the fall needs, and stay bent: the hips go on
        d (1 - exp(-tau / s)) below where the keyframes put them, s = LANDING_STOP_S,
        d = v s (at most LANDING_CARRY_LEG of the leg, stopping sooner), so they leave the
        ground at its speed and slow by the same share every frame; the next move, or the
        recovery to standing, rises out of it (issue 16: a fast jump's landing lost 75 %
        of its speed in a frame; carried on into the rise it sprang back up; gone by the
        landing state's end, a hop's free foot dipped with the hips and rose 15 px again
        before it came down). A foot still in the air, posed as keyed, is never taken into
        the ground's HOLD_FROM_LEG band (a 150 px hop's free toe dipped to 4.7 px at 2 m/s).
        A foot being caught (brought down to be planted: plant_feet) or stepping is on its
        own path to the ground, which does not go down with the hips (its leg folds as they
        go on: held up by it as if it were keyed, a leap landing backwards on its lead foot,
        its trailing foot's keyed toe low, kept 0.10-0.15 of its fall, then sank on 6-7 px a
        frame, issue 16); only what was held back when it was caught (a hop's free foot,
        keyed low over the landing, caught by the follow-through) is let go, over
        1 / LANDING_LET_GO of its way (at once or by an eighth, the hop's free leg folded so
        fast that the governor slowed the hop x1.6 or x1.07:
        tests/test_hop_cartwheel_looks.py; released all at once as it was planted, the hips
        had dropped 15-17 px in a frame)."""
        assert draft.root is not None                # the behaviours placed the hips
        if self._absorb is None or self.touchdown is None or t <= self.touchdown[1]:
            return draft.root
        depth, stop = self._absorb
        full = depth * (1.0 - math.exp(-(t - self.touchdown[1]) / max(stop, 1e-9))) * share
        dy = full
        for side in SIDES:
            if side not in draft.sites and side not in draft.guided:
                dy = max(dy, -max(self._free_foot_room(draft, side)
                                  + self._free_foot_fold(draft, side), 0.0))
        for side in SIDES:
            caught = draft.guided.get(side)
            if side not in draft.sites and caught is not None:
                let_go = smoothstep(min(1.0, caught[4] * LANDING_LET_GO))
                dy = max(dy, full + self.carry_held_px[i] * (1.0 - let_go))
        draft.carry_held_px = dy - full
        planted = [draft.targets[s][1] for s in draft.sites if s in draft.targets]
        if dy < 0.0 and planted:   # the knees give no deeper than the planted legs fold (a
            # foot swinging through folds its own leg as it comes: over it, a leap's landing
            # stalled for 3 frames with its trailing foot rising)
            low = max(planted) + LANDING_FOLD_LEG * self.skeleton.leg_length(self.support)
            dy = min(0.0, max(dy, low - draft.root[1]))
        return clamp_reach(draft, (draft.root[0], draft.root[1] + dy), draft.targets)

    def _plan_sink(self) -> Generator[None, None, None]:
        """The sink after touch-down re-timed (_sunk), planned once every state is: the CoM's drop
        below its touch-down height as the landing's states place it (keys, the carried
        fall, the fold's floor; every SINK_GRID_S over SINK_WINDOW_S) gives how deep it goes
        (D: the deepest it will yet be where the fold's floor leaves room, so the curve
        slows to rest on the floor, not cut there) and by when at the latest; the curve it
        follows down leaves the ground at the contact's speed v and arrives at D slowing to
        rest (`slowing`, as landing_x along the ground) over T = SINK_POWER D / v (the fall
        slows at an even rate), at least SINK_MIN_S (then faster first, (1 - u)^p, p <=
        LANDING_MAX_POWER) and no later than the landing reaches D. Each piece placed the
        hips on its own clock (the landing key's spline, the carry's e-fold, a
        follow-through's deeper crouch, the floor), so the fall slowed, sped up again and
        stopped dead: a leap landing backwards fell 16.0, 9.0, 6.4, 5.6, 4.1, 7.3, 4.4, 0 px
        a frame (tuning 154), a follow-through dropped 11.4 px in a frame onto the floor
        (tuning 161), a flip's landing rose 1 px and sank again at 4 px a frame (tuning 030;
        sixth outside review F2, F3). How deep the knees give is still theirs; the last pose
        is too."""
        if self.touchdown is None or self.flight is None:
            return
        t_c = self.touchdown[1]
        t_w = min(self.duration_s, t_c + SINK_WINDOW_S)
        if t_w - t_c < 2.0 * SINK_GRID_S:
            return
        times = np.linspace(t_c, t_w, max(3, math.ceil((t_w - t_c) / SINK_GRID_S) + 1))
        heights, floors = [], []
        for t in times:
            state = min(bisect_left(self.ends, float(t)), len(self.ends) - 1)
            pose, draft = self.evaluate(state, float(t))
            heights.append(float(pose.com[1]))
            floors.append(self._com_on_floor(draft))
            yield
        drop = heights[0] - np.array(heights)                 # + down (y is up here)
        below = np.maximum.accumulate(drop[::-1])[::-1]      # the lowest it will yet be
        reach = heights[0] - np.array(floors)                # ... and may be, the hips folded
        # the least room to come (the fold's floor): the curve's bottom is the deepest the
        # landing will yet take the CoM where the floor leaves room for it, so the fall
        # slows to rest there (planned to the as-placed lowest, 40.3 px, with room for
        # 38.0, the curve was cut at the floor and tuning 233's jump stopped dead from
        # 10.8 px a frame; thesis A.1 LANDING absorbs the contact velocity, land25)
        room = np.minimum.accumulate(reach[::-1])[::-1]
        below = np.minimum(below, room)
        bottom = float(below.max())
        h = 1e-3
        speed = (self.flight.com_at(t_c - h)[1] - self.flight.com_at(t_c)[1]) / h
        speed *= self._com_share(float(times[1]))   # (the hips keep it: _com_share)
        if bottom <= SINK_BOTTOM_PX or speed <= 0.0:
            return
        t_last = float(times[np.flatnonzero(drop >= bottom - SINK_BOTTOM_PX)[-1]]) - t_c
        span = max(SINK_POWER * bottom / speed, SINK_MIN_S)
        span = max(min(span, t_last), 1e-3)
        # slower where the knees could not yet fold that deep (held on the fold's floor
        # the CoM stalled, then sank on as the keys crouched): the curve's time longer,
        # keeping the contact speed; where even then it could not, the CoM goes down as
        # far as they yet can fold and no farther (never up again: the least room to come)
        fits = below[times <= t_c + t_last + 1e-9] + SINK_BOTTOM_PX
        power = speed * span / bottom           # (slowing: m, the contact speed kept)
        while span < t_last and not self._sink_fits(times[:fits.size] - t_c, fits, bottom,
                                                    span, power):
            span = min(span * SINK_SLOWER, t_last)
            power = speed * span / bottom
        self._sink = (times, below, heights[0], bottom, span, power)
        # the hips while the CoM's target does not rise (the curve down, the bottom held;
        # until it rises by SINK_BOTTOM_PX): never higher than they have been since
        # touch-down (_sunk). The CoM kept on its target as the arms and head went on down
        # under it raised the hips 0.6 px a frame in the hold, and 0.14 px in the frame
        # before the curve's bottom (tests/test_drawn_speed.py's bottoms out, holds, then
        # rises once); a rule over the whole sink, not a hold from its bottom on (thesis
        # A.1 LANDING absorbs the contact velocity: the knees give, they do not push up).
        self._sink_hips = None
        u = np.clip((times - times[0]) / span, 0.0, 1.0)
        target = np.minimum([bottom * absorbed(float(x), power) for x in u],
                            below)
        rose = np.flatnonzero(target < np.maximum.accumulate(target) - SINK_BOTTOM_PX)
        last = int(rose[0]) if rose.size else times.size
        if last > 2:
            grid = [float(t) for t in times[1:last]]
            hips = []
            for t in grid:
                hips.append(self._hips_at(t))
                yield
            # where the hips turn up between two samples, their lowest lies between them:
            # looked for SINK_HIPS_FINER times finer (held at the grid's lowest, the hips
            # came down past it between samples, then rose to it: 0.07 px, a 100 px jump)
            turns = [k for k in range(1, len(grid) - 1)
                     if hips[k] <= min(hips[:k]) and hips[k + 1] > hips[k]]
            for k in turns:
                step = (grid[k + 1] - grid[k - 1]) / (2 * SINK_HIPS_FINER)
                for j in range(1, 2 * SINK_HIPS_FINER):
                    if j != SINK_HIPS_FINER:
                        grid.append(grid[k - 1] + j * step)
                        hips.append(self._hips_at(grid[-1]))
                        yield
            order = np.argsort(grid, kind="stable")
            self._sink_hips = (np.array(grid)[order],
                               np.minimum.accumulate(np.array(hips)[order]))

    def _hips_at(self, t: float) -> float:
        """The hips' height (y up) as the landing places them at t (_plan_sink)."""
        state = min(bisect_left(self.ends, t), len(self.ends) - 1)
        _, draft = self.evaluate(state, t)
        return float(draft.root[1]) if draft.root is not None else math.inf

    def _com_share(self, t: float) -> float:
        """How far the CoM goes down a px the hips go down at t, just after touch-down,
        the feet planted (SINK_SHARE_MIN .. 1): the sink leaves the ground at the contact
        speed of the hips, not of the CoM. The feet stop at contact and the legs fold under
        the hips, so to keep the CoM at the flight's speed the hips had to speed up at
        touch-down, 18-20 % (tuning 066's jump-stomp: 25.5 -> 30.1 px per 1/120 s, a hand
        with them 31.4, so it played x1.66 where main's x1.46; kept, x1.50; thesis A.1: the
        legs by IK under a body that carries on)."""
        state = min(bisect_left(self.ends, t), len(self.ends) - 1)
        _, draft = self.evaluate(state, t)
        if not draft.sites or draft.root is None:
            return 1.0
        root = draft.root
        y0 = float(solve(draft).com[1])
        draft.root = (root[0], root[1] - 1.0)
        y1 = float(solve(draft).com[1])
        draft.root = root
        return min(1.0, max(SINK_SHARE_MIN, y0 - y1))

    @staticmethod
    def _sink_fits(after: np.ndarray, room: np.ndarray, bottom: float, span: float,
                   power: float) -> bool:
        """Is the sink's curve (_plan_sink) nowhere deeper than there is room for?"""
        u = np.clip(after / span, 0.0, 1.0)
        return all(bottom * absorbed(float(x), power) <= r
                   for x, r in zip(u, room))

    def _sunk(self, t: float, draft: Draft) -> tuple[float, float]:
        """The hips after touch-down moved up or down so that the CoM's drop is the sink's
        curve (_plan_sink) until it reaches the bottom, and is never below where the
        landing will yet take it (the lowest of what is to come: held at the bottom until
        the rise goes above it, the rise as placed)."""
        assert self._sink is not None and draft.root is not None
        times, below, y0, bottom, span, power = self._sink
        if not times[0] < t <= times[-1]:
            return draft.root
        u = min(1.0, (t - float(times[0])) / span)
        want = y0 - min(bottom * absorbed(u, power),
                        float(np.interp(t, times, below)))
        root = draft.root
        floor = min(self._hips_floor(draft), root[1])      # (never raising the keys' own)
        given = dict(draft.targets)

        def com_now() -> np.ndarray:       # (a free foot drawn up as it will be, after)
            draft.targets = dict(given)
            self._free_feet_clear(draft)
            return solve(draft).com

        com = com_now()
        along = self.landing_x(t)          # (where it is along the ground: the legs' IK
        for _ in range(LANDING_FIT_STEPS):  # moves it along as the hips go down)
            miss_x, miss_y = along - float(com[0]), want - float(com[1])
            if abs(miss_y) < LANDING_FIT_PX and abs(miss_x) < LANDING_FIT_PX:
                break
            y = max(root[1] + miss_y, floor)
            root = clamp_reach(draft, (root[0] + miss_x, y), given)
            draft.root = root
            com = com_now()
        draft.targets = given
        held = self._sink_hips
        if held is not None and held[0][0] <= t <= held[0][-1]:
            cap = float(np.interp(t, held[0], held[1]))   # (no higher than they have been)
            if root[1] > cap:
                root = clamp_reach(draft, (root[0], max(cap, floor)), draft.targets)
                draft.root = root
        return root

    def _hips_floor(self, draft: Draft) -> float:
        """The lowest the hips go over the planted feet (LANDING_FOLD_LEG, _carried)."""
        planted = [draft.targets[s][1] for s in draft.sites if s in draft.targets]
        if not planted:
            return -math.inf
        return max(planted) + LANDING_FOLD_LEG * self.skeleton.leg_length(self.support)

    def _com_on_floor(self, draft: Draft) -> float:
        """The CoM's height with the hips of a posed draft lowered to the fold's floor."""
        assert draft.root is not None
        root, floor = draft.root, self._hips_floor(draft)
        if not math.isfinite(floor):
            return -math.inf
        draft.root = (root[0], min(root[1], floor))
        com = float(solve(draft).com[1])
        draft.root = root
        return com

    def _free_foot_room(self, draft: Draft, side: str) -> float:
        """How far the hips can go down before a foot in the air, posed as keyed, comes
        within HOLD_FROM_LEG of the leg of the ground."""
        assert draft.root is not None
        room = math.inf
        band = HOLD_FROM_LEG * self.skeleton.leg_length(side)
        for joint in (f"heel_{side}", f"toe_{side}"):
            rel = draft.relative(joint)
            x = draft.root[0] + float(rel[0])
            room = min(room, draft.root[1] + float(rel[1]) - self.ground(x) - band)
        return room

    def _free_foot_fold(self, draft: Draft, side: str) -> float:
        """How far a foot in the air, posed as keyed, can yet be drawn up towards the hips
        (its leg folding, hip to ankle no closer than TUCK_FOLD_LEG of the leg)."""
        assert draft.root is not None
        ankle, hip = draft.relative(f"ankle_{side}"), draft.relative("pelvis")
        fold = TUCK_FOLD_LEG * self.skeleton.leg_length(side)
        dx = float(ankle[0] - hip[0])
        return max(float(hip[1]) - math.sqrt(max(fold * fold - dx * dx, 0.0))
                   - float(ankle[1]), 0.0)

    def _free_feet_clear(self, draft: Draft) -> None:
        """After touch-down a foot still in the air and not yet being caught (a hop's free
        foot) is kept HOLD_FROM_LEG of the leg over the ground by drawing it up, its own
        leg folding (no closer than TUCK_FOLD_LEG), so the hips go on down and slow to
        rest once: holding the hips up over it instead (_carried's room) stopped them,
        then the follow-through's catch let them go and they sank again, 22 px at 5 px a
        frame in a 140 x 140 hat's hop (thesis A.1 LANDING keeps the ground-contact
        velocity and absorbs it; issue 16)."""
        assert draft.root is not None
        for side in SIDES:
            if side in draft.sites or side in draft.guided:
                continue
            ankle = draft.targets.get(side)
            if ankle is None:
                rel = draft.relative(f"ankle_{side}")
                ankle = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
            pitch = float(draft.key[LINK[f"heel_{side}"]])
            band = HOLD_FROM_LEG * self.skeleton.leg_length(side)
            short = max(self.ground(p[0]) + band - p[1] for p in
                        foot_points(self.skeleton, side, ankle, pitch, draft.spin))
            if short <= 0.0:
                continue
            hip = draft.relative("pelvis")
            hx, hy = draft.root[0] + float(hip[0]), draft.root[1] + float(hip[1])
            fold = TUCK_FOLD_LEG * self.skeleton.leg_length(side)
            top = hy - math.sqrt(max(fold * fold - (ankle[0] - hx) ** 2, 0.0))
            draft.targets[side] = (ankle[0], min(ankle[1] + short, max(top, ankle[1])))

    def landing_x(self, t: float) -> float:
        """Where the CoM is along the ground at time t after touch-down (thesis A.1 LANDING
        keeps the ground-contact velocity and absorbs it; Figure A.6 ends at rest; issue
        16: landings stopped dead and sprang back). It goes on the way it flew at the
        flight's speed, slows without turning back and comes to rest over the feet by the
        motion's end: the cubic from the contact (that speed) to the rest (none), or, when
        the legs could not reach far enough ahead for it to slow that gently
        (planning.reach_for_landing), (1 - u)^p, slowing faster from as near that speed as
        p <= planning.LANDING_MAX_POWER allows. Landing already past its rest (no lead), it eases
        back by the least it must."""
        assert self.touchdown is not None and self.flight is not None
        _, t_c, x_c, rest = self.touchdown
        span = max(self.duration_s - t_c, 1e-9)
        u = min(1.0, max(0.0, (t - t_c) / span))
        fl = self.flight
        speed = max(0.0, self.dir * fl.x_speed(t_c))        # (as it came down)
        lead = self.dir * (rest - x_c)
        if lead <= 1e-6:
            return x_c + (rest - x_c) * smoothstep(u)
        m = speed * span / lead                 # the contact speed in lead per motion time
        return x_c + self.dir * lead * slowing(u, m)

    def _com_at(self, want: float, draft: Draft) -> tuple[float, float]:
        """The hips moved along the ground so that the solved body's CoM is at x `want`:
        the keyframes pose the body, the legs (IK, feet planted) take up the difference.
        A tucked foot (behaviours.tuck: the keyed foot lifted) moves with the hips as they
        are fitted: left where the tuck put it, over the hips plant_feet had set (above
        the landing foot), a hop's free foot stayed 30-36 px ahead of where it hangs from
        the fitted hips, and jumped back there in an instant when the tuck ended with the
        landing (heldout 200 #4: 33 px in a 4000th of a second; no slowing helps a jump,
        so the governor slowed the hop to its x8 cap)."""
        assert draft.root is not None                # the behaviours placed the hips
        root = draft.root
        for _ in range(LANDING_FIT_STEPS):
            miss = want - float(solve(draft).com[0])
            if abs(miss) < LANDING_FIT_PX:
                break
            root = clamp_reach(draft, (root[0] + miss, root[1]), draft.targets)
            draft.root = root
            if draft.tucked and draft.tuck_root is not None:
                self._tucked_follow(draft)
        return root

    def pose_at_tau(self, tau: float) -> tuple[Pose, Draft]:
        """The pose at time tau of the motion's own clock (0 .. duration_s)."""
        if self._ends is None:
            self.plan_now()
        tau = min(max(tau, 0.0), self.duration_s)
        kept = self.posed.get(tau)
        if kept is not None:
            self.state = kept[2]
            return kept[0], kept[1]
        ends = self._ends
        assert ends is not None                      # planned above
        self.state = min(bisect_left(ends, tau), len(ends) - 1)
        return self.evaluate(self.state, tau)

    def state_name(self) -> str:
        spec = self.spec.states[self.state]
        side = {"support": self.support, "swing": self.swing}.get(spec.side)
        return spec.name if side is None else f"{spec.name}_{SIDE_NAMES[side]}"

    def body_after(self) -> Body:
        """The body as this motion will leave it (the next motion starts exactly here)."""
        if self._ends is None:
            self.plan_now()
        assert self.end_body is not None             # planned above
        return self.end_body

    def finish(self) -> Body:
        """The motion played to its end: the body it leaves (its state is the last)."""
        self.state = len(self.kfs) - 1
        self.posed.clear()                       # a trial's poses: not wanted any more
        return self.body_after()
