"""Performing 3D plans: the one timeline placed on the ground planes (thesis 5.2).

The motions of Plan3Ds (doodles/world/plan3d.py) are performed by the same timeline as in
2D (doodles/motion/timeline.py: chaining, the speed governor, preparation, the recovery to
standing after each stroke), on the unrolled doodle's flat ground; Ground3D is its Placer:
every pose is placed on the ground with its motion's placement and heading
(doodles/world/place3d.py), turning on the heel. A motion that starts where the body does
not stand (a stroke continued from the character's feet, points between gestures that
belong to none) has the body moved there along the unrolled axis first; a stroke that
starts afresh (Plan3D.teleport: far from where the character stands) is reached by bounds
to its start, turning towards it on the heel in the first (Ground3D.travel, the same bounds
as 2D's, always forwards: it popped there in one frame, issue 16, nothing moves more than a
frame's joint-speed limit between strokes; then it was one jump of any length). Only
the very first move of a fresh timeline starts standing where it is drawn. The heading
always carries over. Each turn is paced by the body (place3d.Turn.paced: the run's own
poses, sampled once when it is first shown, keep the sweep plus each joint's own move
under 2D's joint-speed limit). A motion too quick for its turn is slowed down
(place3d.turn_time_s, from how far its starting pose reaches from the pivot).
A recovery stays where its move left the character, facing the way it ended.

Runs end when they say (Run.t_end: the 2D speed governor may slow a motion down), so
nothing here assumes a motion lasts as drawn. Frames are in metres, y up (Frame3D).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, replace

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import JOINT_NAMES
from doodles.motion.synth.runner import Body, Foot
from doodles.motion.timeline import (
    ARRIVED_LEGS,
    Act,
    Cue,
    Shown,
    Timeline,
    arrival,
    bound_px,
    bound_reach_px,
    travel_jump,
)
from doodles.motion.types import Motion
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, UNROLL_GROUND_Y, UNROLL_START_X, Mapped
from doodles.world.place3d import (
    HIP_HALF_WIDTH_RATIO,
    PACE_STEP_S,
    TURN_MAX_SHARE,
    Placement,
    Turn,
    forward_of,
    joint_sides,
    left_of,
    place_joints,
    reach_of,
    side_widths,
    turn_time_s,
)
from doodles.world.plan3d import Plan3D, plan_strokes
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Frame3D:
    t: float
    motion: str | None
    state: str | None
    heading_deg: float
    com: tuple[float, float, float]
    joints: dict[str, tuple[float, float, float]]
    planted: tuple[str, ...] = ()
    motion_index: int | None = None

    def to_json(self) -> dict:
        return {"t": round(self.t, 6), "motion": self.motion, "state": self.state,
                "heading_deg": round(self.heading_deg, 3),
                "com": [round(v, 5) for v in self.com],
                "joints": {k: [round(c, 5) for c in v] for k, v in self.joints.items()}}


def shift_body(body: Body, dx: float) -> Body:
    """The same body dx px further along the unrolled axis (a new stroke's own axis)."""
    pose = body.pose
    joints, com = pose.joints.copy(), np.array(pose.com, dtype=float)
    joints[:, 0] += dx
    com[0] += dx
    pose = replace(pose, root=(pose.root[0] + dx, pose.root[1]), joints=joints, com=com)
    feet = {s: Foot(f.planted, f.site + dx, (f.ankle[0] + dx, f.ankle[1]), f.pitch)
            for s, f in body.feet.items()}
    return Body(pose, feet, body.last_swing)


# The joints whose sweep paces a turn (place3d.Turn.paced): the skeleton's, and the hips'
# and shoulders' side points (place_joints), one a side: the sweep is the same either side.
PACED_NAMES = JOINT_NAMES + ("pelvis_l", "neck_l")


@dataclass
class Where3D:
    """Where one run of the timeline is on the ground: its placement, the heading it turns
    from (and to the placement's, turning: a move) or holds (not turning: rest, recovery),
    and the unrolled x the body stands on after it (the next motion is moved from there).
    pace: (each of PACED_NAMES' offset off Q in px, the leg in px) to pace the turn by
    the body (place3d.Turn.paced); None: the even turn."""

    place: Placement
    previous: float
    body_x: float
    plan: Plan3D | None = None
    turning: bool = False
    pace: tuple[np.ndarray, float] | None = None
    _turn: Turn | None = None

    def heading_at(self, t: float, act: Act | None) -> float:
        if not self.turning or act is None:
            return self.previous
        if self._turn is None:
            self._turn = self._turn_of(act)
        return self._turn.at(t)

    def _turn_of(self, act: Act) -> Turn:
        run = act.run
        if self.pace is None:
            return Turn.over(run.t_begin, run.t_end, self.previous, self.place.heading)
        sides, leg_px = self.pace
        sampled = getattr(run, "sampled", None)
        if sampled is not None:      # the governor's trial posed it already: its samples
            taus, joints = sampled   # (posing ~60 of them again here was a 10-85 ms frame)
            stretch = getattr(run, "stretch", 1.0)
            return Turn.paced(run.t_begin, run.t_end, self.previous, self.place.heading,
                              paced_joints(joints), sides, self.place.x_from, leg_px,
                              times=run.t_begin + taus * stretch)
        span = TURN_MAX_SHARE * (run.t_end - run.t_begin)
        times = run.t_begin + PACE_STEP_S * np.arange(int(span / PACE_STEP_S) + 2)
        kept = getattr(run, "state", None)     # posing moves the run's state: kept as it was
        poses = []
        for t in np.minimum(times, run.t_end):
            poses.append(paced_joints(run.pose_at(float(t))[0].joints))
        if kept is not None:
            run.state = kept
        return Turn.paced(run.t_begin, run.t_end, self.previous, self.place.heading,
                          np.asarray(poses), sides, self.place.x_from, leg_px)

    def after(self, act: Act | None) -> float:
        """The heading when the run ends."""
        return self.heading_at(act.run.t_end, act) if act is not None else self.previous


_SIDE_POINTS = [JOINT_NAMES.index("pelvis"), JOINT_NAMES.index("neck")]


def paced_joints(joints) -> np.ndarray:
    """A pose's joints (J x 2 px; or n poses, n x J x 2) as PACED_NAMES: the hips' and
    shoulders' points added."""
    j = np.asarray(joints, dtype=float)
    return np.concatenate((j, j[..., _SIDE_POINTS, :]), axis=-2)


def pace_of(character: Character) -> tuple[np.ndarray, float]:
    """Where3D.pace for a character."""
    hip, shoulder = (w * PX_PER_M for w in widths_of(character))
    sides = joint_sides(hip, shoulder, JOINT_NAMES)
    sides = np.concatenate((sides, [hip, shoulder]))
    return sides, character.skeleton.leg_length("l")


def resting(point, heading: float) -> Where3D:
    p = np.array([point[0], 0.0, point[2]], dtype=float)
    return Where3D(Placement(p, p, heading, UNROLL_START_X), heading, UNROLL_START_X)


def cues_of(plan: Plan3D, stroke=None) -> list[Cue]:
    """A plan's motions to queue; stroke: the key its stroke's motions share (default:
    the plan is a stroke of its own)."""
    key = ("plan", id(plan)) if stroke is None else ("stroke", stroke)
    return [Cue(m, key, (plan, i)) for i, m in enumerate(plan.motions)]


class Ground3D:
    """The timeline's Placer in 3D (module doc)."""

    def begin(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
              ) -> tuple[Body, Motion, bool, Where3D]:
        plan, index = cue.place
        was: Where3D = before.where if before is not None else timeline.where
        body_x, heading = was.body_x, was.after(before)
        placed = index == 0 and plan.teleport and not (before is not None and before.travel)
        if placed:
            body, body_x = timeline.rest_body(UNROLL_START_X), UNROLL_START_X
        motion, place = cue.motion, plan.placements[index]
        if abs(place.x_from - body_x) > 1e-9:         # it starts where the body stands
            body, body_x = shift_body(body, place.x_from - body_x), place.x_from
        if abs(motion.start[0] - place.x_from) > 1e-6:    # ... and goes from there to its end
            motion = replace(motion, start=(place.x_from, motion.start[1]))
        previous = place.heading if timeline.fresh else heading
        sides, leg_px = pace_of(timeline.character)
        need = turn_time_s(previous, place.heading,
                           reach_of(paced_joints(body.pose.joints), sides, place.x_from), leg_px)
        if motion.duration_s < need:                   # too quick for its turn: slowed down
            motion = replace(motion, end_time=motion.start_time + need)
        return body, motion, placed, Where3D(place, previous, motion.end[0], plan, True,
                                             pace_of(timeline.character))

    def held(self, act: Act) -> Where3D:
        was: Where3D = act.where
        return Where3D(was.place, was.after(act), was.body_x, was.plan)

    def travel(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
               ) -> tuple[Motion, Where3D] | None:
        plan, index = cue.place
        if index != 0 or not plan.teleport:
            return None                          # it goes on from where the body stands
        if before is None and timeline.fresh:
            return None                          # the very first move: starts where drawn
        was: Where3D = before.where if before is not None else timeline.where
        heading = was.after(before)
        x0 = body.feet_x                         # the body's ground point, as placed
        here = was.place.start + (x0 - was.place.x_from) / PX_PER_M * forward_of(heading)
        there = plan.placements[0].start
        way = np.array([there[0] - here[0], 0.0, there[2] - here[2]])
        metres = float(np.hypot(way[0], way[2]))
        leg = timeline.character.skeleton.leg_length("l")
        if before is not None and before.travel and metres * PX_PER_M <= ARRIVED_LEGS * leg:
            settle = arrival(before, cue.motion.start_time)   # the last bound has landed:
            if settle is None:                                # it settles, facing the way
                return None                                   # it came, then the move
            return settle, Where3D(was.place, heading, x0, plan)
        if metres * PX_PER_M < 1.0:
            return None                          # it stands there already
        # 2D's bounds (timeline.bound_reach_px), always forward: in 3D it turns to face the way
        toward = math.atan2(way[2], way[0])
        bound = bound_px(metres * PX_PER_M, bound_reach_px(timeline.character))
        kind = "rebound" if before is not None and before.travel else "bound"
        hop = travel_jump(x0, UNROLL_GROUND_Y, x0 + bound, UNROLL_GROUND_Y,
                          cue.motion.start_time, cue.motion.stroke, kind,
                          goes_on=metres * PX_PER_M - bound > ARRIVED_LEGS * leg,  # a bounce
                          leg_px=leg)
        sides, leg_px = pace_of(timeline.character)
        need = turn_time_s(heading, toward, reach_of(paced_joints(body.pose.joints), sides, x0),
                           leg_px)
        if hop.duration_s < need:                # too quick for its turn: slowed down
            hop = replace(hop, end_time=hop.start_time + need)
        start = np.array([here[0], 0.0, here[2]])
        land = start + bound / PX_PER_M * forward_of(toward)
        place = Placement(start, np.array([land[0], 0.0, land[2]]), toward, x0)
        return hop, Where3D(place, heading, hop.end[0], plan, True, pace_of(timeline.character))


def timeline_3d(character: Character, point=(0.0, 0.0, 0.0), heading: float = 0.0,
                fresh: bool = True, recover: bool = True) -> Timeline:
    """The timeline on the unrolled flat ground, the character standing at a ground point
    facing `heading` (fresh: its first move turns from its own heading, not this one)."""
    def ground(x: float) -> float:
        return -UNROLL_GROUND_Y

    return Timeline(character, ground, Ground3D(), UNROLL_START_X, fresh=fresh,
                    recover=recover, where=resting(point, heading))


def rest_3d(timeline: Timeline, point, heading: float) -> None:
    """Stand still at a ground point facing `heading`, forgetting what was queued."""
    timeline.rest_at(UNROLL_START_X, False, resting(point, heading))


def widths_of(character: Character) -> tuple[float, float]:
    skel = character.skeleton
    return side_widths(skel.length("pelvis"), skel.length("chest"))


def frame_3d(shown: Shown, widths: tuple[float, float]) -> Frame3D:
    """The timeline's pose placed in the world (metres, y up)."""
    where: Where3D = shown.where
    act = shown.act
    heading = where.heading_at(shown.t if act is None else min(shown.t, act.run.t_end), act)
    pose = shown.pose
    joints = {name: (float(x), -float(y)) for name, (x, y)
              in zip(JOINT_NAMES, pose.joints.tolist(), strict=True)}
    world, com = place_joints(joints, (float(pose.com[0]), -float(pose.com[1])),
                              where.place, heading, widths)
    return Frame3D(shown.t, shown.kind, shown.state, math.degrees(heading), com, world,
                   shown.planted, shown.index)


def final_point(timeline: Timeline) -> np.ndarray:
    """Where the character stands when everything queued is done."""
    if timeline.queue:
        plan, index = timeline.queue[-1].place
        return plan.placements[index].end
    act = timeline.current
    where: Where3D = act.where if act is not None else timeline.where
    return where.place.end


def final_heading(timeline: Timeline) -> float:
    """The way it faces then."""
    if timeline.queue:
        return timeline.queue[-1].place[0].end_heading
    act = timeline.current
    if act is not None:
        return act.where.place.heading if act.where.turning else act.where.previous
    return timeline.where.previous


def flight_path(timeline: Timeline, samples: int = 24) -> np.ndarray | None:
    """The current jump's planned centre-of-mass path in the world (n x 3), if any."""
    act = timeline.current
    plan = None if act is None else act.run.plan
    if plan is None or act is None:
        return None
    place = act.where.place
    pts = []
    for k in range(samples + 1):
        x, y = plan.com_at(plan.t0 + (plan.t1 - plan.t0) * k / samples)
        pts.append(place_joints({"pelvis": (x, -y), "neck": (x, -y)}, (x, -y), place,
                                place.heading, (0.0, 0.0))[1])
    return np.asarray(pts, dtype=float)


@dataclass(frozen=True)
class Result3D:
    plans: tuple[Plan3D, ...]
    motions: tuple[Motion, ...]
    placements: tuple[Placement, ...]
    frames: list[Frame3D]
    ends: tuple[Frame3D, ...] = ()     # per motion: the character as it ends (feet down)

    @property
    def mapped(self) -> Mapped:
        return self.plans[0].mapped


def perform_plans(character: Character, plans: Iterable[Plan3D], point, heading: float,
                  fps: float, fresh: bool = True, recover: bool = True
                  ) -> tuple[list[Frame3D], list[Frame3D]]:
    """The plans performed back to back: (frames every 1/fps s, each move as it ends)."""
    timeline = timeline_3d(character, point, heading, fresh, recover)
    for plan in plans:
        timeline.add(cues_of(plan))
    widths = widths_of(character)
    frames = [frame_3d(s, widths) for s in timeline.run_to_end(fps)]
    return frames, [frame_3d(s, widths) for s in timeline.ended]


def simulate_3d(strokes, character: Character, scene: Scene, camera: Camera,
                fps: float = 60.0, config=None, previous_heading: float | None = None,
                recover: bool = True) -> Result3D:
    """Screen strokes -> 3D frames (metres, y up) seen through camera, every 1/fps s.

    previous_heading (radians): the heading the character already has; its first motion
    then turns from it on its heel (else it starts facing its first motion). recover:
    after each stroke's last move the recovery to standing, as in the app."""
    plans = plan_strokes(strokes, scene, camera, config, previous_heading)
    if plans:
        point, heading = plans[0].mapped.origin, plans[0].placements[0].heading \
            if plans[0].placements else plans[0].end_heading
    else:
        right = camera.basis()[0]
        point, heading = np.zeros(3), math.atan2(right[2], right[0])
    fresh = previous_heading is None
    start_heading = heading if previous_heading is None else previous_heading
    frames, ends = perform_plans(character, plans, point, start_heading, fps, fresh, recover)
    return Result3D(tuple(plans), tuple(m for p in plans for m in p.motions),
                    tuple(q for p in plans for q in p.placements), frames, tuple(ends))


def foot_site(frame: Frame3D, side: str, character: Character) -> np.ndarray:
    """Where a foot stands on the ground, on the plane Q (its side offset taken off).

    The flat-ankle point, as the 2D synthesis places feet (doodles/motion/synth/ik.py):
    from the heel when the heel is the lower end, else from the toe. For checks and tests.
    """
    from doodles.motion.synth.ik import flat_offsets
    heel_dx, toe_dx, _ = flat_offsets(character.skeleton, side)
    heading = math.radians(frame.heading_deg)
    fwd = np.array([math.cos(heading), 0.0, math.sin(heading)])
    hip = HIP_HALF_WIDTH_RATIO * character.skeleton.length("pelvis") / PX_PER_M
    shift = (hip if side == "l" else -hip) * left_of(heading)
    heel = np.asarray(frame.joints[f"heel_{side}"]) - shift
    toe = np.asarray(frame.joints[f"toe_{side}"]) - shift
    site = heel - heel_dx / PX_PER_M * fwd if heel[1] <= toe[1] else toe - toe_dx / PX_PER_M * fwd
    return np.array([site[0], 0.0, site[2]])
