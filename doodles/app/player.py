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
    stroke: int = 0  # the session's stroke it belongs to
    who: int = -1    # the character it drives (several characters); -1: the stage chooses


def schedule(strokes: Sequence[Sequence[Sequence[float]]], params: AppParams,
             drives: Sequence[int] = ()) -> list[PenStep]:
    """Every pen event of the strokes, on one timeline starting at LEAD_IN_S. With drives
    (a scene of several characters) a stroke begun while another was being drawn (two
    children at once) is played beside it, as drawn."""
    steps: list[PenStep] = []
    clock = LEAD_IN_S
    busy_end: tuple[float, float] | None = None   # the latest end so far: (file, play) s
    previous: tuple[float, float] = (0.0, 0.0)    # the stroke before's start: (file, play)
    for n, stroke in enumerate(strokes):
        if not len(stroke):
            continue
        t0 = float(stroke[0][2])
        who = drives[n] if n < len(drives) else -1
        if busy_end is not None:
            gap = t0 - busy_end[0]
            if drives and gap < 0.0 and t0 >= previous[0]:   # begun while one was drawn
                clock = previous[1] + (t0 - previous[0])
            else:
                if not 0.0 < gap:
                    gap = params.stroke_gap_default_s
                clock = busy_end[1] + min(gap, params.stroke_gap_max_s)
        previous = (t0, clock)
        last = t0
        for i, (x, y, t) in enumerate(stroke):
            last = max(last, float(t))
            steps.append(PenStep(clock + last - t0, "down" if i == 0 else "move", float(x),
                                 float(y), n, who))
        end = steps[-1]
        steps.append(PenStep(end.at_s, "up", end.x, end.y, n, who))
        if busy_end is None or not drives:
            busy_end = (last, end.at_s)
        else:
            busy_end = (max(busy_end[0], last), max(busy_end[1], end.at_s))
    if drives:
        steps.sort(key=lambda step: step.at_s)   # stable: a stroke's own order is kept
    return steps




class StrokePlayer:
    """Feeds scheduled pen events into a stage as play time passes."""

    def __init__(
        self, strokes: Sequence[Sequence[Sequence[float]]], params: AppParams, start_s: float = 0.0,
        drives: Sequence[int] = (),
    ) -> None:
        self.steps = schedule(strokes, params, drives)
        self.cast = bool(drives)
        self.start_s = start_s  # session time of the player's zero
        self.elapsed = 0.0
        self.next = 0

    @property
    def done(self) -> bool:
        return self.next >= len(self.steps)

    def update(self, stage: Stage | Stage3D, dt: float) -> None:
        self.elapsed += dt
        while self.next < len(self.steps) and self.steps[self.next].at_s <= self.elapsed:
            step = self.steps[self.next]
            self._feed(stage, step, self.start_s + step.at_s)
            stage.pen = None if step.kind == "up" else (step.x, step.y)
            self.next += 1
        wait = getattr(stage, "pen_wait", None)   # its pens held still, as a live pen's
        if wait is not None:
            for pointer in list(getattr(stage, "pointers", ())):
                if pointer == "pen" or pointer.startswith("play:"):
                    wait(self.start_s + self.elapsed, pointer)

    def _feed(self, stage, step: PenStep, t: float) -> None:
        if not self.cast:
            feed = {"down": stage.pen_down, "move": stage.pen_move, "up": stage.pen_up}
            feed[step.kind](step.x, step.y, t)
            return
        pointer = f"play:{step.stroke}"     # each stroke its own pen, to its own character
        if step.kind == "down":
            stage.pen_down(step.x, step.y, t, pointer, step.who)
        elif step.kind == "move":
            stage.pen_move(step.x, step.y, t, pointer)
        else:
            stage.pen_up(step.x, step.y, t, pointer)

    def stop(self, stage: Stage | Stage3D) -> None:
        """Stop feeding; the strokes in progress end where their pens are."""
        if stage.drawing_now and self.next:
            seen: set[int] = set()
            for step in reversed(self.steps[: self.next]):
                if step.stroke in seen:
                    continue
                seen.add(step.stroke)
                if step.kind != "up":
                    self._feed(stage, PenStep(step.at_s, "up", step.x, step.y, step.stroke,
                                              step.who), self.start_s + step.at_s)
                if not self.cast:
                    break
        stage.pen = None
        self.next = len(self.steps)
