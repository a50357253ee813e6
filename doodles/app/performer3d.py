"""The 3D character's playback in the app: a Timeline3D on a clock that only moves forward.

Like the 2D Performer (doodles/app/performer.py), motions are performed as they come: a
stroke's plan is queued at pen-up and its runs are made as the character plays, the next
motion's planned and timed a few poses a frame while the current one plays
(Timeline3D.prepare_next), so neither a pen-up nor a hand-over costs a frame the whole
synthesis of a motion. A motion to start from rest (a stroke drawn while the character
stands, a replay) is prepared a bounded slice a frame while the playback clock waits,
and starts when it is ready, a few frames later; so does a next motion not ready when
the current one ends. Frames are sampled on the fixed 1/FPS grid of the playback clock,
so a replay shows exactly the frames `main.py simulate` prints for the session (after
the resting frames shown while its first motion is prepared). No pygame here.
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
        self._added = False      # a stroke came this update: its analysis and plan had it
        self.frame: Frame3D = self.timeline.resting_frame(0.0)   # its motions start when
        self._seen: int | None = None                             # prepared (update)
        self._flight: object | None = None   # the plan whose flight was noted last
        self._trail_clock = 0.0
        self.trail.clear()
        self.flights.clear()

    # --- control ------------------------------------------------------------------------
    def add(self, plan: Plan3D) -> None:
        self.timeline.add(plan)
        self._added = self._added or bool(plan.motions)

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
        started: list[str] = []
        timeline = self.timeline
        added, self._added = self._added, False
        if self._waiting(dt, prepare=not added):
            self._update_trail(dt)          # the clock waits while the next is prepared
            return started
        if timeline.run is None and timeline.has_next():    # ready: its first frame, now
            self._show(self.k, started)
            self._update_trail(dt)
            return started
        self.t += dt
        k = int(self.t * FPS + 1e-9)
        if k > self.k:
            self._show(k, started)
        if timeline.run is not None and not added:
            timeline.prepare_next(self.k / FPS, FPS)   # the next motion, a little a frame
        self._update_trail(dt)
        return started

    def _waiting(self, dt: float, prepare: bool = True) -> bool:
        """Is a motion to start not prepared yet? (Then a slice of it is prepared, unless
        not `prepare`.) From rest it starts at the frame shown; after the current one only
        when that ends, and the clock waits there only if the next frame is past its end."""
        timeline = self.timeline
        if not timeline.has_next():
            return False
        run = timeline.run
        if run is not None:
            next_t = int((self.t + dt) * FPS + 1e-9) / FPS
            if next_t <= run.t_end + 1e-12 or timeline.next_ready():
                return False
        if not prepare:
            return not timeline.next_ready()
        return not timeline.prepare_next(self.k / FPS, FPS)

    def _show(self, k: int, started: list[str]) -> None:
        self.k = k
        self.frame = self.timeline.frame_at(k / FPS)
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
