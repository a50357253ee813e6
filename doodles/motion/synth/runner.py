"""The controller FSM runner (thesis 4.3.2, Appendix A): one Run per motion.

States follow each other in the YAML's order. A state ends when its share of the
gesture's drawing time is used up, or earlier on its event (`until: contact`: the feet
touch the ground while coming down; `until: loops`: the spin is done); what is left of the
motion is then shared out among the remaining states, so the motion still lasts exactly
as long as its doodle took to draw. Each state's interpolation starts from the pose the
previous state really ended in, so nothing pops, within a motion or between motions.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import JOINT, LINK, centre_of_mass, joint_positions, relative_angles
from doodles.motion.synth.behaviours import BEHAVIOURS, Ctx
from doodles.motion.synth.flight import plan_flight
from doodles.motion.synth.ik import planted_ankle, site_of, two_link_ik
from doodles.motion.synth.interp import catmull_rom
from doodles.motion.synth.keyframes import mirrored
from doodles.motion.synth.limits import (
    MIN_GROUND_SHARE,
    TUCK_MARGIN,
    body_radius,
    limit_key,
    min_rise_time,
    min_spin_time,
)
from doodles.motion.synth.plans import ArcPlan, SpinPlan
from doodles.motion.synth.pose import Draft, Pose, solve
from doodles.motion.synth.registry import ControllerSpec
from doodles.motion.types import Motion

SIDES = ("l", "r")
SIDE_NAMES = {"l": "LEFT", "r": "RIGHT"}
CONTACT_TOL_PX = 0.5
LANDING_TOL_PX = 2.0         # a landing foot this close to its planned site has landed
ARM_CLEAR_PX = 0.5           # a hand stays this far above the ground


@dataclass
class Foot:
    """A foot at a state boundary: planted at a site (its flat-ankle x) or in the air."""

    planted: bool
    site: float
    ankle: tuple[float, float]
    pitch: float


@dataclass
class Body:
    """What one motion hands to the next: the pose, the feet, which foot stepped last."""

    pose: Pose
    feet: dict[str, Foot]
    last_swing: str = "r"


def clearance(pose: Pose, ground: Callable[[float], float],
              sides: tuple[str, ...] = SIDES) -> float:
    """Lowest height of a heel or toe above the ground (negative: below)."""
    return min(pose.joints[i][1] - ground(pose.joints[i][0])
               for side in sides for i in (JOINT[f"heel_{side}"], JOINT[f"toe_{side}"]))


class Run:
    """One motion being performed by its controller."""

    def __init__(self, motion: Motion, spec: ControllerSpec, character: Character,
                 ground: Callable[[float], float], t_begin: float, body: Body) -> None:
        self.motion, self.spec, self.ground = motion, spec, ground
        self.skeleton = character.skeleton
        self.t_begin = t_begin
        self.t_end = t_begin + max(motion.duration_s, 1e-3)
        self.span = motion.end[0] - motion.start[0]
        rightward = motion.direction == "right" if self.span == 0 else self.span > 0
        self.dir = 1.0 if rightward else -1.0
        self.swing = self._choose_swing(body)
        self.support = self.other(self.swing)
        keys = [spec.keyframes[s.keyframe] for s in spec.states]
        self.kfs = [mirrored(k) if self.swing == "r" else k for k in keys]   # authored: swing = l
        self.limited: set[int] = set()
        self.fractions = self._fractions(body)
        self.bounds = self._schedule(0, t_begin)
        self.entry_keys: list[np.ndarray | None] = [body.pose.key] + [None] * (len(keys) - 1)
        self.entry_feet = [copy.deepcopy(body.feet)] + [None] * (len(keys) - 1)
        self.state = 0
        self.plan = self.arc = self.spin = None
        self.landing_sites: dict[str, float] = {}
        self.hold_root = self.start_root = body.pose.root
        self.last_feet = body.feet
        self._enter(0, body.pose)

    # --- set-up -----------------------------------------------------------------------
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

    def _schedule(self, first: int, t_from: float) -> list[tuple[float, float]]:
        """State time bounds from `first` on, sharing [t_from, t_end] by the fractions."""
        old = getattr(self, "bounds", [])[:first]
        fractions = self.fractions[first:]
        total = sum(fractions) or 1.0
        out, t = list(old), t_from
        for f in fractions:
            dt = (self.t_end - t_from) * f / total
            out.append((t, t + dt))
            t += dt
        out[-1] = (out[-1][0], self.t_end)
        return out

    def _fractions(self, body: Body) -> list[float]:
        """The states' shares of the motion; a big or spinning jump's airborne states
        borrow time from its ground states (limits.py rule 2; the total stays literal)."""
        out = [s.fraction for s in self.spec.states]
        air = [i for i in range(len(out)) if self._uses(i, "flight") is not None]
        planned = sum(out[i] for i in air)
        if not air or planned >= 1.0:
            return out
        need = self._air_time_needed(body, air, out) / (self.t_end - self.t_begin)
        share = min(max(planned, need), 1.0 - MIN_GROUND_SHARE)
        if share <= planned:
            return out
        return [f * (share / planned if i in air else (1.0 - share) / (1.0 - planned))
                for i, f in enumerate(out)]

    def _air_time_needed(self, body: Body, air: list[int], fractions: list[float]) -> float:
        """The shortest flight that keeps the CoM's rise and fall, and the spin, drawable."""
        m = self.motion
        com_y = float(body.pose.com[1])
        land_y = com_y + self.ground(m.end[0]) - self.ground(m.start[0])
        apex_y = -m.apex[1]
        ratio = 0.5 if abs(self.span) < 1e-6 else (m.apex[0] - m.start[0]) / self.span
        ratio = min(0.75, max(0.25, ratio))
        need = max(min_rise_time(apex_y - com_y) / ratio,
                   min_rise_time(apex_y - land_y) / (1 - ratio))
        spins = [i for i in air if self._uses(i, "spin") is not None]
        if spins:
            tuck = max(spins, key=lambda i: fractions[i])
            draft = Draft(self.skeleton, self.kfs[tuck])
            radius = TUCK_MARGIN * body_radius(self.skeleton, draft.relative_joints(),
                                               draft.relative_com())
            ramped = 0.5 * fractions[spins[0]] + 0.375 * fractions[spins[-1]] \
                + sum(fractions[i] for i in spins[1:-1])          # the full-rate equivalent
            need = max(need, min_spin_time(360.0 * max(1, m.loops), radius, self.span,
                                           ramped / sum(fractions[i] for i in air)))
        return need

    # --- plans made on entering a state ------------------------------------------------
    def _uses(self, i: int, name: str) -> dict | None:
        for bname, params in self.spec.states[i].behaviours:
            if bname == name:
                return params
        return None

    def _run_of(self, i: int, name: str) -> int:
        """The last state of the consecutive run of states from i that use a behaviour."""
        j = i
        while j + 1 < len(self.spec.states) and self._uses(j + 1, name) is not None:
            j += 1
        return j

    def _enter(self, i: int, pose: Pose) -> None:
        self._limit(i, pose)
        if self._uses(i, "flight") is not None and self.plan is None:
            self._plan_flight(i, pose)
        if self._uses(i, "spin") is not None and self.spin is None:
            self._plan_spin(i)
        if self._uses(i, "swing_arc") is not None and self.arc is None:
            self._plan_arc(i, pose)

    def _limit(self, i: int, pose: Pose) -> None:
        """Approach the keyframes only as far as their time allows (limits.py rule 1); a
        flight's keyframes all at take-off, since its landing is planned with the last."""
        if i in self.limited:
            return
        last = self._run_of(i, "flight") if self._uses(i, "flight") is not None else i
        entry = pose.key
        for j in range(i, last + 1):
            self.kfs[j] = limit_key(self.skeleton, entry, self.kfs[j],
                                    self.bounds[j][1] - self.bounds[j][0])
            entry = self.kfs[j]
            self.limited.add(j)

    def _plan_spin(self, i: int) -> None:
        """thesis A.2: loops x 360 degrees; the turn ramps up over the first spinning state
        (the curl) and down over the last (the uncurl), done before its last quarter."""
        last = self._run_of(i, "spin")
        sign = 1.0 if self.spec.params.get("spin", "forward") == "forward" else -1.0
        loops = max(1, self.motion.loops)
        t0, full = self.bounds[i]
        ease, t1 = self.bounds[last] if last > i else (full, full)
        if last == i:
            full = t0
        t1 = ease + 0.75 * (t1 - ease)
        self.spin = SpinPlan(t0, t1, sign * 360.0 * loops, loops, full, ease)

    def _plan_arc(self, i: int, pose: Pose) -> None:
        last = self._run_of(i, "swing_arc")
        m, side = self.motion, self.swing
        site = m.end[0]
        land = planted_ankle(self.skeleton, side, site, float(self.kfs[last][LINK[f"heel_{side}"]]),
                             self.ground)
        lift_px = max(0.0, -m.apex[1] - self.ground(m.apex[0]))
        cap = self.param("lift_cap_leg_ratio", 0.45) * self.skeleton.leg_length(side)
        height = min(lift_px * self.param("lift_scale", 1.0), cap)
        apex_u = 0.5 if abs(self.span) < 1e-6 else (m.apex[0] - m.start[0]) / self.span
        start = tuple(pose.joint(f"ankle_{side}"))
        self.arc = ArcPlan(self.bounds[i][0], self.bounds[last][1], start, land, site, height,
                           min(0.85, max(0.15, apex_u)))

    def _plan_flight(self, i: int, pose: Pose) -> None:
        """thesis A.1: CoM from its take-off position, via the apex, to where it must be
        for the feet to land on the doodle's end point."""
        last = self._run_of(i, "flight")
        lands_on = (self._uses(last, "flight") or {}).get("lands_on", "both")
        feet = SIDES if lands_on == "both" else (self.support,)
        draft = Draft(self.skeleton, self.kfs[last])
        sites = {s: site_of(self.skeleton, s, tuple(draft.relative(f"heel_{s}")),
                            tuple(draft.relative(f"toe_{s}")),
                            float(self.kfs[last][LINK[f"heel_{s}"]]))
                 for s in feet}
        root_x = self.motion.end[0] - sum(sites.values()) / len(sites)
        root_y = max(planted_ankle(self.skeleton, s, root_x + sites[s],
                                   float(self.kfs[last][LINK[f"heel_{s}"]]), self.ground)[1]
                     - draft.relative(f"ankle_{s}")[1] for s in feet)
        self.landing_sites = {s: root_x + sites[s] for s in feet}
        com = draft.relative_com()
        end = (root_x + com[0], root_y + com[1])
        apex = (self.motion.apex[0], -self.motion.apex[1])
        self.plan = plan_flight(self.bounds[i][0], self.bounds[last][1], tuple(pose.com), end,
                                apex, self.param("apex_margin_px", 8.0))

    def spin_at(self, t: float) -> float:
        return self.spin.angle_at(t) if self.spin else 0.0

    # --- stepping -------------------------------------------------------------------------
    def evaluate(self, i: int, t: float) -> tuple[Pose, Draft]:
        """The pose of state i at time t: interpolated keyframe, then the behaviours."""
        start, end = self.bounds[i]
        s = min(1.0, max(0.0, (t - start) / max(end - start, 1e-9)))
        n = len(self.kfs)
        p1 = self.entry_keys[i]
        p0 = p1 if i == 0 else self.entry_keys[i - 1]
        key = catmull_rom(p0, p1, self.kfs[i], self.kfs[(i + 1) % n], s)
        draft = Draft(self.skeleton, key)
        for name, params in self.spec.states[i].behaviours:
            BEHAVIOURS[name](Ctx(self, i, t, s, params), draft)
        if draft.root is None:              # a state with no placement holds the hips still
            draft.root = self.hold_root
        pose = solve(draft)
        free = tuple(side for side in SIDES if side not in draft.sites)
        if free:                              # feet in the air: never through the floor
            pose = self._clear_floor(draft, pose, free)
        return self._clear_arms(pose), draft

    def _clear_floor(self, draft: Draft, pose: Pose, free: tuple[str, ...]) -> Pose:
        """A foot in the air that would scrape the floor (a hill, a step's edge) bends its
        leg out of the way (the CoM stays on its parabola); if the leg cannot and no foot
        is planted, the whole body is lifted."""
        given = dict(draft.targets)
        for side in free:
            sink = -clearance(pose, self.ground, (side,))
            if sink > 0:
                ankle = pose.joint(f"ankle_{side}")
                draft.targets[side] = (float(ankle[0]), float(ankle[1]) + sink + 0.25)
        if draft.targets != given:
            pose = solve(draft)
            sink = -clearance(pose, self.ground, free)
            if sink > 0 and not draft.sites:
                draft.root = (draft.root[0], draft.root[1] + sink)
                pose = solve(draft)
            draft.targets = given
        return pose

    def _clear_arms(self, pose: Pose) -> Pose:
        """Long arms never reach through the floor (a landing crouch, a flip's take-off): a
        hand that would rests on the floor under where the keyframe puts it, the arm bent
        at the elbow (two-link IK, elbow back), so it slides along the ground as the arm
        swings; arms that clear the ground are left exactly as keyed (the default's always)."""
        skel, ground = self.skeleton, self.ground
        absolute = list(pose.absolute)
        shoulder = pose.joint("neck")
        for side in SIDES:
            upper, lower = LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]
            hand = pose.joint(f"hand_{side}")
            floor = ground(float(hand[0])) + ARM_CLEAR_PX
            if hand[1] >= floor:
                continue
            # the hand slides along the floor under the keyed hand, elbow bent back
            bent_up, bent_low = two_link_ik((-shoulder[0], shoulder[1]), (-hand[0], floor),
                                            skel.lengths[upper], skel.lengths[lower])
            absolute[upper], absolute[lower] = -bent_up, -bent_low
        changed = absolute != list(pose.absolute)
        if not changed:
            return pose
        joints = joint_positions(skel, pose.root, absolute)
        key, rel = pose.key.copy(), relative_angles(absolute)
        for side in SIDES:
            for link in (LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]):
                key[link] += (rel[link] - key[link] + 180.0) % 360.0 - 180.0
        return Pose(pose.root, tuple(absolute), joints, key, centre_of_mass(skel, joints),
                    pose.spin)

    def _exit(self, i: int, t: float, pose: Pose, draft: Draft) -> None:
        """Record the feet and pose at the end of state i and enter state i + 1."""
        feet = {}
        landing = self.spec.states[i].until == "contact"
        for side in SIDES:
            pitch = float(pose.key[LINK[f"heel_{side}"]])
            ankle = tuple(pose.joint(f"ankle_{side}"))
            if side in draft.sites:
                feet[side] = Foot(True, draft.sites[side], ankle, pitch)
            elif landing and clearance(pose, self.ground, (side,)) < 2.0:
                site = site_of(self.skeleton, side, tuple(pose.joint(f"heel_{side}")),
                               tuple(pose.joint(f"toe_{side}")), pitch)
                feet[side] = Foot(True, site, ankle, pitch)
            else:
                feet[side] = Foot(False, ankle[0], ankle, pitch)
        self.last_feet = feet
        self.hold_root = pose.root
        if i + 1 < len(self.kfs):
            if t < self.bounds[i][1] - 1e-9:            # ended early on its event
                self.bounds[i] = (self.bounds[i][0], t)
                self.bounds = self._schedule(i + 1, t)
            self.entry_keys[i + 1] = pose.key
            self.entry_feet[i + 1] = feet
            self.state = i + 1
            self._enter(i + 1, pose)

    def _event(self, i: int, t: float, pose: Pose) -> bool:
        until = self.spec.states[i].until
        if until == "contact" and self.plan is not None and self.plan.descending(t):
            return self._touched_down(pose)
        if until == "loops" and self.spin is not None:     # the full-rate turns are done
            done = abs(self.spin.angle_at(self.spin.t_ease or self.spin.t1))
            return abs(self.spin.angle_at(t)) >= done - 1e-9 and t < self.bounds[i][1] - 1e-9
        return False

    def _touched_down(self, pose: Pose) -> bool:
        """The landing feet are on the ground where the doodle ends (thesis A.1); a foot
        touching down short of that only scrapes (its leg bends: _clear_floor)."""
        landing = tuple(self.landing_sites) or SIDES
        if clearance(pose, self.ground, landing) >= CONTACT_TOL_PX:
            return False
        for side, site in self.landing_sites.items():
            pitch = float(pose.key[LINK[f"heel_{side}"]])
            got = site_of(self.skeleton, side, tuple(pose.joint(f"heel_{side}")),
                          tuple(pose.joint(f"toe_{side}")), pitch)
            if abs(got - site) > LANDING_TOL_PX:
                return False
        return True

    def pose_at(self, t: float) -> tuple[Pose, Draft]:
        """Advance the FSM to time t (never backwards) and pose the character."""
        while self.state < len(self.kfs) - 1 and t > self.bounds[self.state][1]:
            i = self.state
            pose, draft = self.evaluate(i, self.bounds[i][1])
            self._exit(i, self.bounds[i][1], pose, draft)
        pose, draft = self.evaluate(self.state, t)
        if self.state < len(self.kfs) - 1 and self._event(self.state, t, pose):
            self._exit(self.state, t, pose, draft)
            pose, draft = self.evaluate(self.state, t)
        return pose, draft

    def state_name(self) -> str:
        spec = self.spec.states[self.state]
        side = {"support": self.support, "swing": self.swing}.get(spec.side)
        return spec.name if side is None else f"{spec.name}_{SIDE_NAMES[side]}"

    def finish(self) -> Body:
        """The body as this motion leaves it (the next motion starts exactly here).

        The FSM walks through every state it has not reached yet (a motion shorter than a
        frame, or states that fall between two frames), so each state starts from the
        pose the previous one really ended in.
        """
        last = len(self.kfs) - 1
        while self.state < last:
            i = self.state
            pose, draft = self.evaluate(i, self.bounds[i][1])
            self._exit(i, self.bounds[i][1], pose, draft)
        pose, draft = self.evaluate(last, self.t_end)
        self._exit(last, self.t_end, pose, draft)
        return Body(pose, self.last_feet, self.swing)
