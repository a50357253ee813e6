"""The 3D character's playback in the app: the one timeline, placed on the ground, on a clock.

The same timeline as `simulate` and the 2D app (doodles/motion/timeline.py), with the 3D
placement (doodles/world/perform3d.py). A stroke's plan is queued as its motions become
certain, and its runs are made as the character plays, the next motion's planned and
timed a few poses a frame while the current one plays (Timeline.prepare_ahead), so
neither a pen-up nor a hand-over costs a frame the whole synthesis of a motion. A motion
to start from rest (a stroke drawn while the character stands, a replay) is prepared a
bounded slice a frame while the playback clock waits, and starts when it is ready, a few
frames later; so does a next motion not ready when the current one ends. After a
stroke's last move the character recovers to standing, as in 2D. Frames are sampled on
the fixed 1/FPS grid of the playback clock, so a replay shows exactly the frames
`main.py simulate` prints for the session (after the resting frames shown while its first
motion is prepared). No pygame here.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from doodles.character.model import Character
from doodles.config import AppParams
from doodles.motion.synth import pacing
from doodles.world.perform3d import (
    Frame3D,
    cues_of,
    final_heading,
    final_point,
    flight_path,
    frame_3d,
    rest_3d,
    timeline_3d,
    widths_of,
)
from doodles.world.plan3d import Plan3D

FPS = 60.0
PREPARE_POSES_PER_FRAME = 8     # the next motion's planning and trial: at least these
                                # poses a frame (the rest of the pacing: synth/pacing.py)
PREPARE_POSES_MAX = pacing.POSES_MAX
START_POSES_PER_FRAME = pacing.START_POSES   # a stroke drawn while the character rests


class Performer3D:
    """update(dt) -> motions begun; .frame is the character now; .trail, .flights."""

    def __init__(self, character: Character, params: AppParams, point, heading: float) -> None:
        self.character, self.params = character, params
        self.home, self.home_heading = np.asarray(point, dtype=float), heading
        self.widths = widths_of(character)
        self.timeline = timeline_3d(character, point, heading, fresh=True)
        self.trail: deque[dict] = deque(maxlen=max(1, params.trail_length))
        self.flights: deque[np.ndarray] = deque(maxlen=max(1, params.parabola_count))
        self.run = None      # no 2D controller run (the screen's goal check skips 3D)
        self._reset_clock()

    def _reset_clock(self) -> None:
        self.t = 0.0             # the playback clock (the frame shown: k / FPS)
        self.k = 0
        self._added = False      # a stroke came this update: its analysis and plan had it
        self.frame: Frame3D = frame_3d(self.timeline.shown(0.0), self.widths)  # its motions
        self._seen: int | None = None                        # start when prepared (update)
        self._flight: object | None = None   # the plan whose flight was noted last
        self._trail_clock = 0.0
        self.trail.clear()
        self.flights.clear()

    # --- control ------------------------------------------------------------------------
    def add(self, plan: Plan3D, stroke: object = None) -> None:
        """Queue a plan's motions; stroke: the key the plans of one stroke share (the
        pieces of a stroke sent while it is drawn), default: a stroke of its own."""
        self.timeline.add(cues_of(plan, stroke))
        self._added = self._added or bool(plan.motions)

    def restart(self, plans=()) -> None:
        """Back to where the character first stood; perform `plans` from there."""
        self.timeline = timeline_3d(self.character, self.home, self.home_heading, fresh=True)
        for plan in plans:
            self.timeline.add(cues_of(plan))
        self._reset_clock()

    def rest_at(self, point, heading: float) -> None:
        """Stand still at a ground point (undo, redo): nothing queued any more."""
        rest_3d(self.timeline, point, heading)
        self._reset_clock()

    @property
    def busy(self) -> bool:
        return self.timeline.busy

    @property
    def final_point(self) -> np.ndarray:
        return final_point(self.timeline)

    @property
    def final_heading(self) -> float:
        return final_heading(self.timeline)

    @property
    def ends(self) -> list[Frame3D]:
        """Each move performed so far, as it ended (feet down)."""
        return [frame_3d(s, self.widths) for s in self.timeline.ended]

    # --- stepping -----------------------------------------------------------------------
    def update(self, dt: float) -> list[str]:
        """Advance the clock by dt; the kinds of the motions begun. The timeline's clock
        stays on the 1/FPS grid of the frames shown (a motion from rest starts on it)."""
        started: list[str] = []
        timeline = self.timeline
        added, self._added = self._added, False
        if timeline.current is None and timeline.queue:     # from rest, at the frame shown
            if timeline.start(0 if added else START_POSES_PER_FRAME) is not None:
                self._show(self.k, started)                 # (the clock waits till ready)
            self._update_trail(dt)
            return started
        k = int((self.t + dt) * FPS + 1e-9)
        if k > self.k:
            reached, _ = timeline.play(k / FPS, 0 if added else PREPARE_POSES_MAX)
            if reached < k / FPS:               # the next is not ready: the clock waits
                self._update_trail(dt)
                return started
            self._show(k, started)
        self.t += dt
        if timeline.current is not None and not added:
            timeline.prepare_ahead(timeline.current.run.t_end * FPS - self.k,
                                   PREPARE_POSES_PER_FRAME)
        self._update_trail(dt)
        return started

    def _show(self, k: int, started: list[str]) -> None:
        self.k = k
        self.frame = frame_3d(self.timeline.shown(k / FPS), self.widths)
        index = self.frame.motion_index
        if self.frame.motion is not None and index != self._seen:
            started.append(self.frame.motion)
            self._seen = index
        self._note_flight()

    def _note_flight(self) -> None:
        run = self.timeline.run
        plan = None if run is None else run.plan
        if plan is not None and plan is not self._flight:
            self._flight = plan
            path = flight_path(self.timeline)
            if path is not None:
                self.flights.append(path)

    def _update_trail(self, dt: float) -> None:
        self._trail_clock += dt
        if self._trail_clock < self.params.trail_every_s:
            return
        self._trail_clock = 0.0
        if self.frame.motion is not None and self.timeline.run is not None:
            self.trail.append(self.frame.joints)
        elif self.trail:
            self.trail.popleft()         # resting: the ghosts catch up and vanish
