"""`main.py render` of a `mode: 3d` session: the ground in perspective, the doodles in
their planes Q and the character moving over them, as the 3D stage shows them (issue 6).

The session's own camera (the one its strokes were drawn under) frames the picture, scaled
to the GIF's size. Unlike the 2D frames (doodles/render/frames.py) the 3D picture has
shading from the perspective grid and the pale far limbs, so each frame is quantised by
Pillow onto the palette of the first one: the same colours in every frame.
"""

from __future__ import annotations

from pathlib import Path

import pygame

from doodles.render import draw3d
from doodles.render.gif import _delays_cs, save_gif
from doodles.render.progress import Progress, tracked

GIF_COLOURS = 64          # the first frame's adaptive palette, shared by all the others


def render_gif_3d(session, out_path: str | Path, fps: float, size: tuple[int, int],
                  progress: Progress | None = None) -> int:
    """Simulate the session in 3D and write its GIF (as render_gif does the 2D one)."""
    from PIL import Image

    from doodles.character.model import load
    from doodles.motion.sim3d import simulate_3d
    from doodles.world.build import scene_for
    from doodles.world.camera import Camera

    scene = scene_for(session.level, session.character)
    character = load(session.character)
    camera = Camera.from_json(session.camera, scene.width, scene.height)
    result = simulate_3d(session.strokes, character, scene, camera, fps)
    scale = min(size[0] / scene.width, size[1] / scene.height)
    background = pygame.Surface(size)
    draw3d.draw_ground(background, camera, scale)
    for plan in result.plans:
        draw3d.draw_path(background, camera, plan.mapped.world_path(), scale)
    surface = background.copy()
    images, palette = [], None
    for frame in tracked(result.frames, len(result.frames), progress, 0.0, 0.9):
        surface.blit(background, (0, 0))
        draw3d.draw_character_3d(surface, camera, frame.joints, character, scale)
        rgb = Image.frombytes("RGB", size, pygame.image.tobytes(surface, "RGB"))
        if palette is None:
            palette = rgb.quantize(GIF_COLOURS, dither=Image.Dither.NONE)
            images.append(palette)
        else:
            images.append(rgb.quantize(palette=palette, dither=Image.Dither.NONE))
    count = save_gif(images, out_path, _delays_cs(len(images), fps))
    if progress is not None:
        progress(1.0)
    return count
