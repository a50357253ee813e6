"""Painting export frames fast: the static background drawn once, the character per frame.

The scene and the whole doodle do not change during an export, so they are drawn once
onto a background Surface; each frame is a blit of it plus the character (issue 7: a
10-second doodle exports in well under 10 s). For GIF the surfaces are 8-bit with a fixed
palette built from the scene's and the character's colours: every colour drawn is exactly
a palette entry (pygame draws without anti-aliasing), so no quantising or dithering is
needed and every frame shares one palette. For MP4 the surfaces are 24-bit with their bytes
in R, G, B order (RGB_MASKS), so a frame's pixels are the surface's own memory, copied as it
is: pygame's tobytes(surface, "RGB") converts pixel by pixel, ~4.8 ms a 960x540 frame on
this VM (0.7 s of the 3.8 s CPU that a 198-frame MP4 export took), the copy ~0.3 ms.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping, Sequence

import pygame

from doodles.character.model import Character
from doodles.render.doodle import (
    CAST_COLOURS,
    doodle_colours,
    draw_doodle,
    draw_ring,
    draw_tag,
    feet_of,
)
from doodles.render.draw import (
    GROUND,
    GROUND_EDGE,
    SKY,
    draw_character,
    draw_scene,
    edge_colour,
)
from doodles.render.props import PROP_COLOURS
from doodles.world.scene import Scene

Joints = Mapping[str, Sequence[float]]
# A 24-bit pixel's R, G and B masks whose little- or big-endian bytes lie R, G, B in memory.
RGB_MASKS = ((0x0000FF, 0x00FF00, 0xFF0000, 0) if sys.byteorder == "little"
             else (0xFF0000, 0x00FF00, 0x0000FF, 0))


def _cast(characters: Character | Sequence[Character]) -> list[Character]:
    return [characters] if isinstance(characters, Character) else list(characters)


def scene_palette(characters: Character | Sequence[Character],
                  scene: Scene | None = None) -> list[tuple[int, int, int]]:
    """Every colour an export frame can contain, each once (sky, ground, the doodle's ink
    and gesture colours, each figure's, the rings and tags, the level's sky, ground and
    props)."""
    colours = [SKY, GROUND, GROUND_EDGE, *doodle_colours(), *PROP_COLOURS]
    for character in _cast(characters):
        colours += [tuple(character.drawing["colour"]), tuple(character.drawing["far_colour"])]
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
    """Draws frame after frame onto one Surface (8-bit with `palette`, else 24-bit RGB,
    its bytes in R, G, B order).

    The doodle is drawn as the app shows it (doodles/render/doodle.py: each gesture in its
    colour with its marker; gestures[i] are stroke i's). Several characters (issue 18):
    each is drawn every frame, with its ring and name tag in its colour."""

    def __init__(self, characters: Character | Sequence[Character], scene: Scene,
                 strokes: Sequence[Sequence[Sequence[float]]], size: tuple[int, int],
                 palette: Sequence[tuple[int, int, int]] | None = None,
                 gestures: Sequence[Sequence] = (), names: Sequence[str] = ()) -> None:
        self.characters = _cast(characters)
        self.character = self.characters[0]
        self.names = list(names)
        self.scale = min(size[0] / scene.width, size[1] / scene.height)
        self.palette = list(palette) if palette is not None else None
        self.background = self._surface(size)
        draw_scene(self.background, scene, self.scale)
        for i, stroke in enumerate(strokes):
            draw_doodle(self.background, stroke, gestures[i] if i < len(gestures) else (),
                        self.scale)
        self.font = None
        if len(self.characters) > 1:
            if not pygame.font.get_init():
                pygame.font.init()
            self.font = pygame.font.Font(None, max(12, round(26 * self.scale)))
        self.surface = self._surface(size)

    def _surface(self, size: tuple[int, int]) -> pygame.Surface:
        if self.palette is None:
            return rgb_surface(size)
        surface = pygame.Surface(size, 0, 8)
        # the unused entries repeat the first colour, so none of them is ever picked
        surface.set_palette(self.palette + [self.palette[0]] * (256 - len(self.palette)))
        return surface

    def paint(self, joints: Joints | Sequence[Joints]) -> pygame.Surface:
        """The background and the characters at these joints (screen px of the scene): one
        mapping for one character, or one per character."""
        cast = [joints] if isinstance(joints, Mapping) else list(joints)
        self.surface.blit(self.background, (0, 0))
        several = self.font is not None
        for i, (these, character) in enumerate(zip(cast, self.characters)):
            if several:
                draw_ring(self.surface, feet_of(these), CAST_COLOURS[i % 4], self.scale)
            draw_character(self.surface, these, character, self.scale)
        if self.font is not None:
            for i, these in enumerate(cast):
                name = self.names[i] if i < len(self.names) else ""
                draw_tag(self.surface, these, f"{i + 1} {name}".strip(), CAST_COLOURS[i % 4],
                         self.scale, self.font, smooth=self.palette is None)
        return self.surface

    def tobytes(self) -> bytes:
        """The current frame's pixels: palette indices (8-bit) or RGB triples."""
        if self.palette is not None:
            return pygame.image.tobytes(self.surface, "P")     # a copy of its memory
        return rgb_bytes(self.surface)


def rgb_surface(size: tuple[int, int]) -> pygame.Surface:
    """A 24-bit surface whose memory holds each pixel's R, G, B bytes in that order."""
    return pygame.Surface(size, 0, 24, RGB_MASKS)


def rgb_bytes(surface: pygame.Surface) -> bytes:
    """The pixels of an rgb_surface as RGB triples, row after row: what
    pygame.image.tobytes(surface, "RGB") gives, byte for byte, copied from the surface's
    memory rather than converted pixel by pixel (a row's padding to 4 bytes left out).
    Any other surface is converted by pygame."""
    if surface.get_bytesize() != 3 or surface.get_masks() != RGB_MASKS:
        return pygame.image.tobytes(surface, "RGB")
    width, height = surface.get_size()
    row = 3 * width
    view = surface.get_buffer()      # locks the surface until it is let go, below
    try:
        data = view.raw
    finally:
        del view
    pitch = surface.get_pitch()
    if pitch == row:
        return data
    return b"".join(data[y * pitch:y * pitch + row] for y in range(height))
