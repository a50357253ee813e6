"""MP4 export through imageio-ffmpeg, an optional extra (`python -m pip install -e '.[mp4]'`).

H.264 in yuv420p, which every phone and browser plays; that format needs even sides, so
an odd width or height is painted one pixel larger (the scene is scaled to fit as usual).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from doodles.character.model import Character
from doodles.render.frames import FramePainter
from doodles.render.progress import Progress, tracked
from doodles.world.scene import Scene

INSTALL_HINT = "MP4 export needs imageio-ffmpeg: python -m pip install -e '.[mp4]'"
QUALITY = 7                 # imageio-ffmpeg's 0-10 scale; 7 keeps thin lines crisp


class Mp4Unavailable(RuntimeError):
    """imageio-ffmpeg is not installed; the message says how to add it."""


def imageio_ffmpeg():
    try:
        import imageio_ffmpeg as module
    except ModuleNotFoundError:
        raise Mp4Unavailable(INSTALL_HINT) from None
    return module


def write_mp4_frames(frames: Sequence, character: Character, scene: Scene, strokes: Sequence,
                     out_path: str | Path, fps: float, size: tuple[int, int] = (960, 540),
                     progress: Progress | None = None) -> int:
    """Encode the frames as an H.264 MP4 (atomically); returns the frame count."""
    ffmpeg = imageio_ffmpeg()
    if not frames:
        raise ValueError("no frames to write")
    out_path = Path(out_path)
    tmp = out_path.with_name(out_path.name + ".part.mp4")     # ffmpeg picks the muxer by suffix
    size = (size[0] + size[0] % 2, size[1] + size[1] % 2)
    painter = FramePainter(character, scene, strokes, size)
    writer = ffmpeg.write_frames(str(tmp), size, fps=fps, quality=QUALITY, codec="libx264",
                                 macro_block_size=2, ffmpeg_log_level="error")
    try:
        writer.send(None)                                   # start ffmpeg
        for frame in tracked(frames, len(frames), progress, 0.0, 0.98):
            painter.paint(frame.joints)
            writer.send(painter.tobytes())
        writer.close()
        os.replace(tmp, out_path)
    finally:
        writer.close()
        tmp.unlink(missing_ok=True)
    if progress is not None:
        progress(1.0)
    return len(frames)


def mp4_frame_count(path: str | Path) -> int:
    """How many frames an MP4 holds, as ffmpeg counts them (for tests and checks)."""
    return imageio_ffmpeg().count_frames_and_secs(str(path))[0]
