"""Colours and shapes of the toy: each doodle has an Okabe-Ito colour AND a marker shape.

Okabe & Ito's palette ("Color Universal Design", 2008) stays distinct for the common
colour-vision deficiencies; the shape says the same thing again for anyone who cannot
tell two colours apart (issue 4: a colour is always paired with a shape).
"""

from __future__ import annotations

from dataclasses import dataclass

Colour = tuple[int, int, int]

# Okabe-Ito
ORANGE: Colour = (230, 159, 0)
SKY_BLUE: Colour = (86, 180, 233)
BLUISH_GREEN: Colour = (0, 158, 115)
YELLOW: Colour = (240, 228, 66)
BLUE: Colour = (0, 114, 178)
VERMILLION: Colour = (213, 94, 0)
REDDISH_PURPLE: Colour = (204, 121, 167)
BLACK: Colour = (0, 0, 0)

INK: Colour = (60, 60, 72)  # the stroke before a doodle is recognised in it
WHITE: Colour = (255, 255, 255)
PANEL: Colour = (250, 250, 246)  # button faces and cards
PANEL_EDGE: Colour = (90, 96, 110)
PRESSED: Colour = (255, 226, 140)  # a toggle that is on
LETTERBOX: Colour = (52, 58, 70)  # around the scene when the window's shape differs
GHOST: Colour = (150, 160, 185)  # the motion trail
GHOST_FAR: Colour = (190, 198, 215)
PARABOLA: Colour = REDDISH_PURPLE
PEN: Colour = (30, 30, 40)


@dataclass(frozen=True)
class GestureStyle:
    """How one kind of doodle is shown: its colour and the marker repeated along it."""

    colour: Colour
    marker: str  # circle, triangle, triangle_down, diamond, square, bar


GESTURE_STYLES: dict[str, GestureStyle] = {
    "arc": GestureStyle(BLUE, "circle"),
    "up-loop": GestureStyle(VERMILLION, "triangle"),
    "down-loop": GestureStyle(REDDISH_PURPLE, "triangle_down"),
    "spike": GestureStyle(ORANGE, "diamond"),
    "hat": GestureStyle(BLUISH_GREEN, "square"),
    "line": GestureStyle(SKY_BLUE, "bar"),
}


def style_for(kind: str) -> GestureStyle:
    """The style of a gesture kind; an unknown kind (a later gesture) gets black circles."""
    return GESTURE_STYLES.get(kind, GestureStyle(BLACK, "circle"))


def faded(colour: Colour, amount: float, towards: Colour = WHITE) -> Colour:
    """colour moved `amount` (0..1) of the way towards another colour."""
    return tuple(int(round(c + (t - c) * amount)) for c, t in zip(colour, towards))  # type: ignore[return-value]
