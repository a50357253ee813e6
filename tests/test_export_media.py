"""GIF and MP4 export, progress bars and `main.py export` (issue 7)."""

from __future__ import annotations

import builtins
import io
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO_ROOT, good_session_data
from PIL import Image

from doodles.io.character import default_character
from doodles.io.session import Session, load_session
from doodles.places import BUNDLED_SESSIONS
from doodles.render.doodle import WHITE, style_for
from doodles.render.draw import SKY
from doodles.render.export import ExportProblem, export_session, session_frames
from doodles.render.frames import scene_palette
from doodles.render.progress import TerminalBar, terminal_bar

SIZE = (320, 180)
WALK = Session(strokes=(tuple(tuple(p) for p in good_session_data()["strokes"][0]),))


@pytest.mark.parametrize("fps", [10, 20, 25])
def test_gif_has_one_frame_per_animation_frame_and_exact_delays(tmp_path: Path, fps: int):
    session = load_session(BUNDLED_SESSIONS / "example.yaml")
    frames = session_frames(session, fps)[0]
    result = export_session(session, tmp_path / "a.gif", fps, SIZE)
    with Image.open(tmp_path / "a.gif") as gif:
        assert gif.size == SIZE and gif.n_frames == result.frames == len(frames) > 5
        delays = []
        for k in range(gif.n_frames):
            gif.seek(k)
            delays.append(gif.info["duration"])
    # ms; hundredths of a second exactly, the last frame held a second before the loop
    assert delays == [1000 // fps] * (len(frames) - 1) + [1000]


def test_gif_uses_the_fixed_scene_palette_without_dithering(tmp_path: Path):
    export_session(WALK, tmp_path / "a.gif", 25, SIZE)
    palette = set(scene_palette(default_character()))
    with Image.open(tmp_path / "a.gif") as gif:
        for k in (0, gif.n_frames // 2, gif.n_frames - 1):
            gif.seek(k)
            colours = {c for _, c in gif.convert("RGB").getcolors(64)}
            # the doodle as the app draws it: the walk's arcs in their colour, white markers
            arc = style_for("arc").colour
            assert SKY in colours and arc in colours and WHITE in colours and colours <= palette


@pytest.mark.parametrize("fps", [15, 24, 30, 60])
def test_gif_refuses_rates_it_cannot_show(tmp_path: Path, fps: int):
    with pytest.raises(ExportProblem, match="use --fps 10, 20 or 25"):
        export_session(WALK, tmp_path / "a.gif", fps, SIZE)
    assert not (tmp_path / "a.gif").exists()


def test_unknown_suffix_names_the_formats(tmp_path: Path):
    with pytest.raises(ExportProblem, match=r"NAME\.gif, NAME\.mp4, NAME\.bvh"):
        export_session(WALK, tmp_path / "a.png")


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
@pytest.mark.parametrize("size", [(320, 180), (321, 181)])
def test_mp4_has_one_frame_per_animation_frame(tmp_path: Path, size):
    pytest.importorskip("imageio_ffmpeg", reason="the mp4 extra is not installed")
    from doodles.render.mp4 import mp4_frame_count
    session = load_session(BUNDLED_SESSIONS / "example.yaml")
    result = export_session(session, tmp_path / "a.mp4", 30, size)
    assert result.frames == len(session_frames(session, 30)[0]) > 5
    assert mp4_frame_count(tmp_path / "a.mp4") == result.frames
    assert not list(tmp_path.glob("*.part*"))


def test_mp4_without_the_extra_says_how_to_add_it(tmp_path: Path, monkeypatch):
    real_import = builtins.__import__

    def no_ffmpeg(name, *args, **kwargs):
        if name == "imageio_ffmpeg":
            raise ModuleNotFoundError("No module named 'imageio_ffmpeg'", name=name)
        return real_import(name, *args, **kwargs)
    monkeypatch.setattr(builtins, "__import__", no_ffmpeg)
    with pytest.raises(ExportProblem) as caught:
        export_session(WALK, tmp_path / "a.mp4")
    assert str(caught.value) == ("MP4 export needs imageio-ffmpeg: "
                                 "python -m pip install -e '.[mp4]'")


def test_progress_callback_for_pictures(tmp_path: Path):
    seen: list[float] = []
    export_session(WALK, tmp_path / "a.gif", 25, SIZE, progress=seen.append)
    assert seen[-1] == 1.0 and seen == sorted(seen) and len(seen) > 5


class FakeTerminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_terminal_bar_only_on_a_terminal():
    assert terminal_bar(stream=io.StringIO()) is None
    stream = FakeTerminal()
    bar = terminal_bar("exporting a.gif", stream)
    assert isinstance(bar, TerminalBar)
    for k in range(11):
        bar(k / 10)
    text = stream.getvalue()
    assert text.count("\r") == 11 and text.endswith("] 100%\n")
    assert "\rexporting a.gif [###############...............]  50%" in text


def run_main(*args: str, cwd: Path = REPO_ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REPO_ROOT / "main.py"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_cli_export_each_format(tmp_path: Path):
    for name in ("a.gif", "a.bvh"):
        result = run_main("export", str(BUNDLED_SESSIONS / "example.yaml"),
                          "--out", str(tmp_path / name), "--fps", "20", "--size", "320x180")
        assert result.returncode == 0, result.stderr
        assert result.stdout.strip().endswith("frames at 20 fps)")
        assert result.stderr == ""              # no bar: stderr is a pipe here
    with Image.open(tmp_path / "a.gif") as gif:
        assert gif.n_frames > 5 and gif.info["duration"] == 50


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
@pytest.mark.parametrize("args,message", [
    (["--out", "OUT/a.gif", "--fps", "30"], "a GIF cannot play 30 fps"),
    (["--out", "OUT/a.webm"], "cannot tell the format"),
    (["--out", "OUT/missing/a.bvh"], "missing does not exist"),
])
def test_cli_export_problems_are_one_line(tmp_path: Path, args, message):
    args = [a.replace("OUT", str(tmp_path)) for a in args]
    result = run_main("export", str(BUNDLED_SESSIONS / "example.yaml"), *args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in result.stderr
