"""The 3D character's playback in the app: a Timeline3D on a clock that only moves forward.

Like the 2D Performer (doodles/app/performer.py), motions are performed as they come: a
stroke's plan is queued at pen-up and its runs are made as the character plays, the next
motion's planned and timed a few poses a frame while the current one plays
(Timeline3D.prepare_next), so neither a pen-up nor a hand-over costs a frame the whole
synthesis of a motion. Frames are
sampled on the fixed 1/FPS grid of the playback clock, so a replay shows exactly the
frames `main.py simulate` prints for the session. No pygame here.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from doodles.character.model import Character
from doodles.config import AppParams
from doodles.motion.sim3d import Frame3D, Timeline3D
from doodles.world.plan3d import Plan3D

FPS = 60.0


class Performer3D:
    """update(dt) -> motions begun; .frame is the character now; .trail, .flights."""

    def __init__(self, character: Character, params: AppParams, point, heading: float) -> None:
        self.character, self.params = character, params
        self.home, self.home_heading = np.asarray(point, dtype=float), heading
        self.timeline = Timeline3D(character, point, heading, fresh=True)
        self.trail: deque[dict] = deque(maxlen=max(1, params.trail_length))
        self.flights: deque[np.ndarray] = deque(maxlen=max(1, params.parabola_count))
        self.run = None      # no 2D controller run (the screen's goal check skips 3D)
        self._reset_clock()

    def _reset_clock(self) -> None:
        self.t = 0.0
        self.k = 0
        self.frame: Frame3D = self.timeline.frame_at(0.0)
        self._seen: int | None = None
        self._flight = None
        self._trail_clock = 0.0
        self.trail.clear()
        self.flights.clear()

    # --- control ------------------------------------------------------------------------
    def add(self, plan: Plan3D) -> None:
        self.timeline.add(plan)

    def restart(self, plans=()) -> None:
        """Back to where the character first stood; perform `plans` from there."""
        self.timeline = Timeline3D(self.character, self.home, self.home_heading, fresh=True)
        for plan in plans:
            self.timeline.add(plan)
        self._reset_clock()

    def rest_at(self, point, heading: float) -> None:
        """Stand still at a ground point (undo, redo): nothing queued any more."""
        self.timeline.rest_at(point, heading)
        self._reset_clock()

    @property
    def busy(self) -> bool:
        return self.timeline.busy

    @property
    def final_point(self) -> np.ndarray:
        return self.timeline.final_point

    @property
    def final_heading(self) -> float:
        pending = self.timeline.pending
        if pending:
            return pending[-1].end_heading
        if self.timeline.run is not None:
            return self.timeline.place.heading
        return self.timeline.heading

    # --- stepping -----------------------------------------------------------------------
    def update(self, dt: float) -> list[str]:
        self.t += dt
        started: list[str] = []
        k = int(self.t * FPS + 1e-9)
        resting = self.timeline.run is None
        if resting and self.timeline.has_next():     # a new stroke: its first motion is
            self.timeline.prepare_next(max(k, self.k) / FPS, FPS)   # prepared, then starts
        if k > self.k or resting and self.timeline.has_next():
            self.k = max(k, self.k)
            self.frame = self.timeline.frame_at(self.k / FPS)
            index = self.frame.motion_index
            if self.frame.motion is not None and index != self._seen:
                started.append(self.frame.motion)
                self._seen = index
            self._note_flight()
        if self.timeline.run is not None:
            self.timeline.prepare_next(self.k / FPS, FPS)   # the next motion, a little a frame
        self._update_trail(dt)
        return started

    def _note_flight(self) -> None:
        run = self.timeline.run
        plan = None if run is None else run.plan
        if plan is not None and plan is not self._flight:
            self._flight = plan
            path = self.timeline.flight_path()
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
