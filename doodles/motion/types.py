"""What motion parsing produces: one Motion per move the character makes (thesis 4.3.1).

The motions there are (their names, tags and sounds) are the controller files'
(doodles/motion/synth/registry.py default_registry().kinds()), not a list written here.
"""

from __future__ import annotations

from dataclasses import dataclass

from doodles.sketch.types import Gesture


@dataclass(frozen=True)
class Motion:
    """One move, with the literal content of its doodle (SPEC section 5).

    start, end: where the feet are at the start and the end (screen px, y down, on the
    ground); apex: the doodle's highest point (screen px), repositioned half-way when it
    does not lie between start and end (thesis A.1). Times are the stroke's own (s).
    direction: "right" or "left": the way the character travels.
    parts: each doodle's gesture kind and where it starts and ends (x, screen px), in
    drawing order (a moonwalk travels by its lines: doodles/controllers/moonwalk.yaml).
    centre: where a flip's loops were drawn (screen px): the body spins there (issue 16).
    top: the x extent (screen px) of the highest doodle's drawn top, the points at its apex
    height (doodle.py doodle_of): a hat's bar, which the feet clear along its length
    (SPEC 5; the tuck behaviour); None when not known (a hand-made motion).
    """

    kind: str
    loops: int
    start_time: float
    end_time: float
    start: tuple[float, float]
    end: tuple[float, float]
    apex: tuple[float, float]
    direction: str
    gestures: tuple[Gesture, ...] = ()
    stroke: int = 0
    parts: tuple[tuple[str, float, float], ...] = ()
    centre: tuple[float, float] | None = None     # a flip's loops: the middle of their box
    top: tuple[float, float] | None = None        # the apex's drawn extent (x0 <= x1)

    def drawn_px(self, gesture: str) -> float | None:
        """The signed x travel of this motion's doodles of one gesture kind, summed
        (None: it has none, or its parts were not given)."""
        spans = [x1 - x0 for kind, x0, x1 in self.parts if kind == gesture]
        return sum(spans) if spans else None

    @property
    def duration_s(self) -> float:
        return self.end_time - self.start_time

    def to_json(self) -> dict:
        return {"kind": self.kind, "loops": self.loops,
                "start_time": round(self.start_time, 6), "end_time": round(self.end_time, 6),
                "start": [round(v, 3) for v in self.start], "end": [round(v, 3) for v in self.end],
                "apex": [round(v, 3) for v in self.apex]}
