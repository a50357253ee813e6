"""One call from strokes to tokens, gestures and motions (what `main.py analyze` prints).

Each stroke is analysed on its own (a child draws one stroke at a time); motion parsing
runs over the strokes in order, so the character's state (feet apart after a step) carries
from one stroke to the next.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import Config, default_config
from doodles.motion.parse import ParseState, parse_motions
from doodles.motion.types import Motion
from doodles.sketch.analyzer import analyze_stroke
from doodles.sketch.clock import session_strokes
from doodles.sketch.types import Gesture, Token
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Analysis:
    tokens: tuple[tuple[Token, ...], ...]     # per stroke
    gestures: tuple[Gesture, ...]             # all strokes, in order (Gesture.stroke says which)
    motions: tuple[Motion, ...]

    def to_json(self) -> dict:
        return {"tokens": "".join(t.kind for stroke in self.tokens for t in stroke),
                "gestures": [g.to_json() for g in self.gestures],
                "motions": [m.to_json() for m in self.motions]}


def analyze(strokes: Sequence[Sequence[Sequence[float]]], scene: Scene,
            config: Config | None = None) -> Analysis:
    """Analyse each stroke (points [x, y, t], screen px, y down) and parse the motions."""
    config = config or default_config()
    state = ParseState(scene, config.motion, clock=config.sketch)
    tokens, gestures, motions = [], [], []
    # one timeline, long rests bounded (a loaded session already is: this changes nothing)
    for n, stroke in enumerate(session_strokes(strokes, config.sketch)):
        found = analyze_stroke(stroke, config.sketch)
        tokens.append(found.tokens)
        mine = [dataclasses.replace(g, stroke=n) for g in found.gestures]
        gestures += mine
        xs, ys, ts = stroke_arrays(stroke)
        made, _ = parse_motions(mine, xs, ys, ts, state, done=True)
        motions += made
    return Analysis(tuple(tokens), tuple(gestures), tuple(motions))


def stroke_arrays(stroke: Sequence[Sequence[float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, y and non-decreasing t of a stroke as float arrays (odd clocks clamped)."""
    if len(stroke) == 0:
        empty = np.zeros(0)
        return empty, empty, empty
    arr = np.asarray(stroke, dtype=float).reshape(-1, 3)
    ts = arr[:, 2].copy()
    ts[~np.isfinite(ts)] = -np.inf
    ts = np.maximum.accumulate(ts)
    ts[~np.isfinite(ts)] = 0.0
    return arr[:, 0], arr[:, 1], ts
