"""Button icons drawn with pygame primitives: pictures a child reads without reading.

Each painter draws into a square rect (any size) in one ink colour. ICONS maps a button's
name to its painter.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import pygame

from . import palette
from .shapes import arc_points, arrow_head

Painter = Callable[[pygame.Surface, pygame.Rect, tuple], None]


def _u(rect: pygame.Rect, x: float, y: float) -> tuple[float, float]:
    """A point in the rect's unit square."""
    return rect.x + x * rect.w, rect.y + y * rect.h


def _w(rect: pygame.Rect, f: float = 0.07) -> int:
    return max(2, int(rect.w * f))


def curved_arrow(surface, rect, ink, backwards: bool) -> None:
    c, r = _u(rect, 0.5, 0.58), rect.w * 0.28
    start, end = (
        (math.radians(-20), math.radians(-200))
        if backwards
        else (math.radians(-160), math.radians(20))
    )
    pts = arc_points(c, r, start, end)
    pygame.draw.lines(surface, ink, False, pts, _w(rect))
    (x0, y0), (x1, y1) = pts[-2], pts[-1]
    arrow_head(
        surface, ink, (x1, y1 + rect.h * 0.02), math.atan2(y1 - y0, x1 - x0) + 0.3, rect.w * 0.2
    )


def undo(surface, rect, ink) -> None:
    curved_arrow(surface, rect, ink, backwards=True)


def redo(surface, rect, ink) -> None:
    curved_arrow(surface, rect, ink, backwards=False)


def clear(surface, rect, ink) -> None:
    """A rubbish bin."""
    body = [_u(rect, 0.28, 0.32), _u(rect, 0.72, 0.32), _u(rect, 0.66, 0.84), _u(rect, 0.34, 0.84)]
    pygame.draw.polygon(surface, ink, body, _w(rect))
    pygame.draw.line(surface, ink, _u(rect, 0.2, 0.26), _u(rect, 0.8, 0.26), _w(rect))
    pygame.draw.line(surface, ink, _u(rect, 0.42, 0.18), _u(rect, 0.58, 0.18), _w(rect))
    for x in (0.42, 0.5, 0.58):
        pygame.draw.line(surface, ink, _u(rect, x, 0.42), _u(rect, x, 0.74), _w(rect, 0.04))


def replay(surface, rect, ink) -> None:
    """A play triangle inside a circling arrow."""
    pygame.draw.polygon(
        surface, ink, [_u(rect, 0.42, 0.36), _u(rect, 0.64, 0.5), _u(rect, 0.42, 0.64)]
    )
    pts = arc_points(_u(rect, 0.5, 0.5), rect.w * 0.32, math.radians(-60), math.radians(230))
    pygame.draw.lines(surface, ink, False, pts, _w(rect, 0.06))
    arrow_head(surface, ink, pts[-1], math.radians(320), rect.w * 0.15)


def slow(surface, rect, ink) -> None:
    """A snail."""
    c = _u(rect, 0.44, 0.54)
    for k, r in enumerate((0.26, 0.17, 0.08)):
        pygame.draw.circle(
            surface, ink, c, int(rect.w * r), _w(rect, 0.05) if k else _w(rect, 0.06)
        )
    pygame.draw.line(surface, ink, _u(rect, 0.16, 0.8), _u(rect, 0.86, 0.8), _w(rect))
    pygame.draw.line(surface, ink, _u(rect, 0.74, 0.8), _u(rect, 0.82, 0.5), _w(rect, 0.06))
    pygame.draw.line(surface, ink, _u(rect, 0.82, 0.5), _u(rect, 0.86, 0.34), _w(rect, 0.04))
    pygame.draw.circle(surface, ink, _u(rect, 0.87, 0.31), _w(rect, 0.05))


def parabola(surface, rect, ink) -> None:
    """A dotted jump curve with a ball at its top."""
    for k in range(9):
        u = k / 8
        x, y = 0.15 + 0.7 * u, 0.8 - 2.4 * u * (1 - u)
        pygame.draw.circle(surface, ink, _u(rect, x, y), _w(rect, 0.045))
    pygame.draw.circle(surface, palette.REDDISH_PURPLE, _u(rect, 0.5, 0.2), int(rect.w * 0.09))
    pygame.draw.line(surface, ink, _u(rect, 0.08, 0.86), _u(rect, 0.92, 0.86), _w(rect, 0.05))


def _figure(surface, rect, ink, x: float, width: int) -> None:
    pygame.draw.circle(surface, ink, _u(rect, x, 0.25), int(rect.w * 0.07), width)
    pygame.draw.line(surface, ink, _u(rect, x, 0.33), _u(rect, x, 0.58), width)
    pygame.draw.line(surface, ink, _u(rect, x, 0.58), _u(rect, x - 0.08, 0.82), width)
    pygame.draw.line(surface, ink, _u(rect, x, 0.58), _u(rect, x + 0.08, 0.82), width)
    pygame.draw.line(surface, ink, _u(rect, x - 0.09, 0.46), _u(rect, x + 0.09, 0.4), width)


def trail(surface, rect, ink) -> None:
    """Three figures, paler and paler behind."""
    for k, x in enumerate((0.25, 0.48, 0.72)):
        _figure(surface, rect, palette.faded(ink, 0.6 - 0.3 * k), x, _w(rect, 0.05))


def save(surface, rect, ink) -> None:
    """Keep it: a drawing (a blue arc on a page) dropping into a drawer."""
    page = pygame.Rect(*_u(rect, 0.3, 0.08), rect.w * 0.4, rect.h * 0.34)
    pygame.draw.rect(surface, palette.WHITE, page)
    pygame.draw.rect(surface, ink, page, _w(rect, 0.04))
    arc = arc_points(_u(rect, 0.5, 0.36), rect.w * 0.13, math.radians(-180), math.radians(0))
    pygame.draw.lines(surface, palette.BLUE, False, arc, _w(rect, 0.05))
    pygame.draw.line(surface, palette.BLUE, _u(rect, 0.5, 0.45), _u(rect, 0.5, 0.6), _w(rect))
    arrow_head(surface, palette.BLUE, _u(rect, 0.5, 0.68), math.pi / 2, rect.w * 0.18)
    drawer = [_u(rect, 0.12, 0.6), _u(rect, 0.12, 0.9), _u(rect, 0.88, 0.9), _u(rect, 0.88, 0.6)]
    pygame.draw.lines(surface, ink, False, drawer, _w(rect))
    pygame.draw.line(surface, ink, _u(rect, 0.4, 0.78), _u(rect, 0.6, 0.78), _w(rect))


def export(surface, rect, ink) -> None:
    """Share the film: a strip of film (holes along its edges, a figure in its frame)
    with a big orange arrow flying out to the right."""
    strip = pygame.Rect(*_u(rect, 0.06, 0.2), rect.w * 0.56, rect.h * 0.62)
    pygame.draw.rect(surface, ink, strip, border_radius=max(2, rect.w // 20))
    hole = max(2, int(rect.w * 0.06))
    for k in range(4):
        x = strip.x + strip.w * (0.14 + 0.24 * k)
        for y in (strip.y + strip.h * 0.1, strip.bottom - strip.h * 0.1 - hole):
            pygame.draw.rect(surface, palette.WHITE, (x, y, hole, hole))
    frame = strip.inflate(-strip.w * 0.22, -strip.h * 0.5)
    pygame.draw.rect(surface, palette.WHITE, frame)
    cx, top, h = frame.centerx, frame.y, frame.h
    pygame.draw.circle(surface, ink, (cx, top + h * 0.22), max(2, h * 0.16))
    pygame.draw.line(surface, ink, (cx, top + h * 0.35), (cx, top + h * 0.7), _w(rect, 0.04))
    for dx in (-0.18, 0.18):
        pygame.draw.line(surface, ink, (cx, top + h * 0.7), (cx + dx * h, top + h * 0.98),
                         _w(rect, 0.04))
    pygame.draw.line(surface, palette.ORANGE, _u(rect, 0.5, 0.52), _u(rect, 0.82, 0.52),
                     _w(rect, 0.12))
    arrow_head(surface, palette.ORANGE, _u(rect, 0.96, 0.52), 0.0, rect.w * 0.26)


def page_back(surface, rect, ink) -> None:
    """The page before: a big arrow pointing left."""
    pygame.draw.polygon(surface, ink, [_u(rect, 0.2, 0.5), _u(rect, 0.62, 0.18),
                                       _u(rect, 0.62, 0.82)])
    pygame.draw.rect(surface, ink, (*_u(rect, 0.6, 0.38), rect.w * 0.22, rect.h * 0.24))


def page_on(surface, rect, ink) -> None:
    """The next page: a big arrow pointing right."""
    pygame.draw.polygon(surface, ink, [_u(rect, 0.8, 0.5), _u(rect, 0.38, 0.18),
                                       _u(rect, 0.38, 0.82)])
    pygame.draw.rect(surface, ink, (*_u(rect, 0.18, 0.38), rect.w * 0.22, rect.h * 0.24))


def touch(surface, rect, ink) -> None:
    """A finger touching the screen, with the ripples of the touch: "touch to draw"."""
    for k, r in enumerate((0.1, 0.18)):
        pygame.draw.circle(surface, palette.faded(palette.ORANGE, 0.3 * k),
                           _u(rect, 0.42, 0.2), rect.w * r, _w(rect, 0.05))
    finger = pygame.Rect(*_u(rect, 0.35, 0.18), rect.w * 0.15, rect.h * 0.46)
    palm = pygame.Rect(*_u(rect, 0.3, 0.5), rect.w * 0.46, rect.h * 0.4)
    for part in (finger, palm):
        pygame.draw.rect(surface, palette.WHITE, part, border_radius=max(2, rect.w // 12))
        pygame.draw.rect(surface, ink, part, _w(rect, 0.05), border_radius=max(2, rect.w // 12))
    inside = finger.inflate(-_w(rect, 0.1), 0).move(0, rect.h * 0.1)
    pygame.draw.rect(surface, palette.WHITE, inside)
    for x in (0.5, 0.62):
        pygame.draw.line(surface, ink, _u(rect, x, 0.52), _u(rect, x, 0.64), _w(rect, 0.04))


def more(surface, rect, ink) -> None:
    """More buttons: three big dots in a row."""
    for x in (0.2, 0.5, 0.8):
        pygame.draw.circle(surface, ink, _u(rect, x, 0.5), max(3, rect.w * 0.11))


def open_file(surface, rect, ink) -> None:
    """A folder."""
    pts = [
        _u(rect, 0.16, 0.3),
        _u(rect, 0.4, 0.3),
        _u(rect, 0.46, 0.38),
        _u(rect, 0.84, 0.38),
        _u(rect, 0.84, 0.78),
        _u(rect, 0.16, 0.78),
    ]
    pygame.draw.polygon(surface, ink, pts, _w(rect))
    pygame.draw.line(surface, ink, _u(rect, 0.16, 0.48), _u(rect, 0.84, 0.48), _w(rect, 0.05))


def character(surface, rect, ink) -> None:
    """A stick figure and a pencil."""
    _figure(surface, rect, ink, 0.36, _w(rect, 0.06))
    tip, end = _u(rect, 0.6, 0.8), _u(rect, 0.86, 0.3)
    pygame.draw.line(surface, palette.ORANGE, tip, end, _w(rect, 0.12))
    pygame.draw.circle(surface, ink, tip, _w(rect, 0.05))


def swap_character(surface, rect, ink) -> None:
    """Replace the character: a figure, and two arrows going round (one for another)."""
    _figure(surface, rect, ink, 0.5, _w(rect, 0.06))
    curved_arrow(surface, rect.inflate(rect.w // 8, rect.h // 8), palette.BLUE, False)


def add_character(surface, rect, ink) -> None:
    """Add a character: a figure, a second one beside it and a big plus."""
    _figure(surface, rect, ink, 0.3, _w(rect, 0.06))
    _figure(surface, rect, palette.faded(ink, 0.45), 0.56, _w(rect, 0.06))
    w = _w(rect, 0.09)
    pygame.draw.line(surface, palette.BLUISH_GREEN, _u(rect, 0.8, 0.1), _u(rect, 0.8, 0.44), w)
    pygame.draw.line(surface, palette.BLUISH_GREEN, _u(rect, 0.63, 0.27), _u(rect, 0.97, 0.27),
                     w)


def level(surface, rect, ink) -> None:
    """Hills and a sun."""
    pygame.draw.circle(surface, palette.ORANGE, _u(rect, 0.72, 0.28), int(rect.w * 0.1))
    hills = [
        _u(rect, 0.1, 0.8),
        _u(rect, 0.35, 0.45),
        _u(rect, 0.52, 0.65),
        _u(rect, 0.68, 0.5),
        _u(rect, 0.9, 0.8),
    ]
    pygame.draw.polygon(surface, palette.BLUISH_GREEN, hills)
    pygame.draw.lines(surface, ink, True, hills, _w(rect, 0.05))


def three_d(surface, rect, ink) -> None:
    """A cube."""
    f = [_u(rect, 0.2, 0.38), _u(rect, 0.6, 0.38), _u(rect, 0.6, 0.8), _u(rect, 0.2, 0.8)]
    b = [(x + rect.w * 0.2, y - rect.h * 0.18) for x, y in f]
    pygame.draw.polygon(surface, ink, f, _w(rect, 0.05))
    pygame.draw.lines(surface, ink, False, [f[0], b[0], b[1], b[2], f[2]], _w(rect, 0.05))
    pygame.draw.line(surface, ink, f[1], b[1], _w(rect, 0.05))


def orbit(surface, rect, ink) -> None:
    """An eye going round a flat ring: the 3D camera orbits."""
    ring = pygame.Rect(0, 0, int(rect.w * 0.76), int(rect.h * 0.36))
    ring.center = _u(rect, 0.5, 0.6)
    pygame.draw.ellipse(surface, ink, ring, _w(rect, 0.05))
    pygame.draw.circle(surface, palette.ORANGE, _u(rect, 0.5, 0.6), max(2, int(rect.w * 0.08)))
    tip = _u(rect, 0.86, 0.58)
    pygame.draw.polygon(surface, ink, [tip, _u(rect, 0.74, 0.5), _u(rect, 0.96, 0.44)])
    pygame.draw.circle(surface, ink, _u(rect, 0.5, 0.26), max(3, int(rect.w * 0.1)),
                       _w(rect, 0.04))


def sound(surface, rect, ink) -> None:
    """A loudspeaker with waves."""
    _speaker(surface, rect, ink)
    for r in (0.16, 0.27):
        pts = arc_points(_u(rect, 0.5, 0.5), rect.w * r, math.radians(-45), math.radians(45), 10)
        pygame.draw.lines(surface, ink, False, pts, _w(rect, 0.06))


def muted(surface, rect, ink) -> None:
    """A loudspeaker with a cross."""
    _speaker(surface, rect, ink)
    pygame.draw.line(
        surface, palette.VERMILLION, _u(rect, 0.6, 0.36), _u(rect, 0.84, 0.64), _w(rect)
    )
    pygame.draw.line(
        surface, palette.VERMILLION, _u(rect, 0.6, 0.64), _u(rect, 0.84, 0.36), _w(rect)
    )


def _speaker(surface, rect, ink) -> None:
    pygame.draw.polygon(
        surface,
        ink,
        [
            _u(rect, 0.16, 0.4),
            _u(rect, 0.3, 0.4),
            _u(rect, 0.48, 0.24),
            _u(rect, 0.48, 0.76),
            _u(rect, 0.3, 0.6),
            _u(rect, 0.16, 0.6),
        ],
    )


def help_sheet(surface, rect, ink) -> None:
    """A big question mark, drawn."""
    pts = arc_points(_u(rect, 0.5, 0.36), rect.w * 0.17, math.radians(180), math.radians(400), 16)
    pts.append(_u(rect, 0.5, 0.62))
    pygame.draw.lines(surface, ink, False, pts, _w(rect, 0.1))
    pygame.draw.circle(surface, ink, _u(rect, 0.5, 0.78), _w(rect, 0.07))


def close(surface, rect, ink) -> None:
    """A cross (leave a sheet)."""
    pygame.draw.line(surface, ink, _u(rect, 0.26, 0.26), _u(rect, 0.74, 0.74), _w(rect, 0.1))
    pygame.draw.line(surface, ink, _u(rect, 0.26, 0.74), _u(rect, 0.74, 0.26), _w(rect, 0.1))


def sad(surface, rect, ink) -> None:
    """A sad face (something did not work)."""
    pygame.draw.circle(surface, ink, _u(rect, 0.5, 0.5), int(rect.w * 0.36), _w(rect, 0.06))
    for x in (0.38, 0.62):
        pygame.draw.circle(surface, ink, _u(rect, x, 0.42), _w(rect, 0.05))
    pygame.draw.lines(
        surface,
        ink,
        False,
        arc_points(_u(rect, 0.5, 0.78), rect.w * 0.16, math.radians(-150), math.radians(-30), 10),
        _w(rect, 0.06),
    )


def happy(surface, rect, ink) -> None:
    """A tick (it worked); pale when its button cannot act yet (faded ink)."""
    green = palette.BLUISH_GREEN if ink == palette.INK else palette.faded(palette.BLUISH_GREEN, 0.7)
    pygame.draw.lines(
        surface,
        green,
        False,
        [_u(rect, 0.2, 0.52), _u(rect, 0.42, 0.74), _u(rect, 0.8, 0.28)],
        _w(rect, 0.12),
    )


def hourglass(surface, rect, ink) -> None:
    """Coming soon."""
    pts = [_u(rect, 0.28, 0.18), _u(rect, 0.72, 0.18), _u(rect, 0.28, 0.82), _u(rect, 0.72, 0.82)]
    pygame.draw.lines(surface, ink, True, pts, _w(rect, 0.06))
    pygame.draw.polygon(
        surface, palette.ORANGE, [_u(rect, 0.4, 0.72), _u(rect, 0.6, 0.72), _u(rect, 0.5, 0.56)]
    )


ICONS: dict[str, Painter] = {
    "undo": undo,
    "redo": redo,
    "clear": clear,
    "replay": replay,
    "slow": slow,
    "parabola": parabola,
    "trail": trail,
    "save": save,
    "export": export,
    "more": more,
    "touch": touch,
    "page_back": page_back,
    "page_on": page_on,
    "open": open_file,
    "character": character,
    "replace_character": swap_character,
    "add_character": add_character,
    "level": level,
    "3d": three_d,
    "orbit": orbit,
    "sound": sound,
    "muted": muted,
    "help": help_sheet,
    "close": close,
    "sad": sad,
    "happy": happy,
    "hourglass": hourglass,
}
