"""How much of a motion's preparation (its planning, fsm.py, and the speed governor's
trial, governor.py) the app does in one frame, so that no frame spends more than ~4 ms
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
TRIALS_GUESS = 4.0        # ... and its trials this many passes: a motion that leaves the
                          # ground is slowed and tried two or three times (over tuning and
                          # the bundled sessions the airborne kinds took 2.7-4.3 passes, the
                          # median of each kind; at 2.5 the guess ran out early, the rate
                          # fell, and a back flip after a short walk was not ready in time)
POSES_MAX = 32            # never more than this many poses in one frame (~4 ms): a 1.36 s
                          # back flip (633 poses, its take-off's wind-up included) is then
                          # ready within the 0.38 s walk before it (flips.yaml); at 24 it
                          # could not be (576 at most), and the clock waited 2-8 frames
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
