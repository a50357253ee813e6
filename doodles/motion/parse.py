"""Motion parsing (thesis 4.3.1, Table 4.2; SPEC section 5): gestures to motions.

Controllers are registered in order with @controller(name, pattern); each names the
gesture sequence it reads and decides which motion (if any) it makes of it. The parser
takes the longest sequence that some controller accepts, then the earliest registered,
and, like the gesture grammar, commits only what is certain: a step-sized arc waits to
see whether it starts an arc-line-arc moonwalk.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import MotionParams, SketchParams, default_config
from doodles.motion.types import Motion
from doodles.sketch.clock import DRAWING_RANGE_PX, clocked
from doodles.sketch.types import Gesture
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Doodle:
    """The literal content of one gesture (thesis A.1): ends, apex and times, screen px."""

    gesture: Gesture
    x0: float
    x1: float
    apex_x: float
    apex_y: float
    t0: float
    t1: float


@dataclass
class ParseState:
    scene: Scene
    params: MotionParams
    feet_apart: bool = False        # after a step the feet are apart: an arc is a leap
    clock: SketchParams | None = None   # the pen clock's settings (None: config.yaml's)

    def step_sized(self, doodles: Sequence[Doodle]) -> bool:
        """Thesis 4.3.1: apex below jump_threshold and span below max_step_length."""
        d0, d1 = doodles[0], doodles[-1]
        span = abs(d1.x1 - d0.x0)
        top = highest(doodles, self.scene)
        height = self.scene.ground_at(top.apex_x) - top.apex_y
        return height < self.scene.jump_threshold and span < self.scene.max_step_length


def highest(doodles: Sequence[Doodle], scene: Scene) -> Doodle:
    """The doodle whose apex is highest above the ground under it (jump_threshold is a
    height above the local ground, SPEC 5 and issue 8)."""
    return max(doodles, key=lambda d: scene.ground_at(d.apex_x) - d.apex_y)


Decide = Callable[[Sequence[Doodle], ParseState], "str | None"]


@dataclass(frozen=True)
class Controller:
    name: str
    pattern: tuple[str, ...]
    decide: Decide                  # the motion kind, or None if this controller declines
    prefix_ok: Callable[[Sequence[Doodle], ParseState], bool]


CONTROLLERS: list[Controller] = []


def controller(name: str, pattern: Sequence[str],
               prefix_ok: Callable[[Sequence[Doodle], ParseState], bool] | None = None
               ) -> Callable[[Decide], Decide]:
    """Register a controller for a gesture sequence; order of registration is priority."""
    def register(decide: Decide) -> Decide:
        if any(c.name == name for c in CONTROLLERS):
            raise ValueError(f"controller {name!r} is registered twice")
        CONTROLLERS.append(Controller(name, tuple(pattern), decide,
                                      prefix_ok or (lambda doodles, state: True)))
        return decide
    return register


def doodle_of(g: Gesture, xs: np.ndarray, ys: np.ndarray, ts: np.ndarray,
              apex_band: float, scene: Scene) -> Doodle:
    """Ends, apex and times of a gesture, from the raw points.

    The apex is the point highest above the ground under it (on flat ground simply the
    highest; on a hill, not the uphill end); its x is the middle of the points within
    apex_band of the doodle's height from the top, so tremor on a flat top does not throw
    it from one end of the top to the other.
    """
    a, b = g.start, g.end
    seg_x, seg_y = xs[a:b + 1], ys[a:b + 1]
    drawn = (np.abs(seg_x) <= DRAWING_RANGE_PX) & (np.abs(seg_y) <= DRAWING_RANGE_PX)
    if not drawn.all():          # points the analyser ignored (clock.py) make no apex
        seg_x, seg_y = seg_x[drawn], seg_y[drawn]
    lift = np.array([scene.ground_at(float(x)) for x in seg_x]) - seg_y
    top = int(np.argmax(lift))
    height = max(float(lift[top] - lift.min()), 0.0)
    near = seg_x[lift >= lift[top] - max(1.0, apex_band * height)]
    return Doodle(g, float(xs[a]), float(xs[b]), float(near.mean()), float(seg_y[top]),
                  float(ts[a]), float(ts[b]))


def parse_motions(gestures: Sequence[Gesture], xs: np.ndarray, ys: np.ndarray,
                  ts: np.ndarray, state: ParseState, done: bool = True
                  ) -> tuple[list[Motion], int]:
    """Motions certain from gestures[0:], and how many gestures they used.

    The times go through the pen's clock (doodles/sketch/clock.py) whoever calls: a motion
    lasts as long as its doodle took to draw, but never an hour for an hour's rest."""
    if gestures:
        ts = np.asarray(clocked(ts, state.clock or default_config().sketch))
    doodles = [doodle_of(g, xs, ys, ts, state.params.apex_band, state.scene) for g in gestures]
    out: list[Motion] = []
    pos = 0
    while pos < len(doodles):
        rest = doodles[pos:]
        if not done and any(_could_grow(c, rest, state) for c in CONTROLLERS):
            break
        best: tuple[Controller, str] | None = None
        for c in CONTROLLERS:
            n = len(c.pattern)
            if n > len(rest) or tuple(d.gesture.kind for d in rest[:n]) != c.pattern:
                continue
            kind = c.decide(rest[:n], state)
            if kind is not None and (best is None or n > len(best[0].pattern)):
                best = (c, kind)
        if best is None:
            pos += 1
            continue
        n = len(best[0].pattern)
        motion = make_motion(best[1], rest[:n], state.scene)
        state.feet_apart = motion.kind in state.params.feet_apart_after
        out.append(motion)
        pos += n
    return out, pos


def _could_grow(c: Controller, rest: Sequence[Doodle], state: ParseState) -> bool:
    n = len(rest)
    if n >= len(c.pattern):
        return False
    kinds = tuple(d.gesture.kind for d in rest)
    return kinds == c.pattern[:n] and c.prefix_ok(rest, state)


def make_motion(kind: str, doodles: Sequence[Doodle], scene: Scene) -> Motion:
    first, last = doodles[0], doodles[-1]
    top = highest(doodles, scene)
    apex_x, apex_y = top.apex_x, top.apex_y
    lo, hi = sorted((first.x0, last.x1))
    if not lo <= apex_x <= hi:
        apex_x = (first.x0 + last.x1) / 2          # thesis A.1: repositioned half-way
    loops = sum(d.gesture.loops for d in doodles) if kind.endswith("flip") else 0
    travel = "left" if last.x1 < first.x0 else "right"
    if len(doodles) == 1:
        travel = first.gesture.direction
    return Motion(kind=kind, loops=loops, start_time=first.t0, end_time=last.t1,
                  start=(first.x0, scene.ground_at(first.x0)),
                  end=(last.x1, scene.ground_at(last.x1)), apex=(apex_x, apex_y),
                  direction=travel, gestures=tuple(d.gesture for d in doodles),
                  stroke=first.gesture.stroke)
