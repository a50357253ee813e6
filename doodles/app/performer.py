"""The app's character: the one timeline (doodles/motion/timeline.py) fed live, on a clock.

Motions are added as the live reading hands them over (likely moves too, taken back with
Timeline.withdraw when the certain reading turns out otherwise: a switch); the timeline
chains them back to back, places a far stroke, and recovers to standing after a stroke's
last move, exactly as `simulate` does (it is the same timeline). What is the app's own is
the clock and the pacing of the preparation (the timeline's module doc), so that no frame
pays much of it:
the next motion's Run is prepared while the current one plays, at least
PREPARE_POSES_PER_UPDATE and at most PREPARE_POSES_MAX poses an update, spread to be done
half-way through the current one, and none in the update a motion arrives (the analysis
that found it had that frame). A motion that arrives while the character rests is
prepared START_POSES_PER_UPDATE poses an update (about 3 ms) and starts when it is ready,
a few frames later: meanwhile the playback clock waits, so the timeline (every t_begin
and t_end) is the one `simulate` makes, and a replay is the same whatever the machine.
Should a next motion not be ready when the current one ends (one drawn just before), the
clock waits for it the same way. Playback time only ever moves forward. Also the trail
of ghosts and the jumps' parabolae, for the stage to draw. No pygame here.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import JOINT_NAMES
from doodles.config import AppParams
from doodles.motion.synth import pacing
from doodles.motion.synth.flight import FlightPlan
from doodles.motion.synth.runner import Run
from doodles.motion.timeline import Act, Flat, Timeline
from doodles.motion.types import Motion
from doodles.world.scene import Scene

SCREEN = np.array([1.0, -1.0])  # world (y up) to screen (y down)
PARABOLA_SAMPLES = 24
PREPARE_POSES_PER_UPDATE = 4    # the next motion's planning and trial: at least these
                                # poses an update (the rest of the pacing: synth/pacing.py)
PREPARE_POSES_MAX = pacing.POSES_MAX
START_POSES_PER_UPDATE = pacing.START_POSES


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
    """The character's timeline on the app's clock: add motions, update(dt), read joints."""

    def __init__(self, character: Character, scene: Scene, params: AppParams) -> None:
        self.character, self.scene, self.params = character, scene, params
        self.timeline = Timeline(character, self._ground, Flat(self.far_px), scene.start_x)
        self.trail: deque[np.ndarray] = deque(maxlen=max(1, params.trail_length))
        self.parabolae: deque[Parabola] = deque(maxlen=max(1, params.parabola_count))
        self.rest_at(scene.start_x, fresh=True)

    def _ground(self, x: float) -> float:
        return -self.scene.ground_at(x)

    # --- control ------------------------------------------------------------------------
    def rest_at(self, x: float, fresh: bool = False) -> None:
        """Stand still at x, forgetting everything queued (clear, undo, a new session);
        fresh: nothing performed yet, the first move may start anywhere."""
        self.timeline.rest_at(x, fresh)
        self.trail.clear()
        self.parabolae.clear()
        self._added = False     # motions came this update: their analysis had its time
        self._trail_clock = 0.0
        self._plan: FlightPlan | None = None
        self._act: Act | None = None             # the run shown last
        self.joints = self.timeline.body.pose.joints * SCREEN
        self.motion_kind: str | None = None

    def add(self, motions: list[Motion]) -> None:
        """Queue motions as the live reading hands them over; first take back the ones it
        withdraws (motions.withdrawn, doodles/pipeline.py Handed: likely moves the
        certain reading turned out otherwise), switching if one has started
        (Timeline.withdraw)."""
        withdrawn = getattr(motions, "withdrawn", 0)
        if withdrawn:
            self.timeline.withdraw(withdrawn, grown=getattr(motions, "grown", False))
        self.timeline.add(motions)
        self._added = self._added or bool(motions) or bool(withdrawn)

    @property
    def switches(self) -> dict[str, int]:
        """Likely moves taken back so far: "replaced" before they started, "cut" after."""
        return self.timeline.switches

    @property
    def busy(self) -> bool:
        return self.timeline.busy

    @property
    def run(self) -> Run | None:
        """The controller run playing (a move, or the recovery after one), if any."""
        return self.timeline.run

    @property
    def t(self) -> float:
        """Playback time (s)."""
        return self.timeline.t

    @property
    def feet_x(self) -> float:
        return self.timeline.body.feet_x

    @property
    def far_px(self) -> float:
        """A stroke starting farther than this from the character: it jumps there first."""
        return self.params.teleport_step_ratio * self.scene.max_step_length

    # --- stepping -----------------------------------------------------------------------
    def update(self, dt: float) -> list[str]:
        """Advance playback by dt seconds; the kinds of the motions that started."""
        timeline = self.timeline
        started: list[str] = []
        added, self._added = self._added, False
        if timeline.current is None and (timeline.queue or timeline.pending is not None):
            kind = timeline.start(0 if added else START_POSES_PER_UPDATE)
            if kind is None:
                self._rest(dt)                  # being prepared: the clock waits
                return started
            if kind:                            # (not the jump to a far stroke's start)
                started.append(kind)
        started += timeline.play(timeline.t + dt, PREPARE_POSES_MAX)[1]
        act = timeline.current
        if act is None:
            self._rest(dt)
            return started
        if act is not self._act and act.placed:
            self.trail.clear()                  # placed afresh: no ghosts from here
        self._act = act
        shown = timeline.shown()
        self._note_plan()
        self.joints = shown.pose.joints * SCREEN
        self.motion_kind = shown.kind
        self._update_trail(dt)
        if not added:
            timeline.prepare_ahead((act.run.t_end - timeline.t) / max(dt, 1e-3),
                                   PREPARE_POSES_PER_UPDATE)
        return started

    def _rest(self, dt: float) -> None:
        """Standing as the last motion left the body (or as placed; after a switch, the
        frame it cut at, until the right move is ready)."""
        self.joints = self.timeline.shown().pose.joints * SCREEN
        self.motion_kind = None
        self._update_trail(dt)

    def _note_plan(self) -> None:
        run = self.timeline.run
        plan = run.plan if run is not None else None
        if plan is not None and plan is not self._plan:
            self._plan = plan
            self.parabolae.append(parabola_of(plan))

    def _update_trail(self, dt: float) -> None:
        self._trail_clock += dt
        if self._trail_clock < self.params.trail_every_s:
            return
        self._trail_clock = 0.0
        if self.timeline.run is not None:
            self.trail.append(self.joints)
        elif self.trail:
            self.trail.popleft()  # resting: the ghosts catch up and vanish

    def joint_map(self, joints: np.ndarray | None = None) -> dict[str, tuple[float, float]]:
        """Joints by name (screen px), as doodles.render.draw.draw_character wants them."""
        arr = self.joints if joints is None else joints
        return dict(zip(JOINT_NAMES, map(tuple, arr.tolist())))
