"""The character moving in 3D (thesis 5.2; SPEC section 7; issue 6, first pass).

The 2D synthesis runs unchanged on the unrolled doodle (doodles/world/map3d.py): every
motion's forward distance is its distance along its plane Q, its heights are world
heights. Each 2D pose (screen px, in the sagittal plane) is then placed in the world
(metres, y up) with the motion's heading:

    world = G_start + d * heading + h * up + side * left

G_start is the motion's start on the ground, d the joint's forward distance from it, h its
height; `side` is the lateral offset of the 3D character's extra links (SPEC section 6):
a hip offset HIP_HALF_WIDTH_RATIO * pelvis link either side of Q for the legs, a shoulder
offset SHOULDER_HALF_WIDTH_RATIO * chest link for the arms; the ankle offset links have
zero length (feet straight under the hips). The extra joints hip_l/r and shoulder_l/r are
output as well.

Heading (thesis 5.2.2, Figure 5.7b): a motion's heading is the direction from its start to
its end on the ground, so its feet land on the gesture's end (no drift). The heading turns
from the previous motion's over the first TURN_FRACTION of a motion, pivoting about the
start point: the character turns on its heel. The turn lasts at least |turn| /
MAX_TURN_DEG_PER_S (25 degrees a frame at 60 fps), capped at the motion's duration.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from collections.abc import Sequence as SequenceABC
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.config import Config, default_config
from doodles.motion.simulate import Frame, _frame, rest_body, simulate_motions
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.motion.synth.runner import Run
from doodles.motion.types import Motion
from doodles.pipeline import analyze
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, UNROLL_GROUND_Y, UNROLL_START_X, Mapped, map_strokes
from doodles.world.scene import Scene

HIP_HALF_WIDTH_RATIO = 0.4
SHOULDER_HALF_WIDTH_RATIO = 0.5
TURN_FRACTION = 0.2
MAX_TURN_DEG_PER_S = 1500.0
_LEG_JOINTS = ("knee", "ankle", "heel", "toe")
_ARM_JOINTS = ("elbow", "hand")


@dataclass(frozen=True)
class Frame3D:
    t: float
    motion: str | None
    state: str | None
    heading_deg: float
    com: tuple[float, float, float]
    joints: dict[str, tuple[float, float, float]]
    planted: tuple[str, ...] = ()
    motion_index: int | None = None

    def to_json(self) -> dict:
        return {"t": round(self.t, 6), "motion": self.motion, "state": self.state,
                "heading_deg": round(self.heading_deg, 3),
                "com": [round(v, 5) for v in self.com],
                "joints": {k: [round(c, 5) for c in v] for k, v in self.joints.items()}}


@dataclass(frozen=True)
class Placement:
    """Where one motion happens in the world."""

    start: np.ndarray          # ground point of the motion's start (m)
    heading: float             # radians, atan2(z, x)
    previous: float            # heading it turns from
    scale: float               # world metres per unrolled metre (1 within one plane Q)
    t_begin: float
    turn_s: float
    end: np.ndarray | None = None   # ground point where its feet land (m)


@dataclass(frozen=True)
class Result3D:
    mapped: Mapped
    motions: tuple[Motion, ...]
    placements: tuple[Placement, ...]
    frames: list[Frame3D]


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def unrolled_scene(scene: Scene) -> Scene:
    """Flat ground for the unrolled doodle, with the character's thresholds."""
    return Scene(scene.width, scene.height, ((-1e6, UNROLL_GROUND_Y), (1e6, UNROLL_GROUND_Y)),
                 UNROLL_START_X, scene.jump_threshold, scene.max_step_length)


def place_motions(motions: Sequence[Motion], mapped: Mapped,
                  first_heading: float) -> list[Placement]:
    out: list[Placement] = []
    heading = first_heading
    t = 0.0
    for n, m in enumerate(motions):
        s = (m.start[0] - UNROLL_START_X) / PX_PER_M
        e = (m.end[0] - UNROLL_START_X) / PX_PER_M
        gs, ge = mapped.world_at(s), mapped.world_at(e)
        if m.gestures:               # Figure 5.7b: exactly the gesture's ends on the ground
            first_g, last_g = m.gestures[0], m.gestures[-1]
            hit_s = mapped.ground_of(first_g.stroke, first_g.start)
            hit_e = mapped.ground_of(last_g.stroke, last_g.end)
            gs = gs if hit_s is None else hit_s
            ge = ge if hit_e is None else hit_e
        span = ge - gs
        dist = float(math.hypot(span[0], span[2]))
        previous = heading
        if dist > 1e-4:
            heading = math.atan2(span[2], span[0])
        if n == 0:
            previous = heading           # starts facing its first motion
        scale = dist / abs(e - s) if dist > 1e-4 and abs(e - s) > 1e-6 else 1.0
        duration = max(m.duration_s, 1e-3)
        turn = abs(_wrap(heading - previous))
        turn_s = min(duration, max(TURN_FRACTION * duration,
                                   math.degrees(turn) / MAX_TURN_DEG_PER_S))
        out.append(Placement(gs, heading, previous, scale, t, turn_s, ge))
        t += duration
    return out


def heading_at(p: Placement, t: float) -> float:
    if p.turn_s <= 0:
        return p.heading
    f = min(max((t - p.t_begin) / p.turn_s, 0.0), 1.0)
    return p.previous + _wrap(p.heading - p.previous) * f


def place_frame(frame: Frame, motion_start_x: float, p: Placement, skeleton_lengths: dict,
                heading: float) -> Frame3D:
    fwd = np.array([math.cos(heading), 0.0, math.sin(heading)])
    left = np.array([fwd[2], 0.0, -fwd[0]])
    up = np.array([0.0, 1.0, 0.0])
    hip = HIP_HALF_WIDTH_RATIO * skeleton_lengths["pelvis"] / PX_PER_M
    shoulder = SHOULDER_HALF_WIDTH_RATIO * skeleton_lengths["chest"] / PX_PER_M

    def world(x: float, y: float, side: float = 0.0) -> tuple[float, float, float]:
        d = (x - motion_start_x) / PX_PER_M * p.scale
        h = (UNROLL_GROUND_Y - y) / PX_PER_M
        w = p.start + d * fwd + h * up + side * left
        return (float(w[0]), float(w[1]), float(w[2]))

    joints: dict[str, tuple[float, float, float]] = {}
    for name, (x, y) in frame.joints.items():
        side = 0.0
        kind, _, s = name.rpartition("_")
        if s in ("l", "r"):
            width = hip if kind in _LEG_JOINTS else shoulder if kind in _ARM_JOINTS else 0.0
            side = width if s == "l" else -width
        joints[name] = world(x, y, side)
    px, py = frame.joints["pelvis"]
    nx, ny = frame.joints["neck"]
    for s, sign in (("l", 1.0), ("r", -1.0)):
        joints[f"hip_{s}"] = world(px, py, sign * hip)
        joints[f"shoulder_{s}"] = world(nx, ny, sign * shoulder)
    return Frame3D(frame.t, frame.motion, frame.state, math.degrees(heading),
                   world(*frame.com), joints, frame.planted, frame.motion_index)


def simulate_3d(strokes, character: Character, scene: Scene, camera: Camera,
                fps: float = 60.0, config: Config | None = None,
                previous_heading: float | None = None, lazy: bool = False) -> Result3D:
    """Screen strokes -> 3D frames (metres, y up) seen through camera.

    previous_heading (radians): the heading the character already has (the app simulates
    one stroke at a time); its first motion then turns from it on its heel too.
    lazy: the frames are made when first read (LazyFrames, the same frames), so the app
    pays for them a frame at a time as the character plays, not all at pen-up."""
    config = config or default_config()
    mapped = map_strokes(strokes, camera, config)
    flat = unrolled_scene(scene)
    motions = analyze(mapped.strokes, flat, config).motions
    frames = None if lazy else simulate_motions(motions, character, flat, fps)
    if mapped.segments:
        first = math.atan2(mapped.segments[0].direction[2], mapped.segments[0].direction[0])
    else:
        right = camera.basis()[0]
        first = math.atan2(right[2], right[0])
    placements = place_motions(motions, mapped, first)
    if previous_heading is not None and placements:
        p0, m0 = placements[0], motions[0]
        turn = abs(_wrap(p0.heading - previous_heading))
        duration = max(m0.duration_s, 1e-3)
        turn_s = min(duration, max(TURN_FRACTION * duration,
                                   math.degrees(turn) / MAX_TURN_DEG_PER_S))
        placements[0] = Placement(p0.start, p0.heading, previous_heading, p0.scale,
                                  p0.t_begin, turn_s, p0.end)
    lengths = dict(zip(("pelvis", "chest"), (character.skeleton.length("pelvis"),
                                              character.skeleton.length("chest")), strict=True))
    origin = mapped.world_at(0.0)
    rest = Placement(origin, first, first, 1.0, 0.0, 0.0)

    def place(f: Frame) -> Frame3D:
        if f.motion_index is None:
            return place_frame(f, UNROLL_START_X, rest, lengths, first)
        p = placements[f.motion_index]
        return place_frame(f, motions[f.motion_index].start[0], p, lengths, heading_at(p, f.t))

    if frames is None:
        return Result3D(mapped, tuple(motions), tuple(placements),
                        LazyFrames(motions, character, flat, fps, place))  # type: ignore[arg-type]
    out = [place(f) for f in frames]
    return Result3D(mapped, tuple(motions), tuple(placements), out)


class LazyFrames(SequenceABC):
    """The frames of simulate_motions, placed in 3D, each made when first read (in order).

    The same loop as doodles.motion.simulate.simulate_motions, one frame at a time."""

    def __init__(self, motions, character: Character, flat: Scene, fps: float, place) -> None:
        self.motions, self.character, self.fps, self.place = list(motions), character, fps, place
        controllers = default_controllers()
        self.specs = [controller_for(m.kind, controllers) for m in self.motions]
        self.ground = lambda x: -flat.ground_at(x)
        stand = next(iter(controllers.values())).keyframes["stand"]
        x0 = self.motions[0].start[0] if self.motions else flat.start_x
        body = rest_body(character, self.ground, x0, stand)
        self.done: list[Frame3D] = []
        if not self.motions:
            self.count = 1
            self.done.append(place(_frame(0.0, body.pose, None, None, ("l", "r"), None)))
            return
        total = sum(max(m.duration_s, 1e-3) for m in self.motions)
        self.count = int(math.floor(total * fps + 1e-9)) + 1
        self.index = 0
        self.run = Run(self.motions[0], self.specs[0], character, self.ground, 0.0, body)

    def __len__(self) -> int:
        return self.count

    def _next(self) -> None:
        t = len(self.done) / self.fps
        while t > self.run.t_end and self.index + 1 < len(self.motions):
            body = self.run.finish()
            self.index += 1
            self.run = Run(self.motions[self.index], self.specs[self.index], self.character,
                           self.ground, self.run.t_end, body)
        pose, draft = self.run.pose_at(min(t, self.run.t_end))
        self.done.append(self.place(_frame(t, pose, self.motions[self.index].kind,
                                           self.run.state_name(), draft.sites, self.index)))

    def __getitem__(self, k):  # type: ignore[override]
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(self.count))]
        if k < 0:
            k += self.count
        if not 0 <= k < self.count:
            raise IndexError(k)
        while len(self.done) <= k:
            self._next()
        return self.done[k]


def simulate_session_3d(session, fps: float = 60.0) -> dict:
    """What `main.py simulate` prints for a `mode: 3d` session (world metres, y up)."""
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.world.build import scene_for
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character),
                                    f"characters/{session.character}.yaml")
    camera = Camera.from_json(session.camera, scene.width, scene.height)
    result = simulate_3d(session.strokes, character, scene, camera, fps)
    return {"fps": fps, "mode": "3d", "units": "m, y up", "camera": camera.to_json(),
            # start/end/apex: the unrolled doodle's px; ground_start/end: world metres
            "motions": [{**m.to_json(),
                         "ground_start": [round(float(v), 5) for v in p.start],
                         "ground_end": [round(float(v), 5) for v in p.end]}
                        for m, p in zip(result.motions, result.placements, strict=True)],
            "frames": [f.to_json() for f in result.frames]}


def foot_site(frame: Frame3D, side: str, character: Character) -> np.ndarray:
    """Where a foot stands on the ground, on the plane Q (its side offset taken off).

    The flat-ankle point, as the 2D synthesis places feet (doodles/motion/synth/ik.py):
    from the heel when the heel is the lower end, else from the toe. For checks and tests.
    """
    from doodles.motion.synth.ik import flat_offsets
    heel_dx, toe_dx, _ = flat_offsets(character.skeleton, side)
    heading = math.radians(frame.heading_deg)
    fwd = np.array([math.cos(heading), 0.0, math.sin(heading)])
    left = np.array([fwd[2], 0.0, -fwd[0]])
    hip = HIP_HALF_WIDTH_RATIO * character.skeleton.length("pelvis") / PX_PER_M
    shift = (hip if side == "l" else -hip) * left
    heel = np.asarray(frame.joints[f"heel_{side}"]) - shift
    toe = np.asarray(frame.joints[f"toe_{side}"]) - shift
    site = heel - heel_dx / PX_PER_M * fwd if heel[1] <= toe[1] else toe - toe_dx / PX_PER_M * fwd
    return np.array([site[0], 0.0, site[2]])
