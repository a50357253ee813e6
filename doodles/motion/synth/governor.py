"""The speed governor: how much slower than drawn a motion must play for a body to do it.

Issue 3 asks for two things that a doodle drawn faster than a body can move makes
conflict: the time taken to draw is the time taken to move (thesis 4.3.2), and no joint
moves more than 40 px between two frames at 60 fps. limits.py first gives up amplitude
(smaller wind-ups, a spin sized to the tuck) to keep the drawn time; what a body still
cannot do in that time is slowed down here, by the smallest factor that brings it within
the limit, and by nothing at all when it already is.

The motion is planned once, on its own clock (fsm.py), and a slowed motion is that same
plan played slower: only time is scaled, so it lands, peaks and spins exactly as drawn,
and every joint's speed falls by exactly the factor. A trial, the planned motion sampled
every 1/TRIAL_HZ s, gives the largest move any joint makes in a 60 fps frame (measured
at two phases of the frame grid) and the fastest any joint goes; the factor is the larger
of frame move / TARGET_STEP_PX and speed / SPEED_CAP_PX (the speed bounds what a frame
of any phase can show, so a burst one grid would split in two is still caught). A motion
to be slowed is tried once more on its slowed frames (k times finer), and the factor set
from that trial: a move shorter than a frame does not shrink exactly as 1 / k.
"""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from doodles.character.skeleton import JOINT_NAMES
from doodles.motion.synth.limits import MAX_SPEED_PX_S

if TYPE_CHECKING:
    from doodles.motion.synth.fsm import ControllerRun

STEP_FPS = 60.0                      # issue 3: the limit is per frame at 60 fps
LIMIT_STEP_PX = MAX_SPEED_PX_S / STEP_FPS       # 40 px
TARGET_STEP_PX = LIMIT_STEP_PX - 2.0  # a frame's move: aim 2 px under it (other phases)
SPEED_CAP_PX = LIMIT_STEP_PX - 1.0    # the top speed, 1 px under it (a sampled chord
                                      # averages a curve's speed down a little)
TRIAL_HZ = 2 * STEP_FPS              # samples of the trial: two per 60 fps frame
MAX_STRETCH = 8.0                    # a move plays at most 8x slower than drawn ...
MAX_SLOWED_S = 4.0                   # ... or, when it must, up to this long: a back flip
                                     # flicked in 0.1 s needs 1.1-1.3 s, and the 8x cap alone
                                     # played it in 0.8 s with a hand moving 51-58 px a frame
                                     # (issue 16's third outside review) ...
FASTEST_DRAWN_S = 0.08               # ... when drawn in at least this long: a scribble's
                                     # fragments (179 "moves" of 0.01-0.03 s from 4 s of
                                     # scribble) keep the 8x cap, else they played 192 s


@dataclass(frozen=True)
class Moves:
    """What a trial found: the fastest joint, as a frame shows it and at its fastest."""

    frame_px: float            # the largest move of a joint in a 60 fps frame (2 phases)
    speed_px: float            # the fastest a joint goes, in px per 1/60 s (1/TRIAL_HZ s)

    @property
    def need(self) -> float:
        """How many times too fast: a frame's move over TARGET_STEP_PX, or the top speed
        over SPEED_CAP_PX (then no frame of any phase moves more than LIMIT_STEP_PX)."""
        return max(self.frame_px / TARGET_STEP_PX, self.speed_px / SPEED_CAP_PX)

    def slowed(self, factor: float) -> Moves:
        return Moves(self.frame_px / factor, self.speed_px / factor)


@dataclass(frozen=True)
class Stretch:
    """The governor's answer for one motion."""

    factor: float              # 1.0: the drawn time; else the motion takes factor x longer
    literal: Moves             # the trial at the drawn time
    played: Moves              # ... as played (from the trial at the slowed frames)

    @property
    def literal_peak_px(self) -> float:
        return self.literal.frame_px

    @property
    def peak_px(self) -> float:
        return self.played.frame_px


NOT_MEASURED = Moves(math.nan, math.nan)
LITERAL = Stretch(1.0, NOT_MEASURED, NOT_MEASURED)     # an ungoverned run


def trial_times(duration_s: float, phase_s: float = 0.0, hz: float = TRIAL_HZ) -> list[float]:
    """The motion's own times the trial samples: 0, its end, and every point of the
    1/hz s grid of playback time between, for a motion starting at phase_s (so a 60 fps
    playback of an unslowed motion lands exactly on them)."""
    first = math.ceil(phase_s * hz - 1e-9)
    last = math.floor((phase_s + duration_s) * hz + 1e-9)
    inner = (k / hz - phase_s for k in range(first, last + 1))
    return [0.0] + [tau for tau in inner if 0.0 < tau < duration_s] + [duration_s]


def _largest_moves(joints: np.ndarray, apart: int) -> np.ndarray:
    """The largest move of any joint between each sample and the one `apart` after it
    (joints: samples x joints x 2)."""
    step = joints[apart:] - joints[:-apart]
    return np.sqrt((step * step).sum(axis=2).max(axis=1))


def _largest(values: np.ndarray) -> float:
    """The largest value, 0.0 if none, NaN passed over (as max(0.0, a, b, ...) would)."""
    return float(np.fmax.reduce(values, initial=0.0))


def trial(run: ControllerRun, phase_s: float = 0.0, keep: bool = False,
          hz: float = TRIAL_HZ) -> Generator[None, None, Moves]:
    """The planned motion sampled at hz on its own clock (two samples a frame of 2/hz s):
    its Moves (a generator: yields after each pose, returns the Moves).
    keep: remember the poses in run.posed, for the playback to find. The samples are kept
    in run.sampled either way (the last trial's)."""
    if not run.planned:
        yield from run.planning_steps()
    floor_s = 1.0 / hz                 # a sliver at either end counts as a full sample
    taus = trial_times(run.duration_s, phase_s, hz)
    joints = np.empty((len(taus), len(JOINT_NAMES), 2))
    for k, tau in enumerate(taus):
        pose, draft = run.pose_at_tau(tau)
        if keep:
            run.posed[tau] = (pose, draft, run.state)
        joints[k] = pose.joints
        yield
    run.state = 0
    run.sampled = (np.asarray(taus, dtype=float), joints)
    # The moves measured once over all the samples, not pose by pose (tcost22: the trial is
    # most of the synthesis): a frame's move spans one sample or two, the speed is one
    # sample's move over its time (a sliver at either end as a full sample); the same
    # float operations as one pose at a time, so the same figures to the last bit.
    one = _largest_moves(joints, 1)
    gaps = np.maximum(np.diff(np.asarray(taus)), floor_s)
    speed_px = _largest(one * 2.0 * floor_s / gaps)
    frame_px = _largest(one)
    if len(taus) > 2:
        frame_px = max(frame_px, _largest(_largest_moves(joints, 2)))
    return Moves(frame_px, speed_px)


def stretch_cap(drawn_s: float) -> float:
    """The most a motion drawn in drawn_s may be slowed: MAX_STRETCH, or as much as takes
    it to MAX_SLOWED_S. Every move a body can do fits in that, so the cap does not let the
    joint-speed limit break for a doodle a hand draws; it bounds a plan no slowing brings
    within it, and the fragments of a scribble, drawn faster than any hand draws a doodle
    (FASTEST_DRAWN_S; the fastest motions of the corpus's fast hands and of the real
    finger strokes need at most x7.6), stay within 8x their drawn time."""
    if drawn_s < FASTEST_DRAWN_S:
        return MAX_STRETCH
    return max(MAX_STRETCH, MAX_SLOWED_S / drawn_s)


def first_guess(literal: Moves, cap: float = MAX_STRETCH) -> float:
    """The factor that would bring the drawn motion within the limit (1.0: it is), at
    most `cap` (stretch_cap)."""
    need = literal.need
    return 1.0 if not need > 1.0 else min(need, cap)


def settled(literal: Moves, factor: float, slowed: Moves, cap: float = MAX_STRETCH) -> Stretch:
    """The factor, corrected by a trial of the motion slowed by `factor` on its own frames
    (a move shorter than a frame does not shrink exactly as 1 / factor), at most `cap`."""
    final = min(max(1.0, factor * slowed.need), cap)
    return Stretch(final, literal, slowed.slowed(final / factor))
