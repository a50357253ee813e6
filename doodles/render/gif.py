"""Animated GIF export, written frame by frame as it is painted, and PNG contact sheets.

GIF frame delays are whole hundredths of a second, so a GIF offers only the rates that
divide 100 cs evenly into frames a viewer shows smoothly: 10, 20 and 25 fps (`GIF_FPS`),
for `render` and `export` alike (a rate above 50 fps would be played at 2 cs a frame, the
floor, and last longer than the animation; one that does not divide 100 cs would jitter).

The file is streamed (issue 13): the header and one shared palette first, then each frame
as soon as it is painted, as the part of the picture that changed since the frame before
(disposal 1, "leave in place"), with its own graphic control extension (the last one
held LAST_HOLD_MS before the loop starts again); only the frame being written and the
one before it are in memory, whatever the length and size. Pillow
is used for its public GIF pieces only (GifImagePlugin.getheader for the header, getdata
for a frame's extension, descriptor and LZW data). The bytes go through the one atomic
writer (doodles/io/atomic.py): a failure leaves the old file and no temporary one.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import IO

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.io.atomic import atomic_writer
from doodles.render.draw import draw_character, draw_scene, draw_stroke
from doodles.render.export import export_session
from doodles.render.progress import Progress, tracked
from doodles.world.scene import Scene

GIF_FPS = (10, 20, 25)        # 100 cs / fps is a whole number of hundredths
GIF_SUFFIX = ".gif"
LOOP_FOREVER = 0              # NETSCAPE2.0 loop count: 0 plays the GIF over and over
DISPOSAL_KEEP = 1             # each frame stays; the next one draws only what changed
GCE = b"\x21\xf9\x04"         # a graphic control extension: 4 bytes, the delay at 2..3
LAST_HOLD_MS = 1000           # the last frame stays about a second before the GIF loops
HEAD_MARGIN_PX = 50           # a contact sheet's cell keeps this much above the top joint


class GifRateProblem(ValueError):
    """A frame rate a GIF cannot show exactly."""


def check_gif_fps(fps: float) -> int:
    """The rate as an int, or GifRateProblem saying which rates a GIF can have."""
    if fps not in GIF_FPS:
        offered = ", ".join(str(f) for f in GIF_FPS[:-1]) + f" or {GIF_FPS[-1]}"
        raise GifRateProblem(f"a GIF cannot play {fps:g} fps: its frame delays are hundredths "
                             f"of a second; use --fps {offered}")
    return int(fps)


class GifStream:
    """Writes P images that share one palette to an open binary file, one at a time."""

    def __init__(self, out: IO[bytes], delay_cs: int) -> None:
        self.out, self.delay_ms = out, delay_cs * 10
        self.previous: np.ndarray | None = None
        self.pending: list[bytes] | None = None   # the last frame's bytes, written when the
                                                  # next comes (or at close, held longer)
        self.count = 0

    def add(self, image) -> None:
        from PIL import GifImagePlugin
        pixels = np.asarray(image, dtype=np.uint8)
        if self.previous is None:
            header, _ = GifImagePlugin.getheader(image, None, {"loop": LOOP_FOREVER,
                                                               "duration": self.delay_ms})
            self._write(header)
            box = (0, 0, image.width, image.height)
        else:
            box = changed_box(self.previous, pixels)
        part = image if box == (0, 0, image.width, image.height) else image.crop(box)
        self._flush(self.delay_ms)
        self.pending = [bytes(chunk) for chunk in GifImagePlugin.getdata(
            part, box[:2], duration=self.delay_ms, disposal=DISPOSAL_KEEP)]   # bytes only:
        self.previous = pixels                                 # no image is kept alive
        self.count += 1

    def _flush(self, duration_ms: int) -> None:
        """Write the pending frame, shown duration_ms (its graphic control extension's delay)."""
        if self.pending is None:
            return
        chunks, self.pending = self.pending, None
        if duration_ms != self.delay_ms:
            for k, chunk in enumerate(chunks):
                at = chunk.find(GCE)
                if at >= 0:
                    delay = (max(duration_ms, 10) // 10).to_bytes(2, "little")
                    chunks[k] = chunk[:at + 4] + delay + chunk[at + 6:]
                    break
        self._write(chunks)

    def close(self, hold_ms: int | None = None) -> None:
        """The last frame (shown hold_ms before the GIF loops), then the trailer."""
        self._flush(self.delay_ms if hold_ms is None else max(hold_ms, self.delay_ms))
        self.out.write(b";")                                # the GIF trailer

    def _write(self, chunks: Iterable[bytes]) -> None:
        for chunk in chunks:
            self.out.write(chunk)


def changed_box(before: np.ndarray, after: np.ndarray) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) around the pixels that differ; one pixel if none do
    (a frame is still written, so the GIF has one frame per animation frame)."""
    changed = before != after
    rows, cols = np.flatnonzero(changed.any(axis=1)), np.flatnonzero(changed.any(axis=0))
    if rows.size == 0:
        return 0, 0, 1, 1
    return int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1


def write_gif(pictures, out_path: str | Path, fps: float,
              progress: Progress | None = None) -> int:
    """Stream pictures (doodles/render/pictures.py) into a looping GIF; the frame count."""
    fps = check_gif_fps(fps)
    if pictures.count == 0:
        raise ValueError("no frames to write")
    with atomic_writer(out_path, binary=True) as out:
        stream = GifStream(out, 100 // fps)
        for image in tracked(pictures.indexed(), pictures.count, progress):
            stream.add(image)
        stream.close(LAST_HOLD_MS)
    return stream.count


def render_gif(session, out_path: str | Path, fps: float = 25, size: tuple[int, int] = (960, 540),
               progress: Progress | None = None) -> int:
    """The session's scene, doodle and character as an animated GIF (a `mode: 3d` session
    in 3D, through its camera); the frame count. The same path as `export NAME.gif`."""
    return export_session(session, out_path, fps, size, progress, only=GIF_SUFFIX).frames


def paste_cell(sheet: pygame.Surface, full: pygame.Surface, i: int, size: tuple[int, int],
               frame, character: Character, scene: Scene, strokes: Sequence) -> None:
    """Paint one frame on `full` (the scene's size) and paste the part around the
    character into cell i of a contact sheet, with a line at the cell's left edge."""
    w, h = size
    draw_scene(full, scene)
    for stroke in strokes:
        draw_stroke(full, stroke)
    draw_character(full, frame.joints, character)
    cx = int(frame.joints["pelvis"][0]) - w // 2
    # the ground near the cell's foot, unless the character flies higher than the cell
    # reaches: then the cell follows it up (its head and a margin in view)
    top = min(y for _, y in frame.joints.values()) - HEAD_MARGIN_PX
    cy = int(min(scene.ground_at(frame.joints["pelvis"][0]) + 30 - h, top))
    sheet.blit(full, (i * w, 0), pygame.Rect(cx, cy, w, h))
    pygame.draw.line(sheet, (0, 0, 0), (i * w, 0), (i * w, sheet.get_height()))


def contact_sheet(frames: Sequence, character: Character, scene: Scene, out_path: str | Path,
                  count: int = 10, size: tuple[int, int] = (260, 330),
                  strokes: Sequence = ()) -> Path:
    """Frames side by side in one PNG, each cropped around the character (for reviews)."""
    picks = [frames[round(i * (len(frames) - 1) / max(count - 1, 1))] for i in range(count)]
    w, h = size
    sheet = pygame.Surface((w * len(picks), h))
    full = pygame.Surface((scene.width, scene.height))
    for i, frame in enumerate(picks):
        paste_cell(sheet, full, i, size, frame, character, scene, strokes)
    with atomic_writer(out_path, binary=True) as out:
        pygame.image.save(sheet, out, "sheet.png")
    return Path(out_path)
