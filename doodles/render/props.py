"""Level props drawn with pygame primitives: trees, clouds, a puddle, a box, a flag.

Scene pixels (y down) scaled by `scale`; each prop stands on the ground under its x (a
cloud floats at its y). Every colour used is in PROP_COLOURS, so the GIF painter's fixed
palette (doodles/render/frames.py) holds them all.
"""

from __future__ import annotations

import pygame

from doodles.world.parts import Prop
from doodles.world.scene import Scene

TRUNK = (120, 84, 52)
LEAVES = (70, 150, 70)
LEAVES_DARK = (50, 120, 55)
CLOUD = (255, 255, 255)
WATER = (110, 170, 225)
WATER_EDGE = (70, 130, 200)
BOX = (214, 160, 90)
BOX_EDGE = (150, 100, 50)
POLE = (90, 90, 100)
FLAG = (235, 70, 80)
PROP_COLOURS = (TRUNK, LEAVES, LEAVES_DARK, CLOUD, WATER, WATER_EDGE, BOX, BOX_EDGE, POLE,
                FLAG)


def _r(value: float) -> int:
    return int(round(value))


def draw_props(surface: pygame.Surface, scene: Scene, scale: float, front: bool) -> None:
    """The props behind the ground's edge (front=False: clouds, trees, flags) or on it
    (front=True: puddles and boxes, drawn over the ground)."""
    for prop in scene.props:
        if (prop.kind in ("puddle", "box")) == front:
            PAINTERS[prop.kind](surface, prop, scene, scale)


def _tree(surface: pygame.Surface, prop: Prop, scene: Scene, s: float) -> None:
    k = prop.size * s
    base = scene.ground_at(prop.x) * s + 4 * s
    x = prop.x * s
    pygame.draw.rect(surface, TRUNK, (_r(x - 9 * k), _r(base - 90 * k), _r(18 * k), _r(90 * k)))
    for dx, dy, r, colour in ((-28, 100, 36, LEAVES_DARK), (28, 100, 36, LEAVES_DARK),
                              (0, 130, 46, LEAVES)):
        pygame.draw.circle(surface, colour, (_r(x + dx * k), _r(base - dy * k)), _r(r * k))


def _cloud(surface: pygame.Surface, prop: Prop, scene: Scene, s: float) -> None:
    k = prop.size * s
    x, y = prop.x * s, prop.y * s
    for dx, dy, r in ((-40, 6, 26), (0, -8, 36), (42, 4, 28), (20, 14, 24), (-18, 14, 24)):
        pygame.draw.circle(surface, CLOUD, (_r(x + dx * k), _r(y + dy * k)), _r(r * k))


def _flag(surface: pygame.Surface, prop: Prop, scene: Scene, s: float) -> None:
    k = prop.size * s
    base, x = scene.ground_at(prop.x) * s, prop.x * s
    top = base - 120 * k
    pygame.draw.line(surface, POLE, (_r(x), _r(base)), (_r(x), _r(top)), max(1, _r(5 * k)))
    pygame.draw.polygon(surface, FLAG, [(_r(x), _r(top)), (_r(x + 55 * k), _r(top + 18 * k)),
                                        (_r(x), _r(top + 36 * k))])
    pygame.draw.circle(surface, POLE, (_r(x), _r(top)), max(1, _r(5 * k)))


def _puddle(surface: pygame.Surface, prop: Prop, scene: Scene, s: float) -> None:
    y = scene.ground_at(prop.x) * s
    rect = pygame.Rect(_r((prop.x - prop.width / 2) * s), _r(y - 9 * s),
                       _r(prop.width * s), max(2, _r(22 * s)))
    pygame.draw.ellipse(surface, WATER, rect)
    pygame.draw.ellipse(surface, WATER_EDGE, rect, max(1, _r(3 * s)))


def _box(surface: pygame.Surface, prop: Prop, scene: Scene, s: float) -> None:
    x0, x1 = prop.span
    top = scene.ground_at(prop.x)            # the box is part of the solid ground
    rect = pygame.Rect(_r(x0 * s), _r(top * s), _r((x1 - x0) * s),
                       _r(prop.height * s) + _r(6 * s))
    pygame.draw.rect(surface, BOX, rect)
    pygame.draw.rect(surface, BOX_EDGE, rect, max(1, _r(4 * s)))
    pygame.draw.line(surface, BOX_EDGE, rect.topleft, rect.bottomright, max(1, _r(3 * s)))
    pygame.draw.line(surface, BOX_EDGE, rect.bottomleft, rect.topright, max(1, _r(3 * s)))


PAINTERS = {"tree": _tree, "cloud": _cloud, "flag": _flag, "puddle": _puddle, "box": _box}
