"""The character performing motions as they arrive: a timeline that only grows.

The synthesis is a chain of controller Runs (doodles.motion.synth.runner), each starting
from the body the one before left. Here the chain is built one motion at a time, as the
analyser makes them certain: a motion that arrives while another plays is queued and
follows it back to back (as in simulate_motions), when the one before really ends: a
motion too fast for a body is slowed down (runner.py), so it ends later than drawn. One
that arrives while the character rests starts as soon as it is prepared (below). Playback
time only ever moves forward, so the character never jumps back when a new motion arrives.

Where the character is placed (doodles.motion.simulate.starts_elsewhere, the same rule as
`simulate`): a motion that begins a new stroke far from the character starts with the
character standing at the stroke's start; when resting, so does any far one, and the
first one of all starts where it is drawn.

Cost: a Run is planned and timed before it plays (a trial of the whole motion, 10-60 ms
of work at once), so that work is spread over frames and no frame pays much of it. The
next motion's is made while the current one plays, at least PREPARE_POSES_PER_UPDATE and
at most PREPARE_POSES_MAX poses an update, spread to be done half-way through the current
one, and none in the update a motion arrives (the analysis that found it had that
frame). A motion that arrives while the character rests is made START_POSES_PER_UPDATE
poses an update (about 3 ms) and starts when it is ready, a few frames later: meanwhile
the playback clock waits, so the timeline (every t_begin and t_end) is the one `simulate`
makes, and a replay is the same whatever the machine. Should a next motion not be ready
when the current one ends (one drawn just before), the clock waits for it the same way.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import JOINT_NAMES
from doodles.config import AppParams
from doodles.motion.simulate import rest_body, starts_elsewhere
from doodles.motion.synth import pacing
from doodles.motion.synth.flight import FlightPlan
from doodles.motion.synth.recover import recovery
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.motion.synth.runner import Body, Run
from doodles.motion.types import Motion
from doodles.world.scene import Scene

SCREEN = np.array([1.0, -1.0])  # world (y up) to screen (y down)
PARABOLA_SAMPLES = 24
PREPARE_POSES_PER_UPDATE = 4    # the next motion's planning and trial: at least these
                                # poses an update (the rest of the pacing: synth/pacing.py)
PREPARE_POSES_MAX = pacing.POSES_MAX
START_POSES_PER_UPDATE = pacing.START_POSES


@dataclass
class Pending:
    """The next motion, being planned and timed while the current one plays."""

    motion: Motion
    run: Run
    placed: bool                # it starts with the character placed at its start
    steps: Iterator[None]       # the run's preparing()
    done: int = 0               # poses made so far


@dataclass(frozen=True)
class Parabola:
    """A fitted flight path of the centre of mass, ready to draw (screen px)."""

    points: tuple[tuple[float, float], ...]
    apex: tuple[float, float]


def parabola_of(plan: FlightPlan) -> Parabola:
    """Sample the two half-parabolae of a flight plan (thesis 4.3.2, Figure 4.9)."""
    pts = []
    for k in range(PARABOLA_SAMPLES + 1):
        x, y = plan.com_at(plan.t0 + (plan.t1 - plan.t0) * k / PARABOLA_SAMPLES)
        pts.append((x, -y))
    return Parabola(tuple(pts), (plan.apex[0], -plan.apex[1]))


class Performer:
    """The character's timeline: queue motions, update(dt), read joints."""

    def __init__(self, character: Character, scene: Scene, params: AppParams) -> None:
        self.character, self.scene, self.params = character, scene, params
        self.controllers = default_controllers()
        self._stand = next(iter(self.controllers.values())).keyframes["stand"]
        self.queue: deque[Motion] = deque()
        self.trail: deque[np.ndarray] = deque(maxlen=max(1, params.trail_length))
        self.parabolae: deque[Parabola] = deque(maxlen=max(1, params.parabola_count))
        self.rest_at(scene.start_x, fresh=True)

    def _ground(self, x: float) -> float:
        return -self.scene.ground_at(x)

    # --- control ------------------------------------------------------------------------
    def rest_at(self, x: float, fresh: bool = False) -> None:
        """Stand still at x, forgetting everything queued (clear, undo, a new session)."""
        self.body: Body = rest_body(self.character, self._ground, x, self._stand)
        self.run: Run | None = None
        self.queue.clear()
        self.trail.clear()
        self.parabolae.clear()
        self.t = 0.0
        self.fresh = fresh  # nothing performed yet: the first move may start anywhere
        self.previous: Motion | None = None      # the motion performed last
        self.pending: Pending | None = None
        self.recovering: tuple[Run, Pending] | None = None  # a move, the recovery after it
        self.resting: Run | None = None          # the recovery playing (none after it)
        self._added = False     # motions came this update: their analysis had its time
        self._trail_clock = 0.0
        self._plan: FlightPlan | None = None
        self.joints = self.body.pose.joints * SCREEN
        self.motion_kind: str | None = None

    def add(self, motions: list[Motion]) -> None:
        self.queue.extend(motions)
        self._added = self._added or bool(motions)

    @property
    def busy(self) -> bool:
        return self.run is not None or bool(self.queue)

    @property
    def feet_x(self) -> float:
        return self.body.feet_x

    @property
    def far_px(self) -> float:
        """A stroke starting farther than this from the character: it is placed there."""
        return self.params.teleport_step_ratio * self.scene.max_step_length

    # --- stepping -----------------------------------------------------------------------
    def update(self, dt: float) -> list[str]:
        """Advance playback by dt seconds; the kinds of the motions that started."""
        started: list[str] = []
        added, self._added = self._added, False
        if self.run is None and self.queue:
            budget = 0 if added else START_POSES_PER_UPDATE
            if not self._ready(self.t, idle=True, budget=budget):
                self._rest(dt)                  # being prepared: the clock waits
                return started
            started.append(self._start())
        self.t += dt
        while self.run is not None and self.t > self.run.t_end:
            t_end = self.run.t_end
            self.body = self.run.finish()
            ended = self.run
            self.run = None
            if self._stroke_ends(ended):         # its stroke's last move: back to standing
                rest = self._recovery_after(ended)
                self._advance(rest, 10**6)        # what is left (spread over the move)
                self.run = self.resting = rest.run
                self.recovering = None
                self.motion_kind = None
                continue
            if not self.queue:
                break
            if not self._ready(t_end, idle=False, budget=PREPARE_POSES_MAX):
                self.t = t_end                  # not ready in time: the clock waits for it
                break
            started.append(self._start())
        if self.run is None:
            self._rest(dt)
            return started
        pose, _ = self.run.pose_at(self.t)
        self._note_plan()
        self.joints = pose.joints * SCREEN
        self._update_trail(dt)
        if not added:
            self._prepare_next(dt)
        return started

    def _rest(self, dt: float) -> None:
        """Standing as the last motion left the body (or as placed)."""
        self.joints = self.body.pose.joints * SCREEN
        self.motion_kind = None
        self._update_trail(dt)

    def _placed(self, body: Body, motion: Motion, idle: bool) -> bool:
        """Does this motion start with the character standing at its start?"""
        if idle and (self.fresh or abs(body.feet_x - motion.start[0]) > self.far_px):
            return True
        return starts_elsewhere(body, motion, self.previous, self.far_px)

    def _pending_for(self, motion: Motion, body: Body, t_begin: float, idle: bool) -> Pending:
        """The motion's Run from `body` at t_begin (deferred: prepared a slice at a time)."""
        placed = self._placed(body, motion, idle)
        if placed:
            body = rest_body(self.character, self._ground, motion.start[0], self._stand)
        spec = controller_for(motion.kind, self.controllers)
        run = Run(motion, spec, self.character, self._ground, t_begin, body, deferred=True)
        return Pending(motion, run, placed, run.preparing())

    def _ready(self, t_begin: float, idle: bool, budget: int) -> bool:
        """Is the first queued motion planned and timed? Its Run is made if need be (from
        the body now, at t_begin) and prepared by up to `budget` poses first."""
        motion = self.queue[0]
        if self.pending is None or self.pending.motion is not motion:
            self.pending = self._pending_for(motion, self.body, t_begin, idle)
        self._advance(self.pending, budget)
        return self.pending.run.prepared

    @staticmethod
    def _advance(pending: Pending, count: int) -> None:
        for _ in range(count):
            if pending.run.prepared:
                return
            next(pending.steps, None)
            pending.done += 1

    def _start(self) -> str:
        """Play the first queued motion, prepared (self.pending), from its t_begin."""
        motion = self.queue.popleft()
        pending, self.pending = self.pending, None
        assert pending is not None, "a motion starts only once it is prepared"
        if pending.placed:
            self.trail.clear()
        self.fresh = False
        self.previous = motion
        self.run = pending.run
        self.motion_kind = motion.kind
        return motion.kind

    def _prepare_next(self, dt: float) -> None:
        """Plan and time the queued motion a few poses at a time while the current plays,
        spread over the first half of the frames it has left (PREPARE_POSES_PER_UPDATE to
        PREPARE_POSES_MAX a frame); with none queued, the recovery to standing that
        follows the current move (doodles/motion/synth/recover.py)."""
        if self.run is None:
            return
        if self._stroke_ends(self.run):
            rest = self._recovery_after(self.run)
            frames_left = (self.run.t_end - self.t) / max(dt, 1e-3)
            self._advance(rest, pacing.poses_this_frame(rest.done, rest.run.drawn_s,
                                                        frames_left, PREPARE_POSES_PER_UPDATE))
            return
        if not self.queue:
            return
        motion = self.queue[0]
        if self.pending is None or self.pending.motion is not motion:
            # where the current one leaves the body; a new stroke far away: placed there
            self.pending = self._pending_for(motion, self.run.body_after(), self.run.t_end,
                                             idle=False)
        pending = self.pending
        frames_left = (self.run.t_end - self.t) / max(dt, 1e-3)
        self._advance(pending, pacing.poses_this_frame(pending.done, pending.run.drawn_s,
                                                       frames_left, PREPARE_POSES_PER_UPDATE))

    def _stroke_ends(self, run: Run) -> bool:
        """Is this move the last of its stroke so far (nothing queued, or the next move
        begins another stroke)? Then the recovery to standing follows it, as in simulate."""
        if run is self.resting:
            return False
        return not self.queue or self.queue[0].stroke != run.motion.stroke

    def _recovery_after(self, run: Run) -> Pending:
        """The recovery to standing after this move (doodles/motion/synth/recover.py),
        made once and prepared a slice at a time like a next move."""
        if self.recovering is None or self.recovering[0] is not run:
            motion, spec = recovery(run.motion, run.body_after(), self._ground)
            rest = Run(motion, spec, self.character, self._ground, run.t_end,
                       run.body_after(), deferred=True)
            self.recovering = (run, Pending(motion, rest, False, rest.preparing()))
        return self.recovering[1]

    def _note_plan(self) -> None:
        plan = self.run.plan if self.run is not None else None
        if plan is not None and plan is not self._plan:
            self._plan = plan
            self.parabolae.append(parabola_of(plan))

    def _update_trail(self, dt: float) -> None:
        self._trail_clock += dt
        if self._trail_clock < self.params.trail_every_s:
            return
        self._trail_clock = 0.0
        if self.run is not None:
            self.trail.append(self.joints)
        elif self.trail:
            self.trail.popleft()  # resting: the ghosts catch up and vanish

    def joint_map(self, joints: np.ndarray | None = None) -> dict[str, tuple[float, float]]:
        """Joints by name (screen px), as doodles.render.draw.draw_character wants them."""
        arr = self.joints if joints is None else joints
        return dict(zip(JOINT_NAMES, map(tuple, arr.tolist())))
