"""The one way this program writes a file: whole or not at all (issue 13).

Every file we write (sessions, the autosave, characters, GIF, MP4, BVH) goes through
`atomic_writer`: the bytes go to a temporary file in the target's own folder, are flushed
and fsynced, and the temporary file is renamed over the target with os.replace, which is
atomic on POSIX and Windows. A failure at any point (a full disk, a read-only folder, an
exception in the code producing the bytes) removes the temporary file and leaves the old
target exactly as it was; a `kill -9` can leave only a temporary file, never a torn
target, and that temporary file is recognised and removed by `clean_stale_temps` later.

What is never replaced without the caller saying so: anything that is not a regular file
(a folder, a device, a pipe), a file whose permissions say it is read-only. A symlink to a
regular file is followed, so the link stays a link. A replaced file keeps its mode; a new
one gets the usual mode for the user's umask (not tempfile's private 0600).

Problems are `WriteProblem`s (a DataError): one line naming the file.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

from doodles.errors import DataError

TEMP_SUFFIX = ".doodles-tmp"


class WriteProblem(DataError):
    """A file could not be written; the old one, if any, is untouched."""


def check_writable(target: Path | str, *, replace_read_only: bool = False) -> Path:
    """The path to write for target (a symlink followed), or WriteProblem saying why not.

    Cheap and without side effects, so a command can refuse before it does the work.
    """
    target = Path(target)
    name = str(target)
    real = Path(os.path.realpath(target)) if target.is_symlink() else target
    try:
        info = os.stat(real)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise WriteProblem(name, f"cannot be saved ({_why(exc)})") from None
    if info is not None:
        if stat.S_ISDIR(info.st_mode):
            raise WriteProblem(name, "cannot be saved: it is a folder, not a file")
        if not stat.S_ISREG(info.st_mode):
            raise WriteProblem(name, "cannot be saved over: it is not a regular file "
                                     "(a device or a pipe)")
        if not replace_read_only and not info.st_mode & 0o222:
            raise WriteProblem(name, "cannot be saved over: it is read-only")
    folder = real.parent if str(real.parent) else Path(".")
    if not folder.is_dir():
        raise WriteProblem(name, f"cannot be saved: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise WriteProblem(name, f"cannot be saved: the folder {folder} is read-only")
    return real


@contextlib.contextmanager
def atomic_writer(target: Path | str, binary: bool = False, *,
                  replace_read_only: bool = False) -> Iterator[IO]:
    """Open a temporary file beside target; on a clean exit it becomes target.

    An exception inside the block (ours or the writer's) removes the temporary file and
    propagates; an OSError becomes a WriteProblem naming target.
    """
    name = str(target)
    real = check_writable(target, replace_read_only=replace_read_only)
    folder = real.parent if str(real.parent) else Path(".")
    clean_stale_temps(folder, real.name)
    temp = folder / f".{real.name}.{os.getpid()}-{secrets.token_hex(4)}{TEMP_SUFFIX}"
    try:
        mode = _mode_for(real)
        fd = os.open(temp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0),
                     mode)
        try:
            with contextlib.suppress(OSError):
                os.chmod(fd, mode)     # the umask does not narrow a replaced file's mode
            opened: IO[Any] = (os.fdopen(fd, "wb") if binary
                               else os.fdopen(fd, "w", encoding="utf-8", newline="\n"))
            with opened as out:
                yield out
                out.flush()
                os.fsync(out.fileno())
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(temp)
            raise
        os.replace(temp, real)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(temp)
        raise WriteProblem(name, f"cannot be saved ({_why(exc)})") from None
    _sync_folder(folder)


def write_atomic(target: Path | str, data: str | bytes, *,
                 replace_read_only: bool = False) -> None:
    """Write all of data to target through `atomic_writer`."""
    with atomic_writer(target, isinstance(data, bytes),
                       replace_read_only=replace_read_only) as out:
        out.write(data)


def temp_path_for(target: Path | str, suffix: str = "") -> Path:
    """A private temporary name beside target for a tool that must write a path itself
    (ffmpeg picks the muxer from the suffix); clean_stale_temps knows it as ours."""
    target = Path(target)
    return target.with_name(f".{target.name}.{os.getpid()}-{secrets.token_hex(4)}"
                            f"{TEMP_SUFFIX}{suffix}")


def clean_stale_temps(folder: Path | str, target_name: str | None = None) -> int:
    """Remove our temporary files in folder whose writing process is gone; the count.

    Only files named by this module (".NAME.PID-RANDOM.doodles-tmp[.ext]") are touched,
    and only when the process that made them no longer runs (a kill -9, a power cut).
    """
    folder = Path(folder)
    removed = 0
    try:
        names = os.listdir(folder)
    except OSError:
        return 0
    prefix = f".{target_name}." if target_name else "."
    for entry in names:
        if not entry.startswith(prefix) or TEMP_SUFFIX not in entry:
            continue
        pid = _writer_pid(entry)
        if pid is None or _process_alive(pid):    # our own process too: a write under way
            continue
        with contextlib.suppress(OSError):
            os.unlink(folder / entry)
            removed += 1
    return removed


def _writer_pid(entry: str) -> int | None:
    head = entry.split(TEMP_SUFFIX, 1)[0]          # ".NAME.PID-RANDOM"
    _, _, tail = head.rpartition(".")
    pid_text, _, token = tail.partition("-")
    if not pid_text.isdigit() or len(token) != 8:
        return None
    return int(pid_text)


def _process_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True        # someone else's process, or a system that cannot tell: keep it
    return True


def _read_umask() -> int:
    umask = os.umask(0)      # the only way to read it; done once, before any thread writes
    os.umask(umask)
    return umask


NEW_FILE_MODE = 0o666 & ~_read_umask()


def _mode_for(real: Path) -> int:
    try:
        return stat.S_IMODE(os.stat(real).st_mode)
    except OSError:
        return NEW_FILE_MODE


def _why(exc: OSError) -> str:
    if exc.errno == errno.ENOSPC:
        return "the disk is full"
    if exc.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return "the folder is read-only"
    return exc.strerror or str(exc)


def _sync_folder(folder: Path) -> None:
    """Make the rename itself durable where the system allows it (POSIX)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
