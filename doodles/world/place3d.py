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
it begins to its own over the first TURN_FRACTION of its real duration, pivoting about
`start`: it turns on its heel. A big turn takes at least |turn| / MAX_TURN_DEG_PER_S
(20 degrees a frame at 60 fps), so the heading never snaps. The rate was 25 degrees a
frame: a slide turning round on the spot swung its hand 0.40 leg a frame (the eighth
outside review's N5), over 2D's joint-speed limit of 40 px a 60 fps frame (0.357 of the
default's leg); at 20 that hand moves 0.3575 (moves.yaml, tuned on the bundled sessions;
bench/landing3d.py prints it). A rate alone cannot do better: slower, the travel's turn
runs into its take-off's arm swing (18 degrees: 0.39). Left: a turn paced by its pose.
A motion drawn too fast for its turn (a quick zig-zag) is slowed down until the turn takes
at most TURN_MAX_SHARE of it (turn_time_s), so the turn is always done before the feet
land.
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


def turn_time_s(previous: float, heading: float) -> float:
    """The shortest time a motion may last that turns from `previous` to `heading`."""
    return math.degrees(abs(wrap(heading - previous))) / MAX_TURN_DEG_PER_S / TURN_MAX_SHARE


@dataclass(frozen=True)
class Turn:
    """The heading over one motion: from `previous` at t_begin to `heading`, then held."""

    t_begin: float
    previous: float
    heading: float
    turn_s: float

    @classmethod
    def over(cls, t_begin: float, t_end: float, previous: float, heading: float) -> Turn:
        turn = abs(wrap(heading - previous))
        turn_s = max(TURN_FRACTION * max(t_end - t_begin, 1e-3),
                     math.degrees(turn) / MAX_TURN_DEG_PER_S)
        return cls(t_begin, previous, heading, turn_s)

    def at(self, t: float) -> float:
        f = min(max((t - self.t_begin) / self.turn_s, 0.0), 1.0) if self.turn_s > 0 else 1.0
        return self.previous + wrap(self.heading - self.previous) * f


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
