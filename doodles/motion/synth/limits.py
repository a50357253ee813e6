"""How fast a body part may move: the animator's answer to doodles drawn faster than life.

Issue 3: no joint moves more than 40 px between two frames at 60 fps (2400 px/s). A child
draws a whole jump in a third of a second; performed literally, the arm swing of the
keyframes (thesis 4.3.2) would whip the hands 100 px a frame. First the timing stays the
drawing's (thesis 4.3.2: the time taken to draw is the time taken to move) and what gives
is the amplitude. Three rules, each the way an animator shortens a move:

1. a keyframe is only approached as far as its state's time allows: each channel turns
   at most ROTATION_SHARE of the speed limit at its farthest joint (smaller wind-ups and
   arm swings when drawn fast; the pose ends where it got to and the next state goes on
   from there, so nothing pops);
2. the airborne states of a big or spinning jump borrow time from the ground states, down
   to MIN_GROUND_SHARE of the motion (the crouch and the landing stay visible, just quick);
3. the flip's spin is capped in speed (plans.py); the CoM's rise and fall stay parabolae,
   leaving and meeting the ground at FLIGHT_SHARE of the cap, and borrow time from the
   ground states (min_rise_time); the governor does the rest.

What a body still cannot do in the drawn time (a flip, a hop or a slide drawn faster
than any body moves) is then slowed down, that motion alone and by just enough: the
speed governor (governor.py, runner.py). The time given up is the least that keeps
every joint within the limit; a doodle a body can perform keeps its drawn time exactly.
A flip whose spin cannot fit its drawn time (rules 2 and 3), which the governor will slow
anyway, keeps its spinning states' keys whole, rule 1 not applied to them
(planning.spin_outruns_drawing): its tuck is not shrunk for a time it will not have.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from doodles.character.skeleton import (
    END,
    JOINT_NAMES,
    LINK_NAMES,
    PARENT,
    Skeleton,
    joint_positions,
)
from doodles.motion.synth.pose import keyed_absolute

MAX_SPEED_PX_S = 2400.0      # issue 3: 40 px per frame at 60 fps
FLIGHT_SHARE = 0.75          # of it, what the CoM's own rise and fall may use
ROTATION_SHARE = 0.4         # of it, what one channel's turning may use (several turn at once)
CATMULL_PEAK = 1.5           # a Catmull-Rom segment's peak speed over its mean (ease in, out)
SPIN_SHARE = 0.85           # of the cap, what a flip's tips may use turning and travelling
TUCK_MARGIN = 1.35           # the tips are this much farther out than in the full tuck
MIN_GROUND_SHARE = 0.3       # ground states keep at least this share of a jump's time
FOOT_CHANNELS = [LINK_NAMES.index(n) for n in ("heel_l", "heel_r", "toe_l", "toe_r")]
TIPS = tuple(JOINT_NAMES.index(n) for n in ("head", "hand_l", "hand_r", "toe_l", "toe_r"))


@cache
def _tips_below() -> tuple[tuple[int, ...], ...]:
    """Per link: the tip joints (head, hands, toes) whose chain runs through it."""
    below: list[list[int]] = [[] for _ in LINK_NAMES]
    for tip in TIPS:
        link = END.index(tip)
        while link >= 0:
            below[link].append(tip)
            link = PARENT[link]
    return tuple(tuple(b) for b in below)


def limit_key(skeleton: Skeleton, entry: np.ndarray, target: np.ndarray, duration_s: float,
              share: float = ROTATION_SHARE) -> np.ndarray:
    """The keyframe as far as it can be reached from `entry` in `duration_s` (rule 1).

    Each tip (head, hands, toes) may travel share x the speed cap (at the interpolation's
    peak); a channel goes the fraction of the way the slowest tip below it allows.
    """
    budget = MAX_SPEED_PX_S * share * max(duration_s, 0.0) / CATMULL_PEAK
    travel = _travel(skeleton, entry, target)
    factor = {tip: min(1.0, budget / travel[tip]) if travel[tip] > 1e-9 else 1.0 for tip in TIPS}
    scale = np.array([min((factor[t] for t in tips), default=1.0) for tips in _tips_below()])
    scale[FOOT_CHANNELS] = 1.0        # the feet's pitch: small, and where a foot lands
    return entry + (target - entry) * scale


def reach_time(skeleton: Skeleton, entry: np.ndarray, target: np.ndarray,
               share: float = ROTATION_SHARE) -> float:
    """The shortest time in which limit_key reaches `target` whole from `entry` (rule 1)."""
    travel = _travel(skeleton, entry, target)
    return max(float(travel[t]) for t in TIPS) * CATMULL_PEAK / (MAX_SPEED_PX_S * share)


def _travel(skeleton: Skeleton, entry: np.ndarray, target: np.ndarray) -> np.ndarray:
    """How far each joint goes, relative to the root, from one keyframe to the other."""
    a = joint_positions(skeleton, (0.0, 0.0), keyed_absolute(entry, 0.0))
    b = joint_positions(skeleton, (0.0, 0.0), keyed_absolute(target, 0.0))
    return np.hypot(*(b - a).T)


def body_radius(skeleton: Skeleton, joints: np.ndarray, com: np.ndarray) -> float:
    """How far the head, hands and toes reach from the CoM in a pose (the spin's radius)."""
    return float(max(np.hypot(*(joints[t] - com)) for t in TIPS))


def min_rise_time(height_px: float, travel_px: float = 0.0,
                  max_speed: float = MAX_SPEED_PX_S) -> float:
    """The shortest time to rise (or fall) height_px on a half-parabola while going
    travel_px along: the CoM is fastest where it leaves (or meets) the ground, 2 h / T up
    and travel / T along, and that speed is at most FLIGHT_SHARE of the cap, the rest left
    to the limbs moving about it (issue 16: 1.3 h / (FLIGHT_SHARE cap) let it leave and
    land at exactly the cap, a leap's trailing foot 46-52 px a frame)."""
    return math.hypot(2.0 * max(height_px, 0.0), travel_px) / (FLIGHT_SHARE * max_speed)


def min_spin_time(total_deg: float, radius_px: float, travel_px: float, spin_share: float,
                  max_speed: float = MAX_SPEED_PX_S) -> float:
    """The shortest flight in which the tips, radius_px out, turn total_deg at full rate
    during spin_share of it while the body also travels travel_px (rule 3):
    tip speed = turn rate x radius + travel speed <= SPIN_SHARE x the cap."""
    turn = math.radians(abs(total_deg)) * radius_px / max(spin_share, 1e-6)
    return (turn + abs(travel_px)) / (SPIN_SHARE * max_speed)
