"""Animated GIF export (Pillow) and PNG contact sheets, all without a window.

GIF frame delays are in hundredths of a second, so 25 fps (4 cs) is exact; other rates
spread the rounding error so the GIF's total length matches the animation.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import pygame

from doodles.character.model import Character
from doodles.render.draw import draw_character, draw_scene, draw_stroke
from doodles.world.scene import Scene


def _surface_image(surface: pygame.Surface):
    from PIL import Image
    return Image.frombytes("RGB", surface.get_size(), pygame.image.tobytes(surface, "RGB"))


def frame_surfaces(frames: Sequence, character: Character, scene: Scene,
                   strokes: Sequence[Sequence[Sequence[float]]], size: tuple[int, int]):
    """One Surface per frame: scene, the doodle so far, the character."""
    scale = min(size[0] / scene.width, size[1] / scene.height)
    for frame in frames:
        surface = pygame.Surface(size)
        draw_scene(surface, scene, scale)
        for stroke in strokes:
            draw_stroke(surface, stroke, scale)
        draw_character(surface, frame.joints, character, scale)
        yield surface


def _delays_cs(count: int, fps: float) -> list[int]:
    out, acc = [], 0.0
    for k in range(count):
        target = round((k + 1) * 100.0 / fps)
        out.append(max(2, int(target - acc)))
        acc = target
    return out


def write_gif(surfaces, out_path: str | Path, fps: float) -> int:
    """Save the surfaces as a looping GIF; returns the number of frames written."""
    images = [_surface_image(s).quantize(colors=64) for s in surfaces]
    if not images:
        raise ValueError("no frames to write")
    out_path = Path(out_path)
    tmp = out_path.with_name(out_path.name + ".part")
    images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:], loop=0,
                   duration=[d * 10 for d in _delays_cs(len(images), fps)], disposal=1)
    os.replace(tmp, out_path)
    return len(images)


def render_gif(session, out_path: str | Path, fps: float = 25, size: tuple[int, int] = (960, 540)) -> int:
    """`main.py render`: the session's scene, doodle and character as an animated GIF."""
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.motion.simulate import simulate_motions
    from doodles.pipeline import analyze
    from doodles.world.build import scene_for
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character))
    motions = analyze(session.strokes, scene).motions
    frames = simulate_motions(motions, character, scene, fps)
    return write_gif(frame_surfaces(frames, character, scene, session.strokes, size), out_path, fps)


def contact_sheet(frames: Sequence, character: Character, scene: Scene, out_path: str | Path,
                  count: int = 10, size: tuple[int, int] = (260, 330),
                  strokes: Sequence = ()) -> Path:
    """Frames side by side in one PNG, each cropped around the character (for reviews)."""
    picks = [frames[round(i * (len(frames) - 1) / max(count - 1, 1))] for i in range(count)]
    w, h = size
    sheet = pygame.Surface((w * len(picks), h))
    full = pygame.Surface((scene.width, scene.height))
    for i, frame in enumerate(picks):
        draw_scene(full, scene)
        for stroke in strokes:
            draw_stroke(full, stroke)
        draw_character(full, frame.joints, character)
        cx = int(frame.joints["pelvis"][0]) - w // 2
        cy = int(scene.ground_at(frame.joints["pelvis"][0])) + 30 - h
        sheet.blit(full, (i * w, 0), pygame.Rect(cx, cy, w, h))
        pygame.draw.line(sheet, (0, 0, 0), (i * w, 0), (i * w, h))
    pygame.image.save(sheet, str(out_path))
    return Path(out_path)
