"""The first-minute hint (issue 17): after the demo, until the child draws, a pencil
draws an arc from the character's feet to where one step would land, again and again:
"draw here, like this", with no words. The arc is dashed orange (the pencil's colour),
the size of a real step of this character, so copying it makes the character walk.
"""

from __future__ import annotations

import math

import pygame

from . import palette
from .stage import draw_pencil

DRAW_S = 1.4    # the pencil draws the arc in this long...
HOLD_S = 0.8    # ...the arc stays this long, then it starts again
ARC_HEIGHT = 0.45  # of the step's length


def arc_path(x0: float, y0: float, step: float, fraction: float, samples: int = 40):
    """The arc from (x0, y0) one step to the right, drawn up to `fraction` of its length."""
    n = max(2, int(samples * fraction) + 1)
    top = step * ARC_HEIGHT
    return [(x0 + step * (k / samples), y0 - top * math.sin(math.pi * k / samples))
            for k in range(n)]


class Hint:
    """Shown from start(now) until stop(); drawn by the drawing screen over the scene."""

    def __init__(self) -> None:
        self.since: float | None = None

    @property
    def on(self) -> bool:
        return self.since is not None

    def start(self, now: float) -> None:
        self.since = now

    def stop(self) -> None:
        self.since = None

    def draw(self, surface: pygame.Surface, stage, now: float) -> None:
        if self.since is None:
            return
        x0, y0, step = stage.hint_anchor()
        phase = (now - self.since) % (DRAW_S + HOLD_S)
        fraction = min(1.0, phase / DRAW_S)
        pts = arc_path(x0, y0, step, fraction)
        width = max(5, int(abs(step) / 14))
        for a, b in zip(pts[0::2], pts[1::2]):          # dashed, like a path to follow
            pygame.draw.line(surface, palette.ORANGE, a, b, width)
        pygame.draw.circle(surface, palette.ORANGE, (int(x0), int(y0)), width * 2)
        if fraction >= 1.0:
            end = pts[-1]
            pygame.draw.circle(surface, palette.ORANGE, (int(end[0]), int(end[1])), width * 2)
        tip = pts[-1]
        draw_pencil(surface, (int(tip[0]), int(tip[1])), max(1.0, abs(step) / 90.0))
