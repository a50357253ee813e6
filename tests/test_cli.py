"""main.py: scene, analyze, simulate, render and the app entry, run as a child would run them.

Bad files must give exit status 2 and one line on stderr naming the file, never a
traceback. Tests that need real analysis output skip until doodles.pipeline.analyze works.
"""

from __future__ import annotations

import contextlib
import importlib.util
import io
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import REPO_ROOT, good_session_data

from doodles.motion.types import Motion
from doodles.pipeline import Analysis
from doodles.sketch.types import Gesture, Token

MAIN = REPO_ROOT / "main.py"


def run(*args: str, cwd: Path = REPO_ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(MAIN), *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def run_here(*args: str) -> subprocess.CompletedProcess:
    """The command line in this process, its output captured: no interpreter to start, so
    a tenth of run's cost. What only a real process shows (the banner, no display, what
    importing does) is tested with run."""
    from doodles import cli
    out, err = io.StringIO(), io.StringIO()
    argv, sys.argv = sys.argv, [str(MAIN), *args]      # the usage line names main.py
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = cli.main(list(args))
    finally:
        sys.argv = argv
    return subprocess.CompletedProcess(args, code, out.getvalue(), err.getvalue())


def analyser_ready() -> bool:
    from doodles.pipeline import analyze
    from doodles.world.scene import flat_scene
    try:
        analyze([[[200, 620, 0.0], [260, 580, 0.2], [320, 620, 0.4]]], flat_scene())
    except NotImplementedError:
        return False
    except Exception:        # noqa: BLE001 - a broken analyser should fail the tests below
        return True
    return True


needs_analyser = pytest.mark.skipif(not analyser_ready(),
                                    reason="doodles.pipeline.analyze is not written yet")


def load_main():
    """The command line's module (main.py only starts doodles.cli), freshly imported."""
    import doodles.cli
    return importlib.reload(doodles.cli)


def write(path: Path, data: object) -> Path:
    path.write_text(yaml.safe_dump(data, default_flow_style=None), encoding="utf-8")
    return path


# --- bad files: one line, exit 2 -------------------------------------------------------

def bad_files(tmp: Path) -> dict[str, Path]:
    (tmp / "dir.yaml").mkdir()
    (tmp / "binary.yaml").write_bytes(b"\xff\xfe\x00\x01garbage")
    (tmp / "nan.json").write_text(
        '{"format": "motion-doodles-session", "version": 1, "level": "default", '
        '"character": "default", "mode": "2d", "strokes": [[[1, NaN, 0]]]}', encoding="utf-8")
    (tmp / "syntax.yaml").write_text("strokes: [[[1, 2\n", encoding="utf-8")
    (tmp / "python.yaml").write_text("!!python/object/apply:os.system ['echo hi']\n",
                                     encoding="utf-8")
    files = {
        "missing": tmp / "missing.yaml",
        "directory": tmp / "dir.yaml",
        "not utf-8": tmp / "binary.yaml",
        "json NaN": tmp / "nan.json",
        "yaml syntax": tmp / "syntax.yaml",
        "python tag": tmp / "python.yaml",
        "not a session": write(tmp / "other.yaml", {"hello": "world"}),
        "a list": write(tmp / "list.yaml", [1, 2, 3]),
        "wrong types": write(tmp / "types.yaml", good_session_data(strokes="lots")),
        "point types": write(tmp / "ptypes.yaml", good_session_data(strokes=[[["a", 2, 3]]])),
        "yaml nan": write(tmp / "nan.yaml", good_session_data(strokes=[[[1, math.nan, 0]]])),
        "infinite": write(tmp / "inf.yaml", good_session_data(strokes=[[[math.inf, 2, 0]]])),
        "version 7": write(tmp / "v7.yaml", good_session_data(version=7)),
        "unknown level": write(tmp / "moon.yaml", good_session_data(level="moon")),
        "unknown character": write(tmp / "who.yaml", good_session_data(character="who")),
        "level path": write(tmp / "path.yaml", good_session_data(level="../levels/default")),
        "character path": write(tmp / "cpath.yaml", good_session_data(character="/etc/passwd")),
        "bad mode": write(tmp / "mode.yaml", good_session_data(mode="4d")),
    }
    return files


BAD_CASES = ["missing", "directory", "not utf-8", "json NaN", "yaml syntax", "python tag",
             "not a session", "a list", "wrong types", "point types", "yaml nan", "infinite",
             "version 7", "unknown level", "unknown character", "level path",
             "character path", "bad mode"]


def assert_one_line_about(result: subprocess.CompletedProcess, file: str) -> None:
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(f"{file}: ")
    assert len(lines[0]) > len(file) + 5


@pytest.mark.parametrize("case", BAD_CASES)
@pytest.mark.parametrize("flag", ["--json", None])
def test_analyze_bad_file_is_one_line_and_status_2(tmp_path: Path, case: str,
                                                   flag: str | None) -> None:
    file = str(bad_files(tmp_path)[case])
    result = run_here("analyze", *([flag] if flag else []), file)
    assert_one_line_about(result, file)
    assert result.stdout == ""


def test_messages_say_what_is_wrong(tmp_path: Path) -> None:
    files = bad_files(tmp_path)
    expected = {
        "missing": "no such file", "directory": "is a directory", "not utf-8": "not UTF-8",
        "version 7": "version 7 is not supported (this program reads versions 1 and 2)",
        "unknown level": "unknown level 'moon' (known: default",
        "level path": "level '../levels/default' must be a plain name, not a path",
        "not a session": "is not a Motion Doodles session", "yaml nan": "finite number",
        "json NaN": "NaN",
    }
    result = run_here("analyze", "--json", *(str(files[case]) for case in expected))
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == len(expected)
    for line, (case, text) in zip(lines, expected.items(), strict=True):
        assert line.startswith(f"{files[case]}: ") and text in line, line


def test_file_named_as_given(tmp_path: Path) -> None:
    write(tmp_path / "v7.yaml", good_session_data(version=7))
    result = run("analyze", "./v7.yaml", cwd=tmp_path)
    assert_one_line_about(result, "./v7.yaml")


@pytest.mark.parametrize("command", [["simulate"], ["simulate", "--json"],
                                     ["render", "--out", "OUT"]])
@pytest.mark.parametrize("case", ["missing", "json NaN", "version 7", "level path"])
def test_simulate_and_render_bad_files(tmp_path: Path, command: list[str], case: str) -> None:
    file = str(bad_files(tmp_path)[case])
    args = [str(tmp_path / "anim.gif") if a == "OUT" else a for a in command]
    result = run_here(*args[:1], file, *args[1:])
    assert_one_line_about(result, file)
    assert not (tmp_path / "anim.gif").exists()


@pytest.mark.parametrize("args,message", [
    (["render", "s.yaml", "--out", "a.gif", "--size", "big"],
     "main.py render: argument --size: 'big' is not WIDTHxHEIGHT, e.g. 960x540"),
    (["render", "s.yaml", "--out", "a.gif", "--fps", "0"],
     "main.py render: argument --fps: 0 must be between 1 and 1000"),
    (["simulate", "s.yaml", "--fps", "fast"],
     "main.py simulate: argument --fps: 'fast' is not a whole number"),
    (["analyze"], "main.py analyze: the following arguments are required: FILE"),
    (["render", "s.yaml"], "main.py render: the following arguments are required: --out"),
    (["fly"], "main.py: argument COMMAND: invalid choice: 'fly'"),
])
def test_bad_arguments_are_one_line_usage_errors(args: list[str], message: str) -> None:
    """Issue 13: argparse's two lines (usage, then the error) are one, exit 2 (in a real
    process for one of them: argparse's exit is the process's)."""
    result = run(*args) if args == ["fly"] else run_here(*args)
    assert result.returncode == 2 and result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(message), result.stderr
    assert lines[0].endswith("--help)")


# --- scene and the app ------------------------------------------------------------------

def test_scene_json() -> None:
    result = run_here("scene", "--json")
    assert result.returncode == 0, result.stderr
    scene = json.loads(result.stdout)
    assert scene == {"width": 1280, "height": 720, "ground_y": 620, "start_x": 200,
                     "jump_threshold": 84, "max_step_length": pytest.approx(128.481, abs=1e-3),
                     "ground": [[0, 620], [1280, 620]],       # issue 8: the profile, screen px
                     "camera": {"eye": [0, 2.5, 9], "target": [0, 0.6, 0],   # issue 6: 3D,
                                "up": [0, 1, 0], "fov_y_deg": 40}}           # metres, y up
    assert scene["max_step_length"] == pytest.approx(2 * 112 * math.sin(math.radians(35)),
                                                     abs=1e-3)


def test_scene_with_names_and_readable_line() -> None:
    result = run_here("scene", "--level", "default", "--character", "default")
    assert result.returncode == 0
    assert len(result.stdout.splitlines()) == 1
    assert "Meadow" in result.stdout and "128.481" in result.stdout and "84" in result.stdout


@pytest.mark.parametrize("args,expected", [
    (["--level", "a/b"], "--level: level 'a/b' must be a plain name, not a path"),
    (["--level", "moon"], "--level: unknown level 'moon' (known: default"),
    (["--character", "../x"], "--character: character '../x' must be a plain name"),
])
def test_scene_bad_names(args: list[str], expected: str) -> None:
    result = run_here("scene", "--json", *args)
    assert result.returncode == 2
    assert result.stderr.startswith(expected) and len(result.stderr.splitlines()) == 1


def test_no_command_without_a_display_points_to_render() -> None:
    """`python main.py` opens the window (issue 4); with no display it says so in one line."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["SDL_VIDEODRIVER"] = "x11"
    result = subprocess.run([sys.executable, str(MAIN)], cwd=REPO_ROOT, capture_output=True,
                            text=True, timeout=120, env=env)
    assert result.returncode == 1
    ours = [line for line in result.stderr.splitlines() if "Motion Doodles" in line]
    assert len(ours) == 1 and "motion-doodles render demo --out demo.gif" in ours[0]


def test_importing_main_does_no_work(capsys: pytest.CaptureFixture[str]) -> None:
    load_main()
    assert capsys.readouterr() == ("", "")
    code = ("import runpy, sys; runpy.run_path('main.py', run_name='imported'); "
            "print('pygame' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, capture_output=True,
                            text=True, timeout=60)
    assert result.stdout.strip() == "False", result.stderr   # no pygame for the command line


# --- analyze output, in-process with a stand-in analyser ---------------------------------

def fake_analysis(strokes, scene, config=None, live=False) -> Analysis:
    """What the analyser would say about a step: one arc, one walk (live: handed to the
    character at 0.5 s)."""
    token = Token("a", -180.0, "up", 0, 4)
    gesture = Gesture("arc", "right", 0, 0, len(strokes[0]) - 1, (token,))
    motion = Motion("walk", 0, 0.0, 0.4, (200.0, 620.0), (320.0, 620.0), (260.0, 580.0),
                    "right", (gesture,))
    return Analysis(((token,),), (gesture,), (motion,), (0.5,) if live else ())


@pytest.fixture
def cli(monkeypatch: pytest.MonkeyPatch):
    main = load_main()
    monkeypatch.setattr(main.pipeline, "analyze", fake_analysis)
    return main


def test_analyze_json_lines_with_stand_in(cli, tmp_path: Path, capsys) -> None:
    a = write(tmp_path / "a.yaml", good_session_data())
    b = tmp_path / "b.json"
    b.write_text(json.dumps(good_session_data()), encoding="utf-8")
    assert cli.main(["analyze", "--json", str(a), str(b)]) == 0
    out = capsys.readouterr()
    rows = [json.loads(line) for line in out.out.splitlines()]
    assert [row["file"] for row in rows] == [str(a), str(b)]
    assert rows[0] == {"file": str(a), "tokens": "a",
                       "gestures": [{"kind": "arc", "direction": "right", "loops": 0,
                                     "start": 0, "end": 4}],
                       "motions": [{"kind": "walk", "loops": 0, "start_time": 0.0,
                                    "end_time": 0.4, "start": [200.0, 620.0],
                                    "end": [320.0, 620.0], "apex": [260.0, 580.0],
                                    "committed_at": 0.5}]}
    assert out.err == ""


def test_analyze_goes_on_after_a_bad_file(cli, tmp_path: Path, capsys) -> None:
    good = write(tmp_path / "good.yaml", good_session_data())
    bad = write(tmp_path / "bad.yaml", good_session_data(version=7))
    assert cli.main(["analyze", "--json", str(bad), str(good), str(tmp_path / "gone.yaml"),
                     str(good)]) == 2
    out = capsys.readouterr()
    assert [json.loads(line)["file"] for line in out.out.splitlines()] == [str(good)] * 2
    errors = out.err.splitlines()
    assert len(errors) == 2
    assert errors[0].startswith(f"{bad}: version 7")
    assert errors[1].startswith(f"{tmp_path / 'gone.yaml'}: no such file")


def test_analyze_table(cli, tmp_path: Path, capsys) -> None:
    good = write(tmp_path / "good.yaml", good_session_data())
    assert cli.main(["analyze", str(good)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == str(good)
    assert lines[1].split() == ["tokens", "a"]
    assert lines[2].split()[:3] == ["gesture", "arc", "right"]
    assert lines[3].split()[:2] == ["motion", "walk"]
    assert "0.000-0.400" in lines[3] and "(200, 620) -> (320, 620)" in lines[3]


@pytest.mark.parametrize("error", [RuntimeError("boom\nsecond line"), ZeroDivisionError(),
                                   RecursionError("deep"), IndexError("list index")])
def test_analyser_bug_is_one_line_internal_error(cli, tmp_path: Path, capsys,
                                                 monkeypatch: pytest.MonkeyPatch,
                                                 error: Exception) -> None:
    def broken(*args: object, **kwargs: object) -> Analysis:
        raise error

    monkeypatch.setattr(cli.pipeline, "analyze", broken)
    first = write(tmp_path / "first.yaml", good_session_data())
    assert cli.main(["analyze", "--json", str(first), str(first)]) == 2
    out = capsys.readouterr()
    lines = out.err.splitlines()
    assert len(lines) == 2 and out.out == ""
    assert all(line.startswith(f"{first}: internal error") for line in lines)


def test_nan_in_analysis_is_an_internal_error_not_bad_json(cli, tmp_path: Path, capsys,
                                                           monkeypatch) -> None:
    def nan_analysis(strokes, scene, config=None) -> Analysis:
        analysis = fake_analysis(strokes, scene)
        motion = Motion("jump", 0, 0.0, math.nan, (0.0, 0.0), (1.0, 0.0), (0.5, 9.0), "right")
        return Analysis(analysis.tokens, analysis.gestures, (motion,))

    monkeypatch.setattr(cli.pipeline, "analyze", nan_analysis)
    good = write(tmp_path / "good.yaml", good_session_data())
    assert cli.main(["analyze", "--json", str(good)]) == 2
    assert "internal error" in capsys.readouterr().err


# --- analyze with the real analyser -----------------------------------------------------

ODD_STROKES = {
    "no strokes": [],
    "empty stroke": [[]],
    "one point": [[[300, 600, 0]]],
    "pen held still": [[[300, 600, i / 100] for i in range(200)]],
    "repeated timestamps": [[[200 + 3 * i, 620 - (i % 7), 1.0] for i in range(80)]],
    "backwards timestamps": [[[200 + 3 * i, 620 - 40 * math.sin(i / 12), 5 - i / 60]
                              for i in range(80)]],
    # far off screen, up to the drawing range (doodles/sketch/clock.py: beyond it, an error)
    "far off screen": [[[-2e4, 2e4, 0], [2e4, -2e4, 0.5], [5e3, 3e3, 1.0]]],
    # as many points as a session may hold (doodles/io/session.py MAX_POINTS)
    "twelve thousand points": [[[200 + (i % 900), 620 - 60 * abs(math.sin(i / 40)), i / 200]
                                for i in range(12_000)]],
}


@pytest.mark.slow    # 12,000 points among them; tests/test_properties.py's raw points run here
@needs_analyser
def test_analyze_odd_but_valid_strokes(tmp_path: Path) -> None:
    files = []
    for i, strokes in enumerate(ODD_STROKES.values()):
        path = tmp_path / f"odd{i}.json"
        path.write_text(json.dumps(good_session_data(strokes=strokes)), encoding="utf-8")
        files.append(str(path))
    result = run_here("analyze", "--json", *files)
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    assert [row["file"] for row in rows] == files
    for row in rows:
        assert set(row) == {"file", "tokens", "gestures", "motions"}
        assert set(row["tokens"]) <= set("abefgh")


@needs_analyser
def test_analyze_real_good_and_bad_files(tmp_path: Path) -> None:
    good = write(tmp_path / "good.yaml", good_session_data())
    bad = write(tmp_path / "bad.yaml", good_session_data(level="a/b"))
    example = REPO_ROOT / "doodles" / "data" / "sessions" / "example.yaml"
    result = run_here("analyze", "--json", str(good), str(bad), str(example))
    assert result.returncode == 2
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    assert [row["file"] for row in rows] == [str(good), str(example)]
    assert result.stderr.splitlines() == [
        f"{bad}: level 'a/b' must be a plain name, not a path"]
    for row in rows:
        for motion in row["motions"]:
            assert set(motion) == {"kind", "loops", "start_time", "end_time", "start", "end",
                                   "apex", "committed_at"}
            # handed to the character live, never before its doodle was drawn (issue 14)
            assert motion["committed_at"] >= motion["end_time"] - 1e-6
    table = run_here("analyze", str(example))
    assert table.returncode == 0 and table.stdout.startswith(str(example))
