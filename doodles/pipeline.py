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
from doodles.motion.doodle import stroke_arrays
from doodles.motion.parse import ParseState, parse_motions
from doodles.motion.types import Motion
from doodles.sketch.analyzer import Analyzer, analyze_stroke
from doodles.sketch.clock import session_strokes
from doodles.sketch.grammar import Next
from doodles.sketch.types import Gesture, Token
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Analysis:
    tokens: tuple[tuple[Token, ...], ...]     # per stroke
    gestures: tuple[Gesture, ...]             # all strokes, in order (Gesture.stroke says which)
    motions: tuple[Motion, ...]
    # per motion: the pen time (its stroke's own clock, s) at which the live analyser handed
    # it to the character (issue 14), when asked for (analyze(..., live=True))
    committed_at: tuple[float | None, ...] = ()

    def to_json(self) -> dict:
        motions = [m.to_json() for m in self.motions]
        for m, t in zip(motions, self.committed_at):
            m["committed_at"] = None if t is None else round(t, 4)
        return {"tokens": "".join(t.kind for stroke in self.tokens for t in stroke),
                "gestures": [g.to_json() for g in self.gestures],
                "motions": motions}


class StrokeReader:
    """One stroke read live, point by point, as the app reads it: gestures from the
    incremental analyser as soon as they are certain, parsed into motions at once with the
    batch pipeline's hold-back rules (parse_motions with done=False), told what the next
    gesture can still be (the rules analyser's next_gestures) so a step need not wait for a
    moonwalk's line that can no longer come."""

    def __init__(self, index: int, state: ParseState, config: Config) -> None:
        self.index = index
        self.state = state
        state.new_stroke()
        self.analyzer = Analyzer(config.sketch)
        self.points: list[tuple[float, float, float]] = []
        self.gestures: list[Gesture] = []
        self.motions: list[Motion] = []
        self._pending: list[Gesture] = []
        self._next: Next | None = None

    def add(self, x: float, y: float, t: float) -> tuple[list[Gesture], list[Motion]]:
        if self.points and t < self.points[-1][2]:
            t = self.points[-1][2]  # a clock never runs backwards inside a stroke
        self.points.append((x, y, t))
        new = self.analyzer.add(x, y, t)
        # what the next gesture can still be (the rules analyser says; None: anything):
        # when it narrows, a motion waiting for a longer pattern may be certain now
        ahead = getattr(self.analyzer, "next_gestures", None)
        narrowed, self._next = ahead != self._next, ahead
        return self._take(new, done=False, again=narrowed)

    def finish(self) -> tuple[list[Gesture], list[Motion]]:
        self._next = None
        return self._take(self.analyzer.finish(), done=True)

    def _take(self, new: list[Gesture], done: bool,
              again: bool = False) -> tuple[list[Gesture], list[Motion]]:
        if not new and not ((done or again) and self._pending):
            return [], []
        mine = [dataclasses.replace(g, stroke=self.index) for g in new]
        self.gestures += mine
        self._pending += mine
        arr = np.asarray(self.points, dtype=float).reshape(-1, 3)
        motions, used = parse_motions(
            self._pending, arr[:, 0], arr[:, 1], arr[:, 2], self.state, done=done,
            ahead=self._next,
        )
        self._pending = self._pending[used:]
        self.motions += motions
        return mine, motions


def commit_times(strokes: Sequence[Sequence[Sequence[float]]], scene: Scene,
                 config: Config, gestures: dict[tuple[int, int, int], float] | None = None
                 ) -> list[tuple[Motion, float]]:
    """Each motion the live reading gives, with the pen time it was handed over at (the
    time of the point that made it certain; pen-up's for those certain only then).

    gestures: if given, filled with the pen time at which the analyser handed over each
    gesture, by (stroke, start, end) (bench/latency.py: how much of a motion's delay is
    the analyser's and how much the motion parser's)."""
    state = ParseState(scene, config.motion, clock=config.sketch)
    out: list[tuple[Motion, float]] = []
    seen = {} if gestures is None else gestures
    for n, stroke in enumerate(session_strokes(strokes, config.sketch)):
        reader = StrokeReader(n, state, config)
        t = 0.0
        for x, y, t in stroke:
            found, made = reader.add(x, y, t)
            seen.update(((g.stroke, g.start, g.end), t) for g in found)
            out += [(m, t) for m in made]
        found, made = reader.finish()
        seen.update(((g.stroke, g.start, g.end), t) for g in found)
        out += [(m, t) for m in made]
    return out


def analyze(strokes: Sequence[Sequence[Sequence[float]]], scene: Scene,
            config: Config | None = None, live: bool = False) -> Analysis:
    """Analyse each stroke (points [x, y, t], screen px, y down) and parse the motions.

    live: also read the strokes point by point, as the app does, and say when each motion
    was handed to the character (Analysis.committed_at; None where the live reading made
    a different motion, which the property tests rule out)."""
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
        state.new_stroke()
        made, _ = parse_motions(mine, xs, ys, ts, state, done=True)
        motions += made
    committed: list[float | None] = []
    if live:
        timed = commit_times(strokes, scene, config)
        committed = [timed[k][1] if k < len(timed) and timed[k][0] == m else None
                     for k, m in enumerate(motions)]
    return Analysis(tuple(tokens), tuple(gestures), tuple(motions), tuple(committed))
