"""Performing 3D plans: the 2D controllers' poses placed in the world (thesis 5.2).

A Timeline3D performs Plan3Ds (doodles/world/plan3d.py) one after another with the
unchanged 2D controllers: one Run per motion (doodles/motion/synth/runner.py), each
starting from the body the one before left, every pose placed on the ground with the
motion's placement and heading (doodles/world/place3d.py), turning on the heel. A motion
that starts where the body does not stand (a stroke continued from the character's feet,
points between gestures that belong to none) has the body moved there along the unrolled
axis first; a stroke that starts afresh starts it standing. The heading always carries
over. A motion too quick for its turn is slowed down (place3d.turn_time_s).

Runs end when they say (Run.t_end: the 2D speed governor may slow a motion down), so
nothing here assumes a motion lasts as drawn. Frames are in metres, y up (Frame3D).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass, replace

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import JOINT_NAMES
from doodles.motion.simulate import rest_body
from doodles.motion.synth import pacing
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.motion.synth.runner import Body, Foot, Run
from doodles.world.map3d import UNROLL_GROUND_Y, UNROLL_START_X
from doodles.world.place3d import Placement, Turn, place_joints, side_widths, turn_time_s
from doodles.world.plan3d import Plan3D

PREPARE_POSES_PER_FRAME = 8     # the next motion's planning and trial: at least these
                                # poses a frame (the rest of the pacing: synth/pacing.py)
PREPARE_POSES_MAX = pacing.POSES_MAX
START_POSES_PER_FRAME = pacing.START_POSES   # a stroke drawn while the character rests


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


@dataclass
class Next:
    """The next motion's Run, being planned and timed while the current one plays."""

    plan: Plan3D
    index: int
    place: Placement
    run: Run
    previous: float                 # the heading it turns from
    body_x: float
    steps: Iterator[None]           # the run's preparing()
    done: int = 0


class Timeline3D:
    """Plans performed back to back; frame_at(t) (t never decreasing) makes the runs.

    prepare_next(t) (the app, once a frame) readies the next motion's Run while the
    current one plays; without it each Run is made when its motion begins. Either way
    the same Runs and the same frames."""

    def __init__(self, character: Character, point=(0.0, 0.0, 0.0), heading: float = 0.0,
                 fresh: bool = True) -> None:
        self.character = character
        self.controllers = default_controllers()
        self.stand = next(iter(self.controllers.values())).keyframes["stand"]
        skel = character.skeleton
        self.widths = side_widths(skel.length("pelvis"), skel.length("chest"))
        self.pending: deque[Plan3D] = deque()
        self.count = 0
        self.ends: list[Frame3D] = []      # each motion exactly as it ends (t = its run's end)
        self.rest_at(point, heading, fresh)

    def _ground(self, x: float) -> float:
        return -UNROLL_GROUND_Y

    def rest_at(self, point, heading: float, fresh: bool = False) -> None:
        """Stand still at a ground point facing `heading`, forgetting what was queued."""
        self.body = rest_body(self.character, self._ground, UNROLL_START_X, self.stand)
        self.point = np.array([point[0], 0.0, point[2]], dtype=float)
        self.body_x, self.heading, self.fresh = UNROLL_START_X, heading, fresh
        self.place = Placement(self.point, self.point, heading, UNROLL_START_X)
        self.pending.clear()
        self.plan: Plan3D | None = None
        self.index = 0
        self.run: Run | None = None
        self.next: Next | None = None
        self.turn = Turn(0.0, heading, heading, 0.0)

    def add(self, plan: Plan3D) -> None:
        self.pending.append(plan)

    @property
    def final_point(self) -> np.ndarray:
        """Where the character stands when everything queued is done."""
        if self.pending:
            return self.pending[-1].end_point
        if self.plan is not None and self.index < len(self.plan.motions):
            return self.plan.end_point
        return self.point

    def has_next(self) -> bool:
        plan_left = self.plan is not None and self.index < len(self.plan.motions)
        return plan_left or any(p.motions for p in self.pending)

    @property
    def busy(self) -> bool:
        return self.run is not None or self.has_next()

    def _peek(self) -> tuple[Plan3D, int] | None:
        """The plan and index of the next motion to perform (nothing is taken)."""
        if self.plan is not None and self.index < len(self.plan.motions):
            return self.plan, self.index
        return next(((p, 0) for p in self.pending if p.motions), None)

    def _setup(self, plan: Plan3D, index: int, t_begin: float, body: Body, body_x: float,
               heading: float, fresh: bool) -> Next:
        """The next motion's Run (not yet prepared), from `body` standing at body_x."""
        if plan is not self.plan and plan.teleport:
            body = rest_body(self.character, self._ground, UNROLL_START_X, self.stand)
            body_x = UNROLL_START_X
        motion, place = plan.motions[index], plan.placements[index]
        if abs(place.x_from - body_x) > 1e-9:         # it starts where the body stands
            body, body_x = shift_body(body, place.x_from - body_x), place.x_from
        if abs(motion.start[0] - place.x_from) > 1e-6:    # ... and goes from there to its end
            motion = replace(motion, start=(place.x_from, motion.start[1]))
        previous = place.heading if fresh else heading
        need = turn_time_s(previous, place.heading)
        if motion.duration_s < need:                   # too quick for its turn: slowed down
            motion = replace(motion, end_time=motion.start_time + need)
        spec = controller_for(motion.kind, self.controllers)
        run = Run(motion, spec, self.character, self._ground, t_begin, body, deferred=True)
        return Next(plan, index, place, run, previous, body_x, run.preparing())

    def _start_next(self, t_begin: float) -> None:
        peeked = self._peek()
        assert peeked is not None         # called only when has_next() or a stroke waits
        plan, index = peeked
        ready = self.next
        if ready is None or (ready.plan, ready.index) != (plan, index) \
                or ready.run.t_begin != t_begin:
            ready = self._setup(plan, index, t_begin, self.body, self.body_x, self.heading,
                                self.fresh)
        self.next = None
        while self.plan is not plan:
            self.plan = self.pending.popleft()
        ready.run.prepare_now()                        # what is left of its planning
        self.run, self.place, self.body_x = ready.run, ready.place, ready.body_x
        self.turn = Turn.over(t_begin, self.run.t_end, ready.previous, self.place.heading)
        self.fresh = False
        self.motion_index = self.count
        self.index = index + 1
        self.count += 1

    def prepare_next(self, t: float, fps: float = 60.0) -> bool:
        """Plan and time the next motion a few poses at a time (as the 2D Performer does):
        while the current one plays, spread over the first half of the frames it has left
        (at most PREPARE_POSES_MAX a frame); while resting, START_POSES_PER_FRAME a frame,
        to start at t (the caller's clock waits until it is ready). True when ready."""
        following = self._peek()
        if following is None:
            return False
        ready, run = self.next, self.run
        if ready is None or (ready.plan, ready.index) != following:
            if run is not None:
                ready = self._setup(*following, run.t_end, run.body_after(),
                                    run.motion.end[0], self.turn.at(run.t_end), False)
            else:
                ready = self._setup(*following, t, self.body, self.body_x, self.heading,
                                    self.fresh)
            self.next = ready
        if run is None:
            count = START_POSES_PER_FRAME
        else:
            count = pacing.poses_this_frame(ready.done, ready.run.drawn_s,
                                            (ready.run.t_begin - t) * fps,
                                            PREPARE_POSES_PER_FRAME)
        for _ in range(count):
            if ready.run.prepared:
                break
            next(ready.steps, None)
            ready.done += 1
        return ready.run.prepared

    def next_ready(self) -> bool:
        """Is the next motion's Run made and prepared (so starting it costs nothing)?"""
        ready = self.next
        return ready is not None and ready.run.prepared and \
            (ready.plan, ready.index) == self._peek()

    def _finish_run(self) -> None:
        run = self.run
        assert run is not None            # called only while a motion plays
        self.heading = self.turn.at(run.t_end)
        self.body = run.finish()
        self.ends.append(self._frame(run.t_end, self.body.pose, run.motion.kind,
                                     run.state_name(), tuple(sorted(
                                         s for s, f in self.body.feet.items() if f.planted)),
                                     self.motion_index, self.heading))
        self.point, self.body_x = self.place.end, run.motion.end[0]
        self.run = None

    def frame_at(self, t: float) -> Frame3D:
        """The character at time t: the current run's pose, or resting."""
        while self.run is not None and t > self.run.t_end + 1e-12:
            t_end = self.run.t_end
            if not self.has_next():
                self._finish_run()
                break
            self._finish_run()
            self._start_next(t_end)
        if self.run is None and self.has_next():
            ready = self.next
            if ready is not None and (ready.plan, ready.index) == self._peek():
                if t < ready.run.t_begin - 1e-9:       # prepared to start a little later
                    return self.resting_frame(t)
                self._start_next(ready.run.t_begin)
            else:
                self._start_next(t)
        if self.run is None:
            return self.resting_frame(t)
        pose, draft = self.run.pose_at(min(t, self.run.t_end))
        heading = self.turn.at(min(t, self.run.t_end))
        return self._frame(t, pose, self.run.motion.kind, self.run.state_name(),
                           tuple(sorted(draft.sites)), self.motion_index, heading)

    def resting_frame(self, t: float) -> Frame3D:
        """The character standing as it is (nothing started, whatever is queued)."""
        return self._frame(t, self.body.pose, None, None, ("l", "r"), None, self.heading)

    def _frame(self, t, pose, kind, state, planted, index, heading) -> Frame3D:
        joints = {name: (float(x), -float(y)) for name, (x, y)
                  in zip(JOINT_NAMES, pose.joints.tolist(), strict=True)}
        world, com = place_joints(joints, (float(pose.com[0]), -float(pose.com[1])),
                                  self.place, heading, self.widths)
        return Frame3D(t, kind, state, math.degrees(heading), com, world, planted, index)

    def frames(self, fps: float) -> list[Frame3D]:
        """Every frame from t = 0 at fps until the last queued motion ends (as 2D)."""
        out, k = [], 0
        while True:
            out.append(self.frame_at(k / fps))
            k += 1
            run = self.run
            if not self.has_next() and (run is None or k / fps > run.t_end + 1e-9 / fps):
                if run is not None:
                    self._finish_run()              # the last motion's end frame too
                return out

    def flight_path(self, samples: int = 24) -> np.ndarray | None:
        """The current jump's planned centre-of-mass path in the world (n x 3), if any."""
        run = self.run
        plan = None if run is None else run.plan
        if plan is None:
            return None
        pts = []
        for k in range(samples + 1):
            x, y = plan.com_at(plan.t0 + (plan.t1 - plan.t0) * k / samples)
            pts.append(place_joints({"pelvis": (x, -y), "neck": (x, -y)}, (x, -y), self.place,
                                    self.place.heading, (0.0, 0.0))[1])
        return np.asarray(pts, dtype=float)
