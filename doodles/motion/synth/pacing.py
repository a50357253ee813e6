"""How much of a motion's preparation (its planning, fsm.py, and the speed governor's
trial, governor.py) the app does in one frame, so that no frame spends more than ~3 ms
on it: the 2D Performer (doodles/app/performer.py) and the 3D one
(doodles/world/perform3d.py) both pace it by these rules.

The next motion is prepared while the current one plays, spread to be done part-way
through the frames the current one has left; a motion that comes while the character
rests is prepared START_POSES a frame, the clock waiting until it is ready.
"""

from __future__ import annotations

import math

from doodles.motion.synth.governor import TRIAL_HZ

POSES_GUESS = 40          # a motion's planning takes about this many poses...
TRIALS_GUESS = 2.5        # ... and its trials this many passes (a slowed one is tried twice)
POSES_MAX = 24            # never more than this many poses in one frame (~3 ms)
AIM = 0.5                 # spread over this share of the current motion's frames left
START_POSES = 24          # a motion from rest: poses a frame while the clock waits


def work_estimate(drawn_s: float) -> float:
    """About how many poses planning and timing a motion drawn in drawn_s takes."""
    return POSES_GUESS + TRIALS_GUESS * TRIAL_HZ * drawn_s


def poses_this_frame(done: int, drawn_s: float, frames_left: float, minimum: int) -> int:
    """Poses to prepare this frame: the work left spread over AIM of the frames left,
    at least `minimum` and at most POSES_MAX (past the guess, a slowed one: at full rate)."""
    spread = max(1.0, AIM * frames_left)
    left = work_estimate(drawn_s) - done
    per_frame = math.ceil(left / spread) if left > 0 else POSES_MAX
    return min(POSES_MAX, max(minimum, per_frame))
