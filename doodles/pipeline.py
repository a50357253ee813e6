"""One call from strokes to tokens, gestures and motions (what `main.py analyze` prints).

CONTRACT: analyze(strokes, scene, config=None) -> Analysis. Filled in with the analyser.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from doodles.config import Config, default_config
from doodles.motion.types import Motion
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
    raise NotImplementedError("the analyser is being written")
