"""MP4 export through imageio-ffmpeg, an optional extra (`python -m pip install -e '.[mp4]'`).

H.264 in yuv420p, which every phone and browser plays; that format needs even sides, so
an odd width or height is painted one pixel larger (the scene is scaled to fit as usual).

ffmpeg writes a path of its own, so the file cannot go through atomic_writer's open file;
it gets the same care by hand (issue 13): checked writable first, written to a temporary
name beside the target (doodles.io.atomic.temp_path_for, so a kill -9's leftover is
cleaned later), given the old file's mode, fsynced and renamed over the target; any
failure removes the temporary file and is one line naming the target, never ffmpeg's
several lines about the temporary one.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
from pathlib import Path

from doodles.io.atomic import NEW_FILE_MODE, WriteProblem, check_writable, temp_path_for
from doodles.render.progress import Progress, tracked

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


def even_size(size: tuple[int, int]) -> tuple[int, int]:
    return size[0] + size[0] % 2, size[1] + size[1] % 2


def write_mp4(pictures, out_path: str | Path, fps: float,
              progress: Progress | None = None) -> int:
    """Encode pictures (doodles/render/pictures.py) as an H.264 MP4; the frame count."""
    ffmpeg = imageio_ffmpeg()
    if pictures.count == 0:
        raise ValueError("no frames to write")
    real = check_writable(out_path)
    pictures.size = even_size(pictures.size)
    temp = temp_path_for(real, ".mp4")                 # ffmpeg picks the muxer by suffix
    try:
        writer = ffmpeg.write_frames(str(temp), pictures.size, fps=fps, quality=QUALITY,
                                     codec="libx264", macro_block_size=2,
                                     ffmpeg_log_level="error")
        try:
            writer.send(None)                                   # start ffmpeg
            for rgb in tracked(pictures.rgb(), pictures.count, progress):
                writer.send(rgb)
        finally:
            writer.close()
        _finish(temp, real)
    except (OSError, RuntimeError) as exc:
        raise WriteProblem(str(out_path), f"cannot be saved ({_reason(exc, temp, real)})") \
            from None
    finally:
        with contextlib.suppress(OSError):
            temp.unlink()
    return pictures.count


def _finish(temp: Path, real: Path) -> None:
    """The old file's mode (or the umask's for a new one), on disk, then in its place."""
    try:
        mode = stat.S_IMODE(os.stat(real).st_mode)
    except OSError:
        mode = NEW_FILE_MODE
    os.chmod(temp, mode)
    fd = os.open(temp, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(temp, real)


def _reason(exc: BaseException, temp: Path, real: Path) -> str:
    """ffmpeg's last words in one line, about the target rather than the temporary file."""
    text = str(exc).replace(str(temp), str(real))
    if "No space left" in text or getattr(exc, "errno", None) == errno.ENOSPC:
        return "the disk is full"
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    last = lines[-1] if lines else type(exc).__name__
    return f"the video encoder stopped: {last[:160]}"


def mp4_frame_count(path: str | Path) -> int:
    """How many frames an MP4 holds, as ffmpeg counts them (for tests and checks)."""
    return imageio_ffmpeg().count_frames_and_secs(str(path))[0]
