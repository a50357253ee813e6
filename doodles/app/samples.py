"""The cheat sheet's examples: one clean doodle per move and the move it makes.

Each motion's controller file has its `sample:` (doodles/motion/cards.py): the parts of a
clean doodle and the moves they make. They are built here from parametric paths and
hand-made Motions (not through the analyser), so the pictures stay right while the
analyser is tuned. Local scene pixels (y down, ground at GROUND_Y); each sample is timed at
a steady pen speed, as a child would draw it. The cards come in the registry's order.

The controller files give their samples in pixels for the default character; a card shows
its doodle scaled to the child's character's legs (`card_scale`), since what the doodle
means follows the legs (jump_threshold and max_step_length, thesis 4.3.1): bobble's walk
card drawn at the default's size was two jumps, reach's cartwheel a back flip and a hop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from doodles.character import proportions
from doodles.character.model import Character
from doodles.io.character import load_character
from doodles.motion.cards import SamplePart, SampleSpec
from doodles.motion.simulate import Frame, simulate_motions
from doodles.motion.synth.registry import Registry, default_registry
from doodles.motion.types import Motion
from doodles.world.scene import flat_scene

GROUND_Y = 620.0
PEN_SPEED_PX_S = 380.0
SCENE = flat_scene(ground_y=GROUND_Y)


@dataclass(frozen=True)
class Sample:
    move: str
    parts: tuple[tuple[str, np.ndarray], ...]  # (gesture kind, points x, y, t)
    motions: tuple[Motion, ...]

    @property
    def duration_s(self) -> float:
        return float(self.parts[-1][1][-1, 2])


def arc(x0: float, x1: float, height: float, apex: float = 0.5, n: int = 40) -> np.ndarray:
    """Up a quarter sine to the apex `apex` of the way along, down another: a child's
    skewed arc. (The x warp u^p it replaced kept the first half of a stomp's arc under a
    third of its height, a ramp the analyser read as a line and a spike.)"""
    u = (1 - np.cos(np.linspace(0, math.pi, n))) / 2
    rise = np.sin(0.5 * math.pi * np.minimum(u / apex, 1.0))
    fall = np.sin(0.5 * math.pi * np.minimum((1.0 - u) / (1.0 - apex), 1.0))
    return np.stack([x0 + (x1 - x0) * u, GROUND_Y - height * np.where(u <= apex, rise, fall)], 1)


def line(x0: float, x1: float, n: int = 20) -> np.ndarray:
    return np.stack([np.linspace(x0, x1, n), np.full(n, GROUND_Y)], 1)


def poly(*corners: tuple[float, float], n: int = 12) -> np.ndarray:
    pts = [np.linspace(a, b, n, endpoint=False) for a, b in zip(corners, corners[1:])]
    return np.vstack([*pts, np.array([corners[-1]])])


def up_loop(x0: float, width: float, radius: float, n: int = 90) -> np.ndarray:
    """A cursive l: up, curl back over the top, down across the up-stroke."""
    th = np.linspace(0, 2 * math.pi, n)
    return np.stack(
        [
            x0 + width * th / (2 * math.pi) + radius * np.sin(th),
            GROUND_Y - radius * 1.3 * (1 - np.cos(th)),
        ],
        1,
    )


def down_loop(x0: float, width: float, radius: float, n: int = 120) -> np.ndarray:
    """A wheel rolling forward: up, over, down, back under and up, over, down."""
    th = np.linspace(0, 3 * math.pi, n)
    xs = x0 + radius - radius * np.cos(th) + width * th / (3 * math.pi)
    ys = GROUND_Y - radius * 0.8 - radius * np.sin(th)
    wheel = np.stack([xs, ys], 1)
    return np.vstack([[x0 - radius * 0.3, GROUND_Y], wheel, [xs[-1] + radius * 0.3, GROUND_Y]])


def timed(
    paths: list[tuple[str, np.ndarray]], pauses: dict[int, float] | None = None
) -> tuple[tuple[str, np.ndarray], ...]:
    """Add times: a steady pen, with optional pauses before some parts."""
    out, t = [], 0.0
    for i, (kind, xy) in enumerate(paths):
        t += (pauses or {}).get(i, 0.0)
        steps = np.hypot(*np.diff(xy, axis=0).T)
        ts = t + np.concatenate(([0.0], np.cumsum(steps))) / PEN_SPEED_PX_S
        out.append((kind, np.column_stack([xy, ts])))
        t = float(ts[-1])
    return tuple(out)


def motion_of(kind: str, parts: tuple, first: int, last: int, loops: int = 0) -> Motion:
    pts = np.vstack([parts[i][1] for i in range(first, last + 1)])
    top = int(np.argmin(pts[:, 1]))
    x0, x1 = float(pts[0, 0]), float(pts[-1, 0])
    return Motion(
        kind,
        loops,
        float(pts[0, 2]),
        float(pts[-1, 2]),
        (x0, GROUND_Y),
        (x1, GROUND_Y),
        (float(pts[top, 0]), float(pts[top, 1])),
        "right" if x1 >= x0 else "left",
        parts=tuple((parts[i][0], float(parts[i][1][0, 0]), float(parts[i][1][-1, 0]))
                    for i in range(first, last + 1)),
    )


SHAPE_OF = {   # gesture kind: its path from a sample part's numbers (doodles/motion/cards.py)
    "arc": lambda p: arc(p["from"], p["to"], p["height"], p.get("apex", 0.5), p.get("points", 40)),
    "line": lambda p: line(p["from"], p["to"], p.get("points", 20)),
    "hat": lambda p: poly(*p["corners"], n=p.get("points", 12)),
    "spike": lambda p: poly(*p["corners"], n=p.get("points", 12)),
    "up-loop": lambda p: up_loop(p["from"], p["width"], p["radius"], p.get("points", 90)),
    "down-loop": lambda p: down_loop(p["from"], p["width"], p["radius"], p.get("points", 120)),
}
LOOPED = ("up-loop", "down-loop")


def path_of(part: SamplePart) -> np.ndarray:
    return SHAPE_OF[part.gesture](part.shape)


def card_scale(character: Character) -> float:
    """How much bigger than the controller files' samples a card draws its doodle for this
    character: its leg over the default character's (the samples' numbers are for it)."""
    default_leg = proportions.leg_length(load_character("default")["links"])
    return character.skeleton.leg_length() / default_leg


def sample_of(move: str, spec: SampleSpec, registry: Registry, scale: float = 1.0) -> Sample:
    """A controller file's sample, drawn `scale` times its size (about its first point on
    the ground) and timed at the same pen speed; a flip spins once per loop drawn."""
    paths = [(p.gesture, path_of(p)) for p in spec.parts]
    x0 = float(paths[0][1][0, 0])
    paths = [(g, (xy - (x0, GROUND_Y)) * scale + (x0, GROUND_Y)) for g, xy in paths]
    pauses = {i: p.pause_s for i, p in enumerate(spec.parts) if p.pause_s}
    parts = timed(paths, pauses)
    motions = []
    for m in spec.moves:
        flips = m.motion in registry.tagged("flip")
        loops = sum(p.gesture in LOOPED for p in spec.parts[m.first:m.last + 1]) if flips else 0
        motions.append(motion_of(m.motion, parts, m.first, m.last, loops))
    return Sample(move, parts, tuple(motions))


def all_samples(registry: Registry | None = None, scale: float = 1.0) -> list[Sample]:
    """One card per motion with a sample, in the registry's order (SPEC section 5's table,
    then any new motions), `scale` times the size the controller files give."""
    registry = registry or default_registry()
    return [sample_of(spec.motion, spec.sample, registry, scale) for spec in registry.specs
            if spec.sample is not None]


def frames_of(sample: Sample, character: Character, fps: float) -> list[Frame]:
    return simulate_motions(list(sample.motions), character, SCENE, fps)
