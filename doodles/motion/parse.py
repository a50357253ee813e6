"""Motion parsing (thesis 4.3.1, Table 4.2; SPEC section 5): gestures to motions.

What each motion's doodles are is data: the `trigger:` of its controller file
(doodles/controllers/, doodles/motion/triggers.py). The parser takes the longest pattern
some trigger accepts, then the lowest priority, and, like the gesture grammar, commits only
what is certain: a step-sized arc waits to see whether it starts an arc-line-arc moonwalk.
The controllers come from the ParseState (default_registry() when it names none).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from doodles.config import MotionParams, SketchParams, default_config
from doodles.motion.doodle import Doodle, doodle_of, highest, step_sized
from doodles.motion.synth.registry import Registry, default_registry
from doodles.motion.types import Motion
from doodles.sketch.clock import clocked
from doodles.sketch.types import Gesture

if TYPE_CHECKING:    # the scene is passed in; world/ is a layer above (tests/test_layers.py)
    from doodles.world.scene import Scene

__all__ = ["Doodle", "ParseState", "doodle_of", "make_motion", "parse_motions"]


@dataclass
class ParseState:
    scene: Scene
    params: MotionParams
    # after a step the feet are apart: an arc is a leap. Every stroke starts with them
    # together (new_stroke): after each stroke's last move the character recovers to
    # standing (issue 16), so an arc drawn next is a jump, not a leap from feet together
    feet_apart: bool = False
    clock: SketchParams | None = None   # the pen clock's settings (None: config.yaml's)
    motions: Registry | None = None     # the controllers (None: default_registry())

    def new_stroke(self) -> None:
        """A stroke begins: the character stands, its feet together."""
        self.feet_apart = False

    def step_sized(self, doodles: Sequence[Doodle]) -> bool:
        """Thesis 4.3.1: apex below jump_threshold and span below max_step_length."""
        return step_sized(doodles, self.scene)

    def registry(self) -> Registry:
        if self.motions is None:
            self.motions = default_registry()
        return self.motions


def parse_motions(gestures: Sequence[Gesture], xs: np.ndarray, ys: np.ndarray,
                  ts: np.ndarray, state: ParseState, done: bool = True,
                  ahead: Collection[tuple[str, str | None]] | None = None,
                  on_clock: bool = False,
                  doodles_of: dict[tuple[int, int], Doodle] | None = None,
                  ) -> tuple[list[Motion], int]:
    """Motions certain from gestures[0:], and how many gestures they used.

    ahead (with done=False): what the gesture after these can still be, (kind, direction
    or None for either) pairs (the live analyser knows; None: anything); a longer pattern
    whose next doodle can be none of them cannot grow, so nothing waits for it.

    The times go through the pen's clock (doodles/sketch/clock.py) whoever calls: a motion
    lasts as long as its doodle took to draw, but never an hour for an hour's rest.
    on_clock: ts are that clock's already (the live reader keeps them so, point by point,
    rather than clocking the whole stroke again at every call).
    doodles_of: the doodles of gestures read before, by (start, end), kept by a caller
    whose points only ever grow (the live reader, which parses the same gestures again
    at every reading): a doodle is a function of its gesture's points alone."""
    if gestures and not on_clock:
        ts = np.asarray(clocked(np.asarray(ts, dtype=float).tolist(),
                                state.clock or default_config().sketch))
    doodles = [_doodle(g, xs, ys, ts, state, doodles_of) for g in gestures]
    registry = state.registry()
    out: list[Motion] = []
    pos = 0
    while pos < len(doodles):
        rest = doodles[pos:]
        if not done and registry.table.waits(rest, state, ahead):
            break
        chosen = registry.table.choose(rest, state)
        if chosen is None:
            pos += 1
            continue
        n = len(chosen.pattern)
        spec = registry.controllers[chosen.motion]
        motion = make_motion(chosen.motion, rest[:n], state.scene, counts_loops="flip" in spec.tags)
        state.feet_apart = "step" in spec.tags
        out.append(motion)
        pos += n
    return out, pos


def _doodle(g: Gesture, xs: np.ndarray, ys: np.ndarray, ts: np.ndarray, state: ParseState,
            known: dict[tuple[int, int], Doodle] | None) -> Doodle:
    """doodle_of, or the one read before for the same points (known)."""
    if known is None:
        return doodle_of(g, xs, ys, ts, state.params.apex_band, state.scene,
                         state.params.top_band_px)
    doodle = known.get((g.start, g.end))
    if doodle is None:
        doodle = known[(g.start, g.end)] = doodle_of(g, xs, ys, ts, state.params.apex_band,
                                                     state.scene, state.params.top_band_px)
    return doodle if doodle.gesture == g else dataclasses.replace(doodle, gesture=g)


def make_motion(kind: str, doodles: Sequence[Doodle], scene: Scene,
                counts_loops: bool = False) -> Motion:
    """The Motion of these doodles; a flip (counts_loops) spins once per drawn loop."""
    first, last = doodles[0], doodles[-1]
    top = highest(doodles, scene)
    apex_x, apex_y = top.apex_x, top.apex_y
    lo, hi = sorted((first.x0, last.x1))
    if not lo <= apex_x <= hi:
        apex_x = (first.x0 + last.x1) / 2          # thesis A.1: repositioned half-way
    loops = sum(d.gesture.loops for d in doodles) if counts_loops else 0
    looped = [d for d in doodles if d.gesture.loops] if counts_loops else []
    centre = None
    if looped:                       # the box of every loop doodle: where the body spins
        box = [(d.centre[0], d.centre[1]) for d in looped]
        centre = (sum(c[0] for c in box) / len(box), sum(c[1] for c in box) / len(box))
    travel = "left" if last.x1 < first.x0 else "right"
    if len(doodles) == 1:
        travel = first.gesture.direction
    return Motion(kind=kind, loops=loops, start_time=first.t0, end_time=last.t1,
                  start=(first.x0, scene.ground_at(first.x0)),
                  end=(last.x1, scene.ground_at(last.x1)), apex=(apex_x, apex_y),
                  direction=travel, gestures=tuple(d.gesture for d in doodles),
                  stroke=first.gesture.stroke,
                  parts=tuple((d.gesture.kind, d.x0, d.x1) for d in doodles), centre=centre,
                  top=top.top_x)
