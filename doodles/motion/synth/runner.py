"""One motion performed when it was drawn and as fast as it was drawn, if a body can.

`Run` is what everything that plays motions uses (simulate_motions, the app's Performer,
the 3D simulator): the controller FSM of fsm.py, planned on the motion's own clock,
played from `t_begin` to `t_end` of playback time.

Timing (issue 3; thesis 4.3.2: "the time taken to draw is the time taken to move"): a
motion lasts exactly as long as its doodle took to draw, unless a body could not do it
that fast: no joint may move more than 40 px between two frames at 60 fps. Then, and only
then, that one motion is slowed down by the smallest factor that brings every joint
within the limit (governor.py: a trial of the planned motion, and one more on the slowed
motion's own frames, aiming a little under the limit), `t_end` is its stretched end, and
the motions after it start that much later, back to back. Only time is scaled: the
stretched motion is the same plan played slower, so it lands where drawn, peaks at the
drawn apex and spins as many times as drawn. Its Motion keeps the drawing's own times
(start_time, end_time); `drawn_s` and `stretch` say how it was played (t_end - t_begin =
drawn_s x stretch). The decision and its figures: README, "Timing".
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from doodles.character.model import Character
from doodles.motion.synth.body import Body, Foot, clearance
from doodles.motion.synth.fsm import ControllerRun
from doodles.motion.synth.governor import (
    LITERAL,
    TRIAL_HZ,
    Stretch,
    first_guess,
    settled,
    stretch_cap,
    trial,
)
from doodles.motion.synth.pose import Draft, Pose
from doodles.motion.synth.registry import ControllerSpec
from doodles.motion.types import Motion

__all__ = ["Body", "Foot", "Run", "clearance"]

RETRIALS = 3      # trials of a slowed motion at most (a short burst its first slowed
                  # frames straddled is found faster at finer ones: issue 16's fast catches)


class Run(ControllerRun):
    """One motion being performed by its controller, slowed down only if it must be.

    governed=False plays the drawn time whatever the speed (for checks and comparisons).
    deferred=True leaves the planning and the trial to `preparing()` (the app spreads
    them over frames); anything that needs the timing finishes them first.
    """

    def __init__(self, motion: Motion, spec: ControllerSpec, character: Character,
                 ground: Callable[[float], float], t_begin: float, body: Body,
                 governed: bool = True, deferred: bool = False, whole_spin: bool = False) -> None:
        super().__init__(motion, spec, character, ground, body, motion.duration_s, whole_spin)
        self.drawn_s = self.duration_s
        self.t_begin = t_begin
        self.governed = governed
        self._governor: Stretch | None = None if governed else LITERAL
        self._preparing: Iterator[None] | None = None
        if not deferred:
            self.prepare_now()

    # --- planning and timing ------------------------------------------------------------
    def preparing(self) -> Iterator[None]:
        """Plan the motion and find its stretch, yielding after each pose (resumable)."""
        if self._preparing is None:
            self._preparing = self._prepare()
        yield from self._preparing

    def prepare_now(self) -> None:
        for _ in self.preparing():
            pass

    def _prepare(self) -> Iterator[None]:
        yield from self.planning_steps()
        if self._governor is None:                 # a 60 fps playback from t_begin keeps
            literal = yield from trial(self, self.t_begin, keep=True)   # the poses it hits
            cap = stretch_cap(self.drawn_s)
            factor = first_guess(literal, cap)
            stretch = Stretch(1.0, literal, literal)
            if factor > 1.0:                       # slowed: its frames fall elsewhere, and
                self.posed.clear()                 # it is tried again at its own frames
                for _ in range(RETRIALS):          # ... again while the finer frames find
                    slowed = yield from trial(self, hz=TRIAL_HZ * factor)   # it faster
                    stretch = settled(literal, factor, slowed, cap)   # than it allows
                    if stretch.factor <= factor * (1.0 + 1e-6) or stretch.factor >= cap:
                        break
                    factor = stretch.factor
            self._governor = stretch

    @property
    def prepared(self) -> bool:
        """Planned and timed: ready to play."""
        return self._governor is not None and self.planned

    @property
    def governor(self) -> Stretch:
        if not self.prepared:
            self.prepare_now()
        assert self._governor is not None          # prepared
        return self._governor

    @property
    def stretch(self) -> float:
        return self.governor.factor

    @property
    def t_end(self) -> float:
        return self.t_begin + self.drawn_s * self.stretch

    # --- playing ----------------------------------------------------------------------------
    def pose_at(self, t: float) -> tuple[Pose, Draft]:
        """The pose at playback time t (clamped to the motion's t_begin .. t_end)."""
        factor = self.stretch
        elapsed = t - self.t_begin
        return self.pose_at_tau(elapsed if factor == 1.0 else elapsed / factor)
