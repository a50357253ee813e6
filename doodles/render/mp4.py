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
import subprocess
import tempfile
from fractions import Fraction
from pathlib import Path

from doodles.io.atomic import NEW_FILE_MODE, WriteProblem, check_writable, temp_path_for
from doodles.render.progress import Progress, tracked

INSTALL_HINT = "MP4 export needs imageio-ffmpeg: python -m pip install -e '.[mp4]'"
CRF = 15                    # x264's constant rate factor (0-51, lower is better): thin lines
                            # stay crisp (imageio-ffmpeg's quality 7)
PRESET = "veryfast"         # x264's speed: flat colours and thin lines compress well anyway;
                            # the default ("medium") cost 2-3x the CPU for a smaller file,
                            # and a 3D export's encoding went past the 5 s a bad file may take


class Mp4Unavailable(RuntimeError):
    """imageio-ffmpeg is not installed; the message says how to add it."""


class Mp4Problem(RuntimeError):
    """ffmpeg failed; the text is what it said."""


def imageio_ffmpeg():
    try:
        import imageio_ffmpeg as module
    except ModuleNotFoundError:
        raise Mp4Unavailable(INSTALL_HINT) from None
    return module


def even_size(size: tuple[int, int]) -> tuple[int, int]:
    return size[0] + size[0] % 2, size[1] + size[1] % 2


def encoder_command(ffmpeg_exe: str, size: tuple[int, int], fps: float, path: Path) -> list[str]:
    """ffmpeg reading raw RGB frames on stdin, writing H.264 in yuv420p to path."""
    return [ffmpeg_exe, "-y", "-f", "rawvideo", "-vcodec", "rawvideo",
            "-s", f"{size[0]}x{size[1]}", "-pix_fmt", "rgb24",
            "-r", str(Fraction(fps).limit_denominator()), "-i", "-", "-an",
            "-vcodec", "libx264", "-preset", PRESET, "-pix_fmt", "yuv420p", "-crf", str(CRF),
            "-v", "error", str(path)]


def write_mp4(pictures, out_path: str | Path, fps: float,
              progress: Progress | None = None) -> int:
    """Encode pictures (doodles/render/pictures.py) as an H.264 MP4; the frame count.

    ffmpeg is run here rather than through imageio-ffmpeg's write_frames, which neither
    checks ffmpeg's exit status (a full disk gave a torn file and "wrote") nor keeps its
    messages off the terminal; here they are kept, and the last one becomes the reason."""
    ffmpeg = imageio_ffmpeg()
    if pictures.count == 0:
        raise ValueError("no frames to write")
    real = check_writable(out_path)
    pictures.size = even_size(pictures.size)
    temp = temp_path_for(real, ".mp4")                 # ffmpeg picks the muxer by suffix
    try:
        with tempfile.TemporaryFile() as messages:
            encoder = subprocess.Popen(
                encoder_command(ffmpeg.get_ffmpeg_exe(), pictures.size, fps, temp),
                stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=messages)
            assert encoder.stdin is not None              # stdin=PIPE
            try:
                for rgb in tracked(pictures.rgb(), pictures.count, progress):
                    encoder.stdin.write(rgb)
                encoder.stdin.close()
            except BrokenPipeError:
                pass                                   # ffmpeg stopped: its words say why
            finally:
                if not encoder.stdin.closed:           # a failure on either side: stop it
                    encoder.kill()
                    with contextlib.suppress(OSError):
                        encoder.stdin.close()
                status = encoder.wait()
            if status != 0:
                messages.seek(0)
                words = messages.read().decode("utf-8", "replace")
                raise Mp4Problem(words or f"ffmpeg exited with status {status}")
        _finish(temp, real)
    except (OSError, Mp4Problem) as exc:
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
    text = str(exc).replace(str(temp), str(real)).replace(temp.name, real.name)
    if "No space left" in text or getattr(exc, "errno", None) == errno.ENOSPC:
        return "the disk is full"
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    last = lines[-1] if lines else type(exc).__name__
    return f"the video encoder stopped: {last[:160]}"


def mp4_frame_count(path: str | Path) -> int:
    """How many frames an MP4 holds, as ffmpeg counts them (for tests and checks)."""
    return imageio_ffmpeg().count_frames_and_secs(str(path))[0]
