"""The cheat sheet's examples: one clean doodle per move and the move it makes.

Built from parametric paths and hand-made Motions (not through the analyser), so the
pictures stay right while the analyser is tuned. Local scene pixels (y down, ground at
GROUND_Y); each sample is timed at a steady pen speed, as a child would draw it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.motion.simulate import Frame, simulate_motions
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
    power = math.log(apex) / math.log(0.5)
    u = (1 - np.cos(np.linspace(0, math.pi, n))) / 2
    return np.stack([x0 + (x1 - x0) * u**power, GROUND_Y - height * np.sin(math.pi * u)], 1)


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
    )


def _sample(move: str, paths: list, groups: list[tuple], pauses=None) -> Sample:
    parts = timed(paths, pauses)
    motions = tuple(motion_of(kind, parts, a, b, *rest) for kind, a, b, *rest in groups)
    return Sample(move, parts, motions)


def all_samples() -> list[Sample]:
    """The thirteen moves of SPEC section 5, in the cheat sheet's order."""
    return [
        _sample(
            "walk",
            [("arc", arc(200, 290, 30)), ("arc", arc(290, 380, 30))],
            [("walk", 0, 0), ("walk", 1, 1)],
        ),
        _sample(
            "tiptoe",
            [("arc", arc(200, 270, 32, 0.2)), ("arc", arc(270, 340, 32, 0.2))],
            [("tiptoe", 0, 0), ("tiptoe", 1, 1)],
        ),
        _sample(
            "stomp",
            [("arc", arc(200, 280, 40, 0.8)), ("arc", arc(280, 360, 40, 0.8))],
            [("stomp", 0, 0), ("stomp", 1, 1)],
        ),
        _sample("jump", [("arc", arc(200, 400, 160))], [("jump", 0, 0)]),
        _sample(
            "leap",
            [("arc", arc(200, 280, 30)), ("arc", arc(280, 480, 150))],
            [("walk", 0, 0), ("leap", 1, 1)],
        ),
        _sample(
            "moonwalk",
            [("arc", arc(420, 360, 22)), ("line", line(360, 390, 8)), ("arc", arc(390, 330, 22))],
            [("moonwalk", 0, 2)],
        ),
        _sample(
            "hop", [("hat", poly((200, 620), (215, 520), (320, 520), (335, 620)))], [("hop", 0, 0)]
        ),
        _sample(
            "shuffle",
            [("line", line(200, 260)), ("line", line(260, 320))],
            [("shuffle", 0, 0), ("shuffle", 1, 1)],
            pauses={1: 0.25},
        ),
        _sample("slide", [("line", line(200, 460, 40))], [("slide", 0, 0)]),
        _sample("front-flip", [("down-loop", down_loop(200, 200, 75))], [("front-flip", 0, 0, 1)]),
        _sample("back-flip", [("up-loop", up_loop(220, 200, 80))], [("back-flip", 0, 0, 1)]),
        _sample(
            "jump-stomp",
            [("spike", poly((200, 620), (280, 450), (360, 620)))],
            [("jump-stomp", 0, 0)],
        ),
        _sample(
            "stiff-walk",
            [
                ("spike", poly((200, 620), (240, 590), (280, 620))),
                ("spike", poly((280, 620), (320, 590), (360, 620))),
            ],
            [("stiff-walk", 0, 0), ("stiff-walk", 1, 1)],
        ),
    ]


def frames_of(sample: Sample, character: Character, fps: float) -> list[Frame]:
    return simulate_motions(list(sample.motions), character, SCENE, fps)
