"""Where each motion happens on the 3D ground, and a 2D pose placed there (thesis 5.2).

No pygame, no synthesis: plain geometry on the unrolled doodle of doodles/world/map3d.py.

A motion is performed by the 2D synthesis in the unrolled plane (screen px, y down). Its
placement maps it onto the ground (metres, y up):

    world = start + d * forward(heading) + h * up + side * left(heading)

`start` is where the character stands when the motion begins: the previous motion's
landing point, or the stroke's first ground point; `end` is where the motion's last
gesture end ray meets the ground. d = (x - x_from) / PX_PER_M is the distance along the
unrolled axis from x_from = end_x - |end - start| * PX_PER_M, h the height. Within one
stroke the planes Q are laid end to end, so x_from is the motion's own start; when the
character stands somewhere else (a stroke continued from where it stands, points between
two gestures that belong to neither) the body is moved to x_from first (perform3d), as a 2D
motion starts from wherever the feet are. Nothing is ever scaled: the body keeps its shape.
`side` is the 3D character's extra zero-length links (SPEC section 6): the legs a hip
offset HIP_HALF_WIDTH_RATIO x pelvis link either side of Q, the arms a shoulder offset
SHOULDER_HALF_WIDTH_RATIO x chest link; the ankle offsets have no length (feet straight
under the hips).

Foot placement (thesis 5.2.1, Figure 5.7b): the heading is the direction from `start` to
`end`, so each motion's feet land on its gesture's end and never drift off it, however
sharp the turns before.

Direction smoothing (thesis 5.2.2): a motion turns from the heading the character has when
it begins to its own, pivoting about `start`: it turns on its heel. Unpaced (Turn.over) it
turns at an even rate over the first TURN_FRACTION of its real duration, a big turn over at
least |turn| / MAX_TURN_DEG_PER_S (20 degrees a frame at 60 fps), so the heading never
snaps. A fixed rate cannot keep the body within 2D's joint-speed limit, 40 px a 60 fps
frame (0.357 of the default's leg, JOINT_BAR_LEG; issue 16, the eighth outside review's
N5): at 25 degrees a frame a slide turning round on the spot swung its hand 0.40 leg a
frame, at 20 it was 0.3575, at 18 the travel's turn ran into its take-off's arm swing
(0.39). So the turn is paced by the body (Turn.paced): a joint r from the pivot's
vertical axis is swept r * dtheta by the turn on top of its own move in the plane Q, so
each 1/120 s step turns at most (bar - own move) / r for the joint that binds, and never
faster than the even rate above: where the limbs move slowly (a crouch) or stay near the
pivot it turns as before; where they reach far or swing (a take-off's arms, a slide
carried away from its heel) it waits. Should even that not finish within TURN_MAX_SHARE
of the motion (the limbs never slow down), the allowance is scaled up, never past the
even rate, to finish there: the feet land on their heading as before.
A motion drawn too fast for its turn (a quick zig-zag) is slowed down until the turn takes
at most TURN_MAX_SHARE of it (turn_time_s), so the turn is always done before the feet
land; at the even rate, and, for a pose that reaches far from the pivot as it starts, at
the rate whose sweep takes at most SWEEP_SHARE of the bar, so that the pacing has time to
wait for the limbs (without it a shuffle turned at the capped rate throughout, 0.37 leg a
frame: heldout/253_odd-scribble_1).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.world.map3d import PX_PER_M, UNROLL_GROUND_Y, UNROLL_START_X, Mapped

HIP_HALF_WIDTH_RATIO = 0.4
SHOULDER_HALF_WIDTH_RATIO = 0.5
TURN_FRACTION = 0.2
MAX_TURN_DEG_PER_S = 1200.0
TURN_MAX_SHARE = 0.5
JOINT_BAR_LEG = 40.0 / 112.0     # 2D's joint-speed limit, 40 px a 60 fps frame, per leg
PACE_STEP_S = 1.0 / 120.0        # Turn.paced's step: two to a 60 fps frame
PACE_MARGIN = 0.95               # the sweep plus the own move kept under this share of it
SWEEP_SHARE = 0.5                # turn_time_s: the sweep's share of the bar at most
PACE_FLOOR = 0.05                # a joint already at the bar still lets this share through
LEG_JOINTS = ("knee", "ankle", "heel", "toe")
ARM_JOINTS = ("elbow", "hand")


def wrap(angle: float) -> float:
    """An angle (radians) brought into [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


def forward_of(heading: float) -> np.ndarray:
    return np.array([math.cos(heading), 0.0, math.sin(heading)])


def left_of(heading: float) -> np.ndarray:
    """The character's left when it faces `heading` (y up, right-handed)."""
    return np.array([math.sin(heading), 0.0, -math.cos(heading)])


@dataclass(frozen=True)
class Placement:
    """Where one motion happens in the world (module doc)."""

    start: np.ndarray          # ground point where the motion begins (m)
    end: np.ndarray            # ground point where its feet land (m)
    heading: float             # radians, atan2(z, x) of end - start
    x_from: float              # unrolled x (px) of `start`


def place_motions(motions: Sequence, mapped: Mapped, heading: float,
                  start: Sequence[float] | None = None) -> list[Placement]:
    """Placements of a stroke's motions, one after the other.

    start: where the character stands (a stroke continuing from there: its first motion
    goes from there to its gesture's end); None: at the stroke's first ground point.
    heading: the heading to keep for a motion that goes nowhere (a jump on the spot)."""
    out: list[Placement] = []
    point = mapped.origin if start is None else np.array([start[0], 0.0, start[2]], float)
    for m in motions:
        end = mapped.world_at((m.end[0] - UNROLL_START_X) / PX_PER_M)
        if m.gestures:                           # exactly the end ray's ground point
            g = m.gestures[-1]
            hit = mapped.ground_of(g.stroke, g.end)
            end = end if hit is None else hit
        span = end - point
        dist = float(math.hypot(span[0], span[2]))
        if dist > 1e-4:
            heading = math.atan2(span[2], span[0])
        out.append(Placement(np.asarray(point, float), np.asarray(end, float), heading,
                             m.end[0] - dist * PX_PER_M))
        point = end
    return out


def turn_time_s(previous: float, heading: float, reach_px: float = 0.0,
                leg_px: float = 1.0) -> float:
    """The shortest time a motion may last that turns from `previous` to `heading`; with
    reach_px (how far its starting pose reaches from the pivot), long enough too that the
    sweep takes at most SWEEP_SHARE of the joint-speed bar, so Turn.paced has room to wait
    for the limbs (module doc)."""
    turn = abs(wrap(heading - previous))
    rate = math.radians(MAX_TURN_DEG_PER_S)
    if reach_px > 0.0:
        rate = min(rate, SWEEP_SHARE * JOINT_BAR_LEG * leg_px * 60.0 / reach_px)
    return turn / rate / TURN_MAX_SHARE


def reach_of(joints: np.ndarray, sides: np.ndarray, x_from: float) -> float:
    """How far a pose's joints (unrolled px, J x 2) reach from the pivot's vertical axis."""
    joints = np.asarray(joints, dtype=float)
    return float(np.hypot(joints[:, 0] - x_from, np.asarray(sides, float)).max())


@dataclass(frozen=True)
class Turn:
    """The heading over one motion: from `previous` at t_begin to `heading`, then held;
    evenly over turn_s, or (paced) as the share of the turn done at `times`."""

    t_begin: float
    previous: float
    heading: float
    turn_s: float
    times: tuple[float, ...] = ()
    shares: tuple[float, ...] = ()

    @classmethod
    def over(cls, t_begin: float, t_end: float, previous: float, heading: float) -> Turn:
        turn = abs(wrap(heading - previous))
        turn_s = max(TURN_FRACTION * max(t_end - t_begin, 1e-3),
                     math.degrees(turn) / MAX_TURN_DEG_PER_S)
        return cls(t_begin, previous, heading, turn_s)

    @classmethod
    def paced(cls, t_begin: float, t_end: float, previous: float, heading: float,
              joints: np.ndarray, sides: np.ndarray, x_from: float, leg_px: float,
              times: np.ndarray | None = None) -> Turn:
        """The turn paced by the body (module doc). joints: the motion's poses (unrolled
        px, n x J x 2) at `times` (increasing, from t_begin; default every PACE_STEP_S),
        to TURN_MAX_SHARE of it at least; sides: each joint's offset off the plane Q (px);
        x_from: the pivot's unrolled x. Each step between two samples has the bar's share
        of its own length: the governor's trial samples (run.sampled) do, a sliver at
        either end included."""
        even = cls.over(t_begin, t_end, previous, heading)
        turn = abs(wrap(heading - previous))
        joints = np.asarray(joints, dtype=float)
        if turn < 1e-9 or len(joints) < 2:
            return even
        h = PACE_STEP_S
        at = t_begin + h * np.arange(len(joints)) if times is None \
            else np.asarray(times, dtype=float)
        dt = np.maximum(np.diff(at), 1e-9)
        budget = PACE_MARGIN * JOINT_BAR_LEG * leg_px * dt * 60.0     # px each step
        reach = np.hypot(joints[:, :, 0] - x_from, np.asarray(sides, float)[None, :])
        reach = np.maximum(np.maximum(reach[:-1], reach[1:]), 1e-6)   # over each step
        own = np.linalg.norm(np.diff(joints, axis=0), axis=2)          # its move in Q
        left = np.maximum(budget[:, None] - own, PACE_FLOOR * budget[:, None])
        allow = np.min(left / reach, axis=1)                            # rad each step
        rate = turn / even.turn_s                                       # never faster
        cap = rate * dt
        share_s = TURN_MAX_SHARE * max(t_end - t_begin, 1e-3)
        window = max(1, int(np.searchsorted(at[1:] - t_begin, share_s - 1e-9) + 1))
        allow, cap = allow[:window], cap[:window]
        done = np.cumsum(np.minimum(allow, cap))
        if done[-1] < turn:                       # the limbs never slow: finish in time,
            lo, hi = 1.0, 1.0                     # the allowance stretched evenly where it
            while np.minimum(allow * hi, cap).sum() < turn and hi < 1e6:   # is largest,
                hi *= 2.0                                       # never past the cap
            for _ in range(40):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if np.minimum(allow * mid, cap).sum() < turn else (lo, mid)
            done = np.cumsum(np.minimum(allow * hi, cap))
        steps = at[1:window + 1]
        if done[-1] < turn:                       # the window is short of the cap's time:
            more = np.arange(1, int(math.ceil((turn - done[-1]) / (rate * h))) + 1)
            done = np.concatenate((done, done[-1] + rate * h * more))   # on at the cap
            steps = np.concatenate((steps, steps[-1] + h * more))
        k = int(np.searchsorted(done, turn))      # the step it is done in
        shares = np.concatenate(([0.0], np.minimum(done[:k + 1] / turn, 1.0)))
        shares[-1] = 1.0
        times_out = np.concatenate(([at[0]], steps[:k + 1]))
        return cls(t_begin, previous, heading, float(times_out[-1] - t_begin),
                   tuple(times_out.tolist()), tuple(shares.tolist()))

    def at(self, t: float) -> float:
        if self.times:
            f = float(np.interp(t, self.times, self.shares))
        else:
            f = min(max((t - self.t_begin) / self.turn_s, 0.0), 1.0) if self.turn_s > 0 \
                else 1.0
        return self.previous + wrap(self.heading - self.previous) * f


def joint_sides(hip_px: float, shoulder_px: float, names: Sequence[str]) -> np.ndarray:
    """Each joint's offset off the plane Q (px; left +), as place_joints places it."""
    out = []
    for name in names:
        kind, _, s = name.rpartition("_")
        width = hip_px if kind in LEG_JOINTS else shoulder_px if kind in ARM_JOINTS else 0.0
        out.append(width if s == "l" else -width if s == "r" else 0.0)
    return np.asarray(out, dtype=float)


def side_widths(pelvis_px: float, chest_px: float) -> tuple[float, float]:
    """(hip, shoulder) half widths in metres for links of these lengths (px)."""
    return (HIP_HALF_WIDTH_RATIO * pelvis_px / PX_PER_M,
            SHOULDER_HALF_WIDTH_RATIO * chest_px / PX_PER_M)


def place_joints(joints: Mapping[str, Sequence[float]], com: Sequence[float], p: Placement,
                 heading: float, widths: tuple[float, float]
                 ) -> tuple[dict[str, tuple[float, float, float]], tuple[float, float, float]]:
    """A 2D pose (unrolled screen px, y down) in the world: (joints incl. hip_l/r and
    shoulder_l/r, centre of mass), metres, y up."""
    fwd, left = forward_of(heading), left_of(heading)
    hip, shoulder = widths

    def world(x: float, y: float, side: float = 0.0) -> tuple[float, float, float]:
        d = (x - p.x_from) / PX_PER_M
        h = (UNROLL_GROUND_Y - y) / PX_PER_M
        return (float(p.start[0] + d * fwd[0] + side * left[0]), h,
                float(p.start[2] + d * fwd[2] + side * left[2]))

    out: dict[str, tuple[float, float, float]] = {}
    for name, (x, y) in joints.items():
        kind, _, s = name.rpartition("_")
        side = 0.0
        if s in ("l", "r"):
            width = hip if kind in LEG_JOINTS else shoulder if kind in ARM_JOINTS else 0.0
            side = width if s == "l" else -width
        out[name] = world(x, y, side)
    px, py = joints["pelvis"]
    nx, ny = joints["neck"]
    for s, sign in (("l", 1.0), ("r", -1.0)):
        out[f"hip_{s}"] = world(px, py, sign * hip)
        out[f"shoulder_{s}"] = world(nx, ny, sign * shoulder)
    return out, world(*com)
