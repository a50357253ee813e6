"""Painting export frames fast: the static background drawn once, the character per frame.

The scene and the whole doodle do not change during an export, so they are drawn once
onto a background Surface; each frame is a blit of it plus the character (issue 7: a
10-second doodle exports in well under 10 s). For GIF the surfaces are 8-bit with a fixed
palette built from the scene's and the character's colours: every colour drawn is exactly
a palette entry (pygame draws without anti-aliasing), so no quantising or dithering is
needed and every frame shares one palette.
"""

from __future__ import annotations

from collections.abc import Sequence

import pygame

from doodles.character.model import Character
from doodles.render.draw import (
    GROUND,
    GROUND_EDGE,
    INK,
    SKY,
    draw_character,
    draw_scene,
    draw_stroke,
    edge_colour,
)
from doodles.render.props import PROP_COLOURS
from doodles.world.scene import Scene


def scene_palette(character: Character, scene: Scene | None = None) -> list[tuple[int, int, int]]:
    """Every colour an export frame can contain, each once (sky, ground, ink, figure, the
    level's sky, ground and props)."""
    colours = [SKY, GROUND, GROUND_EDGE, INK,
               tuple(character.drawing["colour"]), tuple(character.drawing["far_colour"]),
               *PROP_COLOURS]
    if scene is not None:
        colours += [scene.sky, scene.ground_colour, edge_colour(scene.ground_colour)]
    unique: list[tuple[int, int, int]] = []
    for colour in colours:
        r, g, b = (int(c) for c in colour[:3])
        rgb = (r, g, b)
        if rgb not in unique:
            unique.append(rgb)
    return unique


class FramePainter:
    """Draws frame after frame onto one Surface (8-bit with `palette`, else 24-bit RGB)."""

    def __init__(self, character: Character, scene: Scene,
                 strokes: Sequence[Sequence[Sequence[float]]], size: tuple[int, int],
                 palette: Sequence[tuple[int, int, int]] | None = None) -> None:
        self.character = character
        self.scale = min(size[0] / scene.width, size[1] / scene.height)
        self.palette = list(palette) if palette is not None else None
        self.background = self._surface(size)
        draw_scene(self.background, scene, self.scale)
        for stroke in strokes:
            draw_stroke(self.background, stroke, self.scale)
        self.surface = self._surface(size)

    def _surface(self, size: tuple[int, int]) -> pygame.Surface:
        if self.palette is None:
            return pygame.Surface(size, 0, 24)
        surface = pygame.Surface(size, 0, 8)
        # the unused entries repeat the first colour, so none of them is ever picked
        surface.set_palette(self.palette + [self.palette[0]] * (256 - len(self.palette)))
        return surface

    def paint(self, joints) -> pygame.Surface:
        """The background and the character at these joints (screen px of the scene)."""
        self.surface.blit(self.background, (0, 0))
        draw_character(self.surface, joints, self.character, self.scale)
        return self.surface

    def tobytes(self) -> bytes:
        """The current frame's pixels: palette indices (8-bit) or RGB triples."""
        return pygame.image.tobytes(self.surface, "P" if self.palette is not None else "RGB")
