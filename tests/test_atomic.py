"""doodles/io/atomic.py, the one writer: whole or not at all, never over what it must not
replace, the file's mode kept, and its own leftovers cleaned (issue 13, Deliver 2)."""

from __future__ import annotations

import errno
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO_ROOT

from doodles.io import atomic
from doodles.io.atomic import (
    TEMP_SUFFIX,
    WriteProblem,
    atomic_writer,
    check_writable,
    clean_stale_temps,
    temp_path_for,
    write_atomic,
)


def names(folder: Path) -> list[str]:
    return sorted(os.listdir(folder))


def test_writes_text_and_bytes_whole(tmp_path: Path) -> None:
    write_atomic(tmp_path / "a.txt", "héllo\n")
    write_atomic(tmp_path / "b.bin", b"\x00\xff")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo\n"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\xff"
    assert names(tmp_path) == ["a.txt", "b.bin"]


def test_an_exception_inside_the_block_keeps_the_old_file_and_no_temp(tmp_path: Path) -> None:
    target = tmp_path / "s.yaml"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_writer(target) as out:
        out.write("half of the new")
        raise RuntimeError("the encoder broke")
    assert target.read_text() == "old" and names(tmp_path) == ["s.yaml"]


@pytest.mark.parametrize("code, words", [(errno.ENOSPC, "the disk is full"),
                                         (errno.EROFS, "the folder is read-only")])
def test_a_full_disk_or_read_only_folder_is_one_friendly_line(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, code: int, words: str) -> None:
    target = tmp_path / "s.yaml"
    target.write_text("old")

    def refuse(fd: int) -> None:
        raise OSError(code, os.strerror(code))

    monkeypatch.setattr(atomic.os, "fsync", refuse)
    with pytest.raises(WriteProblem) as caught:
        write_atomic(target, "new")
    monkeypatch.undo()
    assert str(caught.value) == f"{target}: cannot be saved ({words})"
    assert target.read_text() == "old" and names(tmp_path) == ["s.yaml"]


def test_a_replaced_file_keeps_its_mode_and_a_new_one_follows_the_umask(tmp_path: Path) -> None:
    kept = tmp_path / "kept.yaml"
    kept.write_text("old")
    os.chmod(kept, 0o640)
    write_atomic(kept, "new")
    assert stat.S_IMODE(kept.stat().st_mode) == 0o640 and kept.read_text() == "new"
    fresh = tmp_path / "fresh.yaml"
    write_atomic(fresh, "x")
    assert stat.S_IMODE(fresh.stat().st_mode) == atomic.NEW_FILE_MODE
    assert atomic.NEW_FILE_MODE & 0o044            # readable by others, not tempfile's 0600


def test_a_read_only_file_is_not_replaced_unless_asked(tmp_path: Path) -> None:
    target = tmp_path / "mine.yaml"
    target.write_text("old")
    os.chmod(target, 0o444)
    with pytest.raises(WriteProblem, match="read-only"):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    write_atomic(target, "new", replace_read_only=True)
    assert target.read_text() == "new" and stat.S_IMODE(target.stat().st_mode) == 0o444


def test_a_folder_or_a_device_is_never_replaced(tmp_path: Path) -> None:
    (tmp_path / "dir.gif").mkdir()
    with pytest.raises(WriteProblem, match="folder"):
        write_atomic(tmp_path / "dir.gif", b"GIF89a")
    assert (tmp_path / "dir.gif").is_dir()
    fifo = tmp_path / "pipe.gif"
    os.mkfifo(fifo)
    with pytest.raises(WriteProblem, match="not a regular file"):
        write_atomic(fifo, b"GIF89a")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    if os.path.exists("/dev/null"):
        with pytest.raises(WriteProblem, match="not a regular file"):
            check_writable("/dev/null")


def test_a_symlink_stays_a_link_and_its_target_gets_the_bytes(tmp_path: Path) -> None:
    real = tmp_path / "real.yaml"
    real.write_text("old")
    link = tmp_path / "link.yaml"
    link.symlink_to(real)
    write_atomic(link, "new")
    assert link.is_symlink() and real.read_text() == "new"
    dangling = tmp_path / "dangling.yaml"
    dangling.symlink_to(tmp_path / "nowhere" / "x.yaml")
    with pytest.raises(WriteProblem, match="does not exist"):
        write_atomic(dangling, "new")
    assert dangling.is_symlink()


def test_a_missing_folder_is_refused_before_any_work(tmp_path: Path) -> None:
    with pytest.raises(WriteProblem) as caught:
        check_writable(tmp_path / "no" / "x.gif")
    assert "does not exist" in str(caught.value) and "\n" not in str(caught.value)


def test_stale_temps_of_dead_writers_are_cleaned_and_live_ones_kept(tmp_path: Path) -> None:
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    dead_pid = int(dead.stdout)                       # that process has ended
    stale = tmp_path / f".s.yaml.{dead_pid}-0123abcd{TEMP_SUFFIX}"
    alive = tmp_path / f".s.yaml.{os.getpid()}-89abcdef{TEMP_SUFFIX}"
    mp4 = tmp_path / f".a.mp4.{dead_pid}-0123abcd{TEMP_SUFFIX}.mp4"
    other = tmp_path / ".s.yaml.someone-elses.tmp"
    for path in (stale, alive, mp4, other):
        path.write_text("x")
    assert clean_stale_temps(tmp_path) == 2
    assert names(tmp_path) == sorted([alive.name, other.name])


def test_temp_path_for_is_a_name_the_cleaner_knows(tmp_path: Path) -> None:
    temp = temp_path_for(tmp_path / "a.mp4", ".mp4")
    assert temp.parent == tmp_path and temp.name.startswith(".a.mp4.") and temp.suffix == ".mp4"
    assert atomic._writer_pid(temp.name) == os.getpid()


KILLED_WRITER = """
import os, sys
sys.path.insert(0, {root!r})
from doodles.io.atomic import atomic_writer
with atomic_writer({target!r}) as out:
    out.write("new " * 1000)
    out.flush()
    os.kill(os.getpid(), 9)       # as a power cut or kill -9 would, mid-write
"""


def test_a_kill_mid_write_leaves_the_old_file_and_the_next_write_cleans_up(
        tmp_path: Path) -> None:
    target = tmp_path / "s.yaml"
    target.write_text("old")
    done = subprocess.run([sys.executable, "-c",
                           KILLED_WRITER.format(root=str(REPO_ROOT), target=str(target))],
                          capture_output=True, timeout=60)
    assert done.returncode == -9
    assert target.read_text() == "old" and len(names(tmp_path)) == 2   # a temp is left over
    write_atomic(target, "newer")                 # the next write of that file cleans it
    assert target.read_text() == "newer" and names(tmp_path) == ["s.yaml"]
