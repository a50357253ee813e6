"""The silhouette hint of the character screen: seven body parts, drawn or still to draw.

A little figure made of the seven parts a child draws (thesis 3.2: head, body, upper and
lower arm, upper and lower leg, foot), posed the way the drawing should be: arm out to
the side, away from the head and the body. A part already drawn is filled in its colour,
the same colour its stroke is tinted on the canvas; a part still to draw is pale, with an
outline that pulses. No reading needed. Tapping a drawn part clears it, to draw it again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pygame

from . import palette

# One colour per part (Okabe-Ito, as the doodles); the part's place in the figure says
# which is which again for anyone who cannot tell two colours apart.
PART_COLOURS: dict[str, palette.Colour] = {
    "head": palette.VERMILLION,
    "body": palette.BLUE,
    "upper_arm": palette.ORANGE,
    "lower_arm": palette.YELLOW,
    "thigh": palette.BLUISH_GREEN,
    "shin": palette.SKY_BLUE,
    "foot": palette.REDDISH_PURPLE,
}
PULSE_HZ = 1.2  # the outline of a missing part breathes this often
TAP_MARGIN = 0.04  # a tap this near a part (share of the figure's height) counts as on it


@dataclass(frozen=True)
class PartShape:
    """A capsule from a to b of radius r, in figure units (height 1, x from the middle)."""

    a: tuple[float, float]
    b: tuple[float, float]
    r: float


# A figure facing right, one arm and one leg (the other side is the mirror image).
FIGURE: dict[str, PartShape] = {
    "head": PartShape((0.0, 0.12), (0.0, 0.12), 0.105),
    "body": PartShape((0.0, 0.28), (0.0, 0.55), 0.07),
    "upper_arm": PartShape((0.04, 0.29), (0.2, 0.39), 0.035),
    "lower_arm": PartShape((0.2, 0.39), (0.36, 0.31), 0.03),
    "thigh": PartShape((0.0, 0.58), (0.07, 0.76), 0.045),
    "shin": PartShape((0.07, 0.76), (0.05, 0.92), 0.038),
    "foot": PartShape((0.04, 0.96), (0.19, 0.96), 0.03),
}


class Silhouette:
    """The figure placed in a rectangle of the window."""

    def __init__(self, rect: pygame.Rect) -> None:
        self.rect = pygame.Rect(rect)
        self.unit = min(rect.h * 0.92, rect.w * 1.5)  # the figure's height in pixels
        self.origin = (rect.centerx - 0.08 * self.unit, rect.y + (rect.h - self.unit) / 2)

    def px(self, p: tuple[float, float]) -> tuple[float, float]:
        return self.origin[0] + p[0] * self.unit, self.origin[1] + p[1] * self.unit

    def outline(self, part: str) -> list[tuple[float, float]]:
        """The capsule of a part as a polygon in window pixels."""
        shape = FIGURE[part]
        return capsule(self.px(shape.a), self.px(shape.b), shape.r * self.unit)

    def part_at(self, x: float, y: float) -> str | None:
        """The part under a tap, or None."""
        best, best_gap = None, TAP_MARGIN * self.unit
        for part, shape in FIGURE.items():
            gap = segment_distance((x, y), self.px(shape.a), self.px(shape.b)) - shape.r * self.unit
            if gap <= best_gap:
                best, best_gap = part, gap
        return best

    def draw(self, surface: pygame.Surface, drawn: set[str], now: float) -> None:
        pygame.draw.rect(surface, palette.PANEL, self.rect, border_radius=18)
        pygame.draw.rect(surface, palette.PANEL_EDGE, self.rect, 3, border_radius=18)
        pulse = 0.5 + 0.5 * math.sin(now * 2 * math.pi * PULSE_HZ)
        edge = max(2, int(self.unit * 0.012))
        for part in FIGURE:
            poly = self.outline(part)
            if part in drawn:
                pygame.draw.polygon(surface, PART_COLOURS[part], poly)
                pygame.draw.polygon(surface, palette.PANEL_EDGE, poly, edge)
            else:
                pale = palette.faded(PART_COLOURS[part], 0.8)
                pygame.draw.polygon(surface, pale, poly)
                ring = palette.faded(palette.PANEL_EDGE, 0.75 * pulse)
                pygame.draw.polygon(surface, ring, poly, edge + 1)
                _dots(surface, poly, palette.PANEL_EDGE, edge)


def _dots(surface: pygame.Surface, poly, colour, size: int) -> None:
    """Dots along a missing part's outline: an empty place still to fill."""
    for x, y in poly[:: max(1, len(poly) // 10)]:
        pygame.draw.circle(surface, colour, (int(x), int(y)), size)


def capsule(a, b, r: float, steps: int = 8) -> list[tuple[float, float]]:
    """A segment from a to b with round ends of radius r, as a polygon."""
    ax, ay = a
    bx, by = b
    angle = math.atan2(by - ay, bx - ax) if (ax, ay) != (bx, by) else 0.0
    pts = []
    for end, base in (((bx, by), angle - math.pi / 2), ((ax, ay), angle + math.pi / 2)):
        for k in range(steps + 1):
            t = base + math.pi * k / steps
            pts.append((end[0] + r * math.cos(t), end[1] + r * math.sin(t)))
    return pts


def segment_distance(p, a, b) -> float:
    """Distance from point p to the segment a-b."""
    pa, ba = np.subtract(p, a), np.subtract(b, a)
    length2 = float(ba @ ba)
    t = 0.0 if length2 == 0 else min(1.0, max(0.0, float(pa @ ba) / length2))
    return float(np.linalg.norm(pa - t * ba))
