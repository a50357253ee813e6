"""Replaying a session's strokes with their timing: the pen draws them again, live.

The points are fed to a Stage exactly as a child's pen would feed them, so the doodles
are recognised and the character moves as they are drawn (`main.py play`, the demo).
Times within a stroke are the file's; the wait between strokes is the file's too, but
never longer than stroke_gap_max_s (a child who paused for a drink is not replayed).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from doodles.config import AppParams

if TYPE_CHECKING:
    from .stage import Stage
    from .stage3d import Stage3D

LEAD_IN_S = 0.4  # a moment to see the scene before the pen moves


@dataclass(frozen=True)
class PenStep:
    at_s: float  # when to feed it, from the player's start
    kind: str  # "down", "move", "up"
    x: float
    y: float


def schedule(strokes: Sequence[Sequence[Sequence[float]]], params: AppParams) -> list[PenStep]:
    """Every pen event of the strokes, on one timeline starting at LEAD_IN_S."""
    steps: list[PenStep] = []
    clock = LEAD_IN_S
    previous_end: float | None = None
    for stroke in strokes:
        if not len(stroke):
            continue
        t0 = float(stroke[0][2])
        if previous_end is not None:
            gap = t0 - previous_end
            if not 0.0 < gap:
                gap = params.stroke_gap_default_s
            clock += min(gap, params.stroke_gap_max_s)
        last = t0
        for i, (x, y, t) in enumerate(stroke):
            last = max(last, float(t))
            steps.append(
                PenStep(clock + last - t0, "down" if i == 0 else "move", float(x), float(y))
            )
        end = steps[-1]
        steps.append(PenStep(end.at_s, "up", end.x, end.y))
        clock = end.at_s
        previous_end = last
    return steps


class StrokePlayer:
    """Feeds scheduled pen events into a stage as play time passes."""

    def __init__(
        self, strokes: Sequence[Sequence[Sequence[float]]], params: AppParams, start_s: float = 0.0
    ) -> None:
        self.steps = schedule(strokes, params)
        self.start_s = start_s  # session time of the player's zero
        self.elapsed = 0.0
        self.next = 0

    @property
    def done(self) -> bool:
        return self.next >= len(self.steps)

    def update(self, stage: Stage | Stage3D, dt: float) -> None:
        self.elapsed += dt
        feed = {"down": stage.pen_down, "move": stage.pen_move, "up": stage.pen_up}
        while self.next < len(self.steps) and self.steps[self.next].at_s <= self.elapsed:
            step = self.steps[self.next]
            feed[step.kind](step.x, step.y, self.start_s + step.at_s)
            stage.pen = None if step.kind == "up" else (step.x, step.y)
            self.next += 1

    def stop(self, stage: Stage | Stage3D) -> None:
        """Stop feeding; a stroke in progress ends where the pen is."""
        if stage.drawing_now and self.next:
            last = self.steps[self.next - 1]
            stage.pen_up(last.x, last.y, self.start_s + last.at_s)
        stage.pen = None
        self.next = len(self.steps)
