"""Issue 13, the command line and the exports: one line for every problem, before the work
when it can be known then; nothing overwritten that was not meant; GIFs streamed (flat
memory), 3D sessions exported in 3D; no half-written file or temporary file after a failure.
"""

from __future__ import annotations

import errno
import io
import os
import subprocess
import sys
import weakref
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import REPO_ROOT, good_session_data
from PIL import Image

from doodles import cli
from doodles.io.session import Session, load_session, save_session
from doodles.places import BUNDLED_SESSIONS
from doodles.render import export as export_module
from doodles.render import pictures as pictures_module
from doodles.render.export import ExportProblem, export_session
from doodles.render.gif import GifStream, write_gif
from doodles.render.pictures import session_pictures

SIZE = (160, 90)
WALK = Session(strokes=(tuple(tuple(p) for p in good_session_data()["strokes"][0]),))
OLD = b"the child's old file"


@pytest.fixture
def walk_file(tmp_path: Path) -> Path:
    path = tmp_path / "walk.yaml"
    save_session(WALK, path)
    return path


@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if an export gets as far as the analysis and synthesis."""
    def started(*args, **kwargs):
        raise AssertionError("the work started before the problem was found")
    monkeypatch.setattr(pictures_module, "session_pictures", started)
    monkeypatch.setattr(export_module, "session_frames", started)


def one_line(capsys) -> str:
    out = capsys.readouterr()
    lines = out.err.splitlines()
    assert len(lines) == 1 and out.out == "", out
    return lines[0]


# --- outputs that must not be written, refused before any work -------------------------

def test_render_refuses_a_name_that_is_not_a_gif(tmp_path, walk_file, capsys, no_work):
    session = tmp_path / "x.yaml"
    session.write_bytes(OLD)
    assert cli.main(["render", str(walk_file), "--out", str(session)]) == 2
    assert one_line(capsys).startswith(f"{session}: this command writes GIF files only; "
                                       "name it NAME.gif")
    assert session.read_bytes() == OLD
    assert cli.main(["render", str(walk_file), "--out", str(tmp_path / "x.bvh")]) == 2
    assert "GIF files only" in one_line(capsys) and not (tmp_path / "x.bvh").exists()


@pytest.mark.parametrize("command", ["render", "export"])
@pytest.mark.parametrize("fps", ["30", "60", "100"])
def test_render_and_export_agree_on_gif_rates(tmp_path, walk_file, capsys, no_work, command,
                                              fps):
    out = tmp_path / "a.gif"
    assert cli.main([command, str(walk_file), "--out", str(out), "--fps", fps]) == 2
    assert one_line(capsys) == (f"--fps: a GIF cannot play {fps} fps: its frame delays are "
                                "hundredths of a second; use --fps 10, 20 or 25")
    assert not out.exists()


def kinds_of_output(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    (tmp_path / "folder.gif").mkdir()
    read_only = tmp_path / "read-only.gif"
    read_only.write_bytes(OLD)
    read_only.chmod(0o444)
    device = tmp_path / "device.gif"
    device.symlink_to(os.devnull)
    return {
        "folder": (tmp_path / "folder.gif", "cannot be saved: it is a folder, not a file"),
        "read-only": (read_only, "cannot be saved over: it is read-only"),
        "device": (device, "cannot be saved over: it is not a regular file"),
        "no folder": (tmp_path / "none" / "a.gif", "cannot be saved: the folder"),
    }


@pytest.mark.parametrize("command", ["render", "export"])
@pytest.mark.parametrize("kind", ["folder", "read-only", "device", "no folder"])
def test_outputs_that_cannot_be_written_are_refused_before_the_work(
        tmp_path, walk_file, capsys, no_work, command, kind):
    out, message = kinds_of_output(tmp_path)[kind]
    assert cli.main([command, str(walk_file), "--out", str(out)]) == 2
    assert one_line(capsys).startswith(f"{out}: {message}")
    if kind == "read-only":
        assert out.read_bytes() == OLD
    assert os.path.realpath(tmp_path / "device.gif") == os.path.realpath(os.devnull)


@pytest.mark.parametrize("suffix", [".gif", ".bvh"])
def test_a_symlink_to_a_file_stays_a_link_and_keeps_the_mode(tmp_path, walk_file, capsys,
                                                             suffix):
    real = tmp_path / f"real{suffix}"
    real.write_bytes(OLD)
    real.chmod(0o640)
    link = tmp_path / f"link{suffix}"
    link.symlink_to(real)
    assert cli.main(["export", str(walk_file), "--out", str(link), "--size", "160x90"]) == 0
    assert link.is_symlink() and real.read_bytes() != OLD
    assert (real.stat().st_mode & 0o777) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["walk.yaml", real.name, link.name])


# --- 3D sessions --------------------------------------------------------------------------

def test_a_3d_session_exports_in_3d(tmp_path):
    session = load_session(BUNDLED_SESSIONS / "demo3d.yaml")
    expected = session_pictures(session, 10, SIZE)
    assert type(expected).__name__ == "Pictures3D"
    result = export_session(session, tmp_path / "a.gif", 10, SIZE)
    assert result.frames == expected.count > 20
    with Image.open(tmp_path / "a.gif") as gif:
        assert gif.n_frames == expected.count
        gif.seek(gif.n_frames // 2)
        middle = np.asarray(gif.convert("RGB"), dtype=int)
    # not the perspective strokes read as a 2D doodle: another picture (ground in perspective)
    export_session(Session(strokes=session.strokes), tmp_path / "b.gif", 10, SIZE)
    with Image.open(tmp_path / "b.gif") as gif:
        gif.seek(min(gif.n_frames, expected.count) // 2)
        as_2d = np.asarray(gif.convert("RGB"), dtype=int)
    assert np.abs(middle - as_2d).sum(axis=2).astype(bool).mean() > 0.2


def test_a_3d_session_as_native_bvh_is_refused_in_one_line(tmp_path, capsys, no_work):
    """A 3D session's BVH is the Mixamo skeleton (tests/test_bvh_mixamo.py); our native
    16-link skeleton is 2D only, refused before any work."""
    out = tmp_path / "a.bvh"
    assert cli.main(["export", "demo3d", "--out", str(out), "--skeleton", "native"]) == 2
    assert one_line(capsys) == (f"{out}: the native skeleton is 2D only; a 3D session's "
                                "BVH uses --skeleton mixamo (the default)")
    assert not out.exists()


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_a_3d_session_exports_as_mp4_in_3d(tmp_path):
    pytest.importorskip("imageio_ffmpeg", reason="the mp4 extra is not installed")
    from doodles.render.mp4 import mp4_frame_count
    session = load_session(BUNDLED_SESSIONS / "demo3d.yaml")
    result = export_session(session, tmp_path / "a.mp4", 10, SIZE)
    assert mp4_frame_count(tmp_path / "a.mp4") == result.frames == \
        session_pictures(session, 10, SIZE).count


# --- the streamed GIF ----------------------------------------------------------------------

def test_streamed_gif_frames_are_the_painted_frames(tmp_path):
    session = load_session(BUNDLED_SESSIONS / "example.yaml")
    pictures = session_pictures(session, 20, SIZE)
    painted = [np.asarray(im.convert("RGB")) for im in pictures.indexed()]
    assert write_gif(pictures, tmp_path / "a.gif", 20) == len(painted) > 5
    with Image.open(tmp_path / "a.gif") as gif:
        assert gif.n_frames == len(painted) and gif.info["loop"] == 0
        for k in range(gif.n_frames):
            gif.seek(k)              # 5 cs a frame, the last held a second before the loop
            assert gif.info["duration"] == (1000 if k == gif.n_frames - 1 else 50)
            assert np.array_equal(np.asarray(gif.convert("RGB")), painted[k]), k


class CountedPictures:
    """Frames whose images the writer must let go of: at most two alive at once."""

    def __init__(self, count: int, size=(64, 48)) -> None:
        self.count, self.size, self.alive_max = count, size, 0

    def indexed(self):
        alive: list[weakref.ref] = []
        for k in range(self.count):
            alive = [ref for ref in alive if ref() is not None]
            self.alive_max = max(self.alive_max, len(alive))
            pixels = np.zeros(self.size[::-1], dtype=np.uint8)
            pixels[k % self.size[1], :] = 1 + k % 3          # a moving line
            image = Image.fromarray(pixels, "P")
            image.putpalette([0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255])
            alive.append(weakref.ref(image))
            yield image
            del image


def test_gif_writer_holds_no_more_than_the_frame_before(tmp_path):
    pictures = CountedPictures(300)
    assert write_gif(pictures, tmp_path / "long.gif", 25) == 300
    assert pictures.alive_max <= 1          # only the frame being written is referenced
    with Image.open(tmp_path / "long.gif") as gif:
        assert gif.n_frames == 300
        gif.seek(298)
        assert gif.info["duration"] == 40
        gif.seek(299)                             # the last held a second before the loop
        assert gif.info["duration"] == 1000


def test_an_unchanged_frame_is_still_a_frame(tmp_path):
    stream_file = io.BytesIO()
    stream = GifStream(stream_file, 4)
    image = Image.new("P", (8, 8), 0)
    image.putpalette([0, 0, 0, 255, 255, 255])
    for _ in range(3):
        stream.add(image)
    stream.close()
    with Image.open(io.BytesIO(stream_file.getvalue())) as gif:
        assert gif.n_frames == 3
        assert sum(gif.seek(k) or gif.info["duration"] for k in range(3)) == 120


# --- failures while writing: the old file stays, no temporary file, one line --------------

class DiskFull:
    """A progress callback that fails like a full disk halfway through the writing."""

    def __call__(self, fraction: float) -> None:
        if fraction > 0.6:
            raise OSError(errno.ENOSPC, "No space left on device")


@pytest.mark.parametrize("suffix", [".gif", ".bvh", ".mp4"])
def test_a_failing_write_keeps_the_old_file_and_leaves_nothing(tmp_path, suffix):
    if suffix == ".mp4":
        pytest.importorskip("imageio_ffmpeg", reason="the mp4 extra is not installed")
    out = tmp_path / f"a{suffix}"
    out.write_bytes(OLD)
    with pytest.raises(Exception) as caught:
        export_session(WALK, out, 25 if suffix == ".gif" else 30, SIZE, progress=DiskFull())
    assert str(caught.value) == f"{out}: cannot be saved (the disk is full)"
    assert out.read_bytes() == OLD
    assert [p.name for p in tmp_path.iterdir()] == [out.name]


def test_ffmpeg_failing_is_one_line_about_the_target(tmp_path, monkeypatch):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    fake = tmp_path / "ffmpeg"
    fake.write_text("#!/bin/sh\nfor last; do :; done\ncat > /dev/null\n"
                    "echo \"[out#0/mp4 @ 0x5] Error opening output $last: Invalid argument\" >&2\n"
                    "echo \"Error opening output file $last.\" >&2\n"
                    "echo \"Error opening output files: Invalid argument\" >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", lambda: str(fake))
    out = tmp_path / "out" / "a.mp4"
    out.parent.mkdir()
    with pytest.raises(Exception) as caught:
        export_session(WALK, out, 30, SIZE)
    message = str(caught.value)
    assert message == (f"{out}: cannot be saved (the video encoder stopped: "
                       "Error opening output files: Invalid argument)")
    assert list(out.parent.iterdir()) == []


class FakeTerminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_an_error_under_the_bar_is_on_a_line_of_its_own(tmp_path, walk_file, monkeypatch):
    out = tmp_path / "a.gif"
    real_add = GifStream.add

    def add(self, image):
        if self.count == 5:
            raise OSError(errno.ENOSPC, "No space left on device")
        real_add(self, image)
    monkeypatch.setattr(GifStream, "add", add)
    terminal = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert cli.main(["export", str(walk_file), "--out", str(out), "--size", "160x90"]) == 2
    text = terminal.getvalue()
    assert text.startswith(f"\rexporting {out} [")
    bar, error = text.rstrip("\n").rsplit("\n", 1)
    assert bar.endswith("%") and error == f"{out}: cannot be saved (the disk is full)"
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["walk.yaml"]


def test_the_bar_starts_before_the_analysis(tmp_path, monkeypatch):
    seen: list[float] = []
    at_work: list[list[float]] = []
    real = pictures_module.session_pictures

    def watched(*args, **kwargs):
        at_work.append(list(seen))
        return real(*args, **kwargs)
    monkeypatch.setattr(pictures_module, "session_pictures", watched)
    export_session(WALK, tmp_path / "a.gif", 25, SIZE, progress=seen.append)
    assert at_work == [[0.0]]
    assert seen[-1] == 1.0 and seen == sorted(seen) and export_module.SYNTHESIS_SHARE in seen


# --- bad data files named by a session: one line in every command ------------------------

@pytest.fixture
def broken_character_session(tmp_path, monkeypatch) -> Path:
    home = tmp_path / "home"
    (home / "characters").mkdir(parents=True)
    name = f"broken-{os.getpid()}"
    (home / "characters" / f"{name}.yaml").write_text("name: Broken\nlinks: {head: 30}\n",
                                                      encoding="utf-8")
    monkeypatch.setenv("MOTION_DOODLES_HOME", str(home))
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(good_session_data(character=name)), encoding="utf-8")
    return path


@pytest.mark.parametrize("argv", [["simulate", "FILE"], ["render", "FILE", "--out", "OUT.gif"],
                                  ["export", "FILE", "--out", "OUT.bvh"],
                                  ["play", "FILE", "--headless", "--uncapped"]])
def test_a_broken_character_is_one_line_not_an_internal_error(broken_character_session, capsys,
                                                              argv, tmp_path):
    session = broken_character_session
    argv = [str(session) if a == "FILE" else a.replace("OUT", str(tmp_path / "o")) for a in argv]
    assert cli.main(argv) == 2
    line = one_line(capsys)
    assert line.startswith(f"{session}: {tmp_path / 'home' / 'characters'}") and \
        "missing key 'links.pelvis'" in line
    assert "internal error" not in line
    assert not list(tmp_path.glob("o.*"))


def test_no_pygame_banner_on_stdout(tmp_path, walk_file):
    env = {k: v for k, v in os.environ.items() if k != "PYGAME_HIDE_SUPPORT_PROMPT"}
    done = subprocess.run([sys.executable, str(REPO_ROOT / "main.py"), "render", str(walk_file),
                           "--out", str(tmp_path / "a.gif"), "--size", "160x90"],
                          capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"wrote {tmp_path / 'a.gif'}\n" and done.stderr == ""


# --- character new: a shipped character is never replaced, a drawn one only when asked --

def test_character_new_replaces_only_with_replace(tmp_path, capsys):
    from figure_strokes import Figure, strokes

    from doodles.places import user_characters_dir
    drawn, _ = strokes(Figure(), seed=9)
    seven = tmp_path / "seven.yaml"
    save_session(Session(strokes=tuple(tuple(map(tuple, s)) for s in drawn)), seven)
    shipped = REPO_ROOT / "doodles" / "data" / "characters" / "stilts.yaml"
    before = shipped.read_bytes()
    assert cli.main(["character", "new", str(seven), "--name", "stilts"]) == 2
    assert one_line(capsys) == ("--name: 'stilts' is a character that comes with the program: "
                                "choose another name")
    assert cli.main(["character", "new", str(seven), "--name", "stilts", "--replace"]) == 2
    assert "comes with the program" in one_line(capsys) and shipped.read_bytes() == before
    name = f"mine-{os.getpid()}"
    target = user_characters_dir() / f"{name}.yaml"
    try:
        assert cli.main(["character", "new", str(seven), "--name", name]) == 0
        capsys.readouterr()
        target.write_text(target.read_text() + "# mine\n")
        kept = target.read_bytes()
        assert cli.main(["character", "new", str(seven), "--name", name]) == 2
        assert one_line(capsys).startswith(f"--name: a character called '{name}' is already "
                                           "there")
        assert target.read_bytes() == kept
        assert cli.main(["character", "new", str(seven), "--name", name, "--replace"]) == 0
        assert target.read_bytes() != kept and f"wrote {target}" in capsys.readouterr().out
    finally:
        target.unlink(missing_ok=True)


def test_export_problems_never_raise_past_the_command(tmp_path, walk_file):
    with pytest.raises(ExportProblem):
        export_session(WALK, tmp_path / "a.png")


class InfiniteScene:
    """A scene from a level whose numbers got through unchecked (1e308 * 2)."""

    def to_json(self) -> dict:
        return {"width": 1280, "height": 720, "ground_y": float("inf"), "start_x": 200,
                "jump_threshold": 84, "max_step_length": 128}


@pytest.mark.parametrize("flag", [["--json"], []])
def test_scene_never_prints_infinity(monkeypatch, capsys, flag):
    monkeypatch.setattr(cli, "scene_for", lambda *args: InfiniteScene())
    assert cli.main(["scene", *flag]) == 2
    assert one_line(capsys) == ("--level default, --character default: the scene has a number "
                                "that is not finite (a value in the level or character is out "
                                "of range)")
