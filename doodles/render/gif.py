"""Animated GIF export (Pillow) and PNG contact sheets, all without a window.

GIF frame delays are whole hundredths of a second, so the export offers only the rates
that divide 100 cs evenly into frames a viewer shows smoothly: 10, 20 and 25 fps
(`GIF_FPS`). Frames are painted onto 8-bit Surfaces with one fixed palette built from the
scene's and the character's colours (doodles/render/frames.py): no quantising, no
dithering, the same palette in every frame. `render_gif` (the older `main.py render`)
still takes any rate and spreads the rounding error so the GIF lasts as long as the
animation.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import pygame

from doodles.character.model import Character
from doodles.render.draw import draw_character, draw_scene, draw_stroke
from doodles.render.frames import FramePainter, scene_palette
from doodles.render.progress import Progress, tracked
from doodles.world.scene import Scene

GIF_FPS = (10, 20, 25)        # 100 cs / fps is a whole number of hundredths


class GifRateProblem(ValueError):
    """A frame rate a GIF cannot show exactly."""


def check_gif_fps(fps: float) -> int:
    """The rate as an int, or GifRateProblem saying which rates a GIF can have."""
    if fps not in GIF_FPS:
        offered = ", ".join(str(f) for f in GIF_FPS[:-1]) + f" or {GIF_FPS[-1]}"
        raise GifRateProblem(f"a GIF cannot play {fps:g} fps: its frame delays are hundredths "
                             f"of a second; use --fps {offered}")
    return int(fps)


def frame_surfaces(frames: Sequence, character: Character, scene: Scene,
                   strokes: Sequence[Sequence[Sequence[float]]], size: tuple[int, int]):
    """One Surface per frame: scene, the doodle, the character (the same Surface reused)."""
    painter = FramePainter(character, scene, strokes, size)
    for frame in frames:
        yield painter.paint(frame.joints)


def _delays_cs(count: int, fps: float) -> list[int]:
    out, acc = [], 0.0
    for k in range(count):
        target = round((k + 1) * 100.0 / fps)
        out.append(max(2, int(target - acc)))
        acc = target
    return out


def gif_images(frames: Sequence, character: Character, scene: Scene, strokes: Sequence,
               size: tuple[int, int], progress: Progress | None = None) -> list:
    """The frames as Pillow "P" images sharing the fixed palette (drawing is 0..90 %)."""
    from PIL import Image
    palette = scene_palette(character, scene)
    flat = [c for colour in palette for c in colour]
    painter = FramePainter(character, scene, strokes, size, palette)
    images = []
    for frame in tracked(frames, len(frames), progress, 0.0, 0.9):
        painter.paint(frame.joints)
        image = Image.frombytes("P", size, painter.tobytes())
        image.putpalette(flat)
        images.append(image)
    return images


def save_gif(images: Sequence, out_path: str | Path, delays_cs: Sequence[int]) -> int:
    """Save P images as a looping GIF (atomically); returns the number of frames."""
    if not images:
        raise ValueError("no frames to write")
    out_path = Path(out_path)
    tmp = out_path.with_name(out_path.name + ".part")
    try:
        # optimize=False: the palette is already minimal, and Pillow's pass costs ~3 ms a frame
        images[0].save(tmp, format="GIF", save_all=True, append_images=list(images[1:]),
                       loop=0, duration=[d * 10 for d in delays_cs], disposal=1,
                       optimize=False)
        os.replace(tmp, out_path)
    finally:
        tmp.unlink(missing_ok=True)
    return len(images)


def write_gif_frames(frames: Sequence, character: Character, scene: Scene, strokes: Sequence,
                     out_path: str | Path, fps: float, size: tuple[int, int] = (960, 540),
                     progress: Progress | None = None) -> int:
    """`main.py export NAME.gif`: fps must be one of GIF_FPS; returns the frame count."""
    fps = check_gif_fps(fps)
    images = gif_images(frames, character, scene, strokes, size, progress)
    count = save_gif(images, out_path, [100 // fps] * len(images))
    if progress is not None:
        progress(1.0)
    return count


def render_gif(session, out_path: str | Path, fps: float = 25, size: tuple[int, int] = (960, 540),
               progress: Progress | None = None) -> int:
    """`main.py render`: the session's scene, doodle and character as an animated GIF
    (a `mode: 3d` session in 3D, through its camera: doodles/render/gif3d.py)."""
    if getattr(session, "mode", "2d") == "3d":
        from doodles.render.gif3d import render_gif_3d
        return render_gif_3d(session, out_path, fps, size, progress)
    from doodles.render.export import session_frames
    frames, character, scene = session_frames(session, fps)
    images = gif_images(frames, character, scene, session.strokes, size, progress)
    count = save_gif(images, out_path, _delays_cs(len(images), fps))
    if progress is not None:
        progress(1.0)
    return count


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
