"""A session's animation as pictures, frame after frame, in 2D or in 3D (GIF and MP4).

Both exporters of pictures take a `Pictures`: how many frames, their size, and two ways to
have them one at a time, never all at once (issue 13: memory stays flat whatever the
length and size): `indexed()` as Pillow "P" images sharing one palette (GIF), `rgb()` as
raw RGB bytes (MP4). A `mode: 3d` session is drawn as the 3D stage shows it, through the
camera its strokes were drawn under (thesis chapter 5); a 2D one as the 2D stage does:
the doodle in the app's colours and markers, and every character of the scene (issue 18),
each performing the strokes that drive it, with its ring and tag. (A 3D session plays
its first character, as the 3D stage does.)

2D frames need no quantising: every colour the painter draws is an entry of a fixed
palette (doodles/render/frames.py). The 3D picture has the perspective grid's shading and
the pale far limbs, so each of its frames is quantised by Pillow onto the palette of the
first one: the same colours in every frame.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import pygame

from doodles.character.model import Character
from doodles.render import draw3d
from doodles.render.export import cast_frames, stroke_gestures
from doodles.render.frames import FramePainter, rgb_bytes, rgb_surface, scene_palette
from doodles.world.camera import Camera
from doodles.world.scene import Scene

if TYPE_CHECKING:                # a type only: render takes frames, it does not simulate
    from doodles.world.perform3d import Result3D

GIF_COLOURS_3D = 64       # the first 3D frame's adaptive palette, shared by all the others


@dataclass
class Pictures2D:
    """The 2D scene, the doodle and the characters at each of their frames (one list of
    frames per character; one that ends first stands as it ended)."""

    frames: Sequence                 # the first character's
    character: Character
    scene: Scene
    strokes: Sequence
    size: tuple[int, int]
    gestures: Sequence[Sequence] = ()            # per stroke: its doodles, the app's colours
    others: Sequence[tuple[Sequence, Character]] = ()   # the 2nd, 3rd... characters' frames
    names: Sequence[str] = ()

    @property
    def count(self) -> int:
        return max([len(self.frames), *(len(frames) for frames, _ in self.others)])

    def _painter(self, palette=None) -> FramePainter:
        return FramePainter([self.character, *(c for _, c in self.others)], self.scene,
                            self.strokes, self.size, palette, self.gestures, self.names)

    def _joints(self) -> Iterator:
        casts = [self.frames, *(frames for frames, _ in self.others)]
        for k in range(self.count):
            joints = [frames[min(k, len(frames) - 1)].joints for frames in casts]
            yield joints[0] if len(joints) == 1 else joints

    def indexed(self) -> Iterator:
        from PIL import Image
        palette = scene_palette([self.character, *(c for _, c in self.others)], self.scene)
        flat = [c for colour in palette for c in colour]
        painter = self._painter(palette)
        for joints in self._joints():
            painter.paint(joints)
            image = Image.frombytes("P", self.size, painter.tobytes())
            image.putpalette(flat)
            yield image

    def rgb(self) -> Iterator[bytes]:
        painter = self._painter()
        for joints in self._joints():
            painter.paint(joints)
            yield painter.tobytes()


@dataclass
class Pictures3D:
    """The ground in perspective, the doodles in their planes Q, the character over them."""

    result: Result3D
    character: Character
    camera: Camera
    scene: Scene
    size: tuple[int, int]

    @property
    def count(self) -> int:
        return len(self.result.frames)

    def _surfaces(self) -> Iterator[pygame.Surface]:
        scale = min(self.size[0] / self.scene.width, self.size[1] / self.scene.height)
        background = rgb_surface(self.size)       # its memory is the frame's RGB bytes
        draw3d.draw_ground(background, self.camera, scale)
        for plan in self.result.plans:
            draw3d.draw_path(background, self.camera, plan.mapped.world_path(), scale)
        surface = background.copy()
        for frame in self.result.frames:
            surface.blit(background, (0, 0))
            draw3d.draw_character_3d(surface, self.camera, frame.joints, self.character, scale)
            yield surface

    def indexed(self) -> Iterator:
        from PIL import Image
        first = None
        for rgb in self.rgb():
            image = Image.frombytes("RGB", self.size, rgb)
            if first is None:
                first = image.quantize(GIF_COLOURS_3D, dither=Image.Dither.NONE)
                yield first
            else:
                yield image.quantize(palette=first, dither=Image.Dither.NONE)

    def rgb(self) -> Iterator[bytes]:
        for surface in self._surfaces():
            yield rgb_bytes(surface)


def session_pictures(session, fps: float, size: tuple[int, int]) -> Pictures2D | Pictures3D:
    """The session performed (analysis and synthesis done here) and ready to be painted."""
    if getattr(session, "mode", "2d") == "3d":
        from doodles.io.character import read_character as load
        from doodles.services.scene import scene_for
        from doodles.world.camera import Camera
        from doodles.world.perform3d import simulate_3d
        scene = scene_for(session.level, session.character)
        character = load(session.character)
        camera = Camera.from_json(session.camera, scene.width, scene.height)
        result = simulate_3d(session.strokes, character, scene, camera, fps)
        return Pictures3D(result, character, camera, scene, size)
    parts = cast_frames(session, fps)
    first = parts[0]
    return Pictures2D(first.frames, first.character, first.scene, session.strokes, size,
                      stroke_gestures(parts, len(session.strokes)),
                      [(part.frames, part.character) for part in parts[1:]],
                      [part.name for part in parts])
