"""Colours and shapes of the toy: each doodle has an Okabe-Ito colour AND a marker shape.

Okabe & Ito's palette ("Color Universal Design", 2008) stays distinct for the common
colour-vision deficiencies; the shape says the same thing again for anyone who cannot
tell two colours apart (issue 4: a colour is always paired with a shape). The doodle's
colours and styles live in doodles/render/doodle.py, so the exported GIF draws the doodle
as the app does (issue 16); the app's own (buttons, sheets) are here.
"""

from __future__ import annotations

from doodles.render.doodle import (  # the doodle's colours and styles: render's (issue 16)
    BLACK,
    BLUE,
    BLUISH_GREEN,
    DOODLE_INK,
    GESTURE_STYLES,
    ORANGE,
    REDDISH_PURPLE,
    SKY_BLUE,
    VERMILLION,
    WHITE,
    YELLOW,
    Colour,
    GestureStyle,
    style_for,
)

__all__ = ["BLACK", "BLUE", "BLUISH_GREEN", "GESTURE_STYLES", "ORANGE", "REDDISH_PURPLE",
           "SKY_BLUE", "VERMILLION", "WHITE", "YELLOW", "Colour", "GestureStyle", "style_for"]

INK: Colour = DOODLE_INK  # the stroke before a doodle is recognised in it
PANEL: Colour = (250, 250, 246)  # button faces and cards
PANEL_EDGE: Colour = (90, 96, 110)
PRESSED: Colour = (255, 226, 140)  # a toggle that is on
LETTERBOX: Colour = (52, 58, 70)  # around the scene when the window's shape differs
GHOST: Colour = (150, 160, 185)  # the motion trail
GHOST_FAR: Colour = (190, 198, 215)
PARABOLA: Colour = REDDISH_PURPLE
PEN: Colour = (30, 30, 40)


def faded(colour: Colour, amount: float, towards: Colour = WHITE) -> Colour:
    """colour moved `amount` (0..1) of the way towards another colour."""
    return tuple(int(round(c + (t - c) * amount)) for c, t in zip(colour, towards))  # type: ignore[return-value]
