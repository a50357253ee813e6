"""Every CLI command over a folder of broken and absurd files (issue 13, deliver 7).

Each row runs `python main.py COMMAND FILE` as a user would (cwd the repository, no
pygame banner hidden) and asserts the house rule for bad input: exit 2 with exactly one
line on stderr naming the file, or exit 0 with a valid, finite result (strict JSON with
no NaN or Infinity, a GIF or BVH file that decodes), never a traceback, and quickly.
"Quickly" is measured on the child's own CPU time (user + system, from wait4), which a
busy machine does not inflate the way it does wall time; a child that has not answered
after TIMEOUT_S of wall time is killed and counted as a hang. The child runs under an
address-space limit, so a file that makes the work grow with the numbers in it (issue 13:
7.5 GB for an epoch clock) fails its row instead of the machine.

The files are in tests/data/bad/ (made by make_bad_files.py there; levels and characters
are copied into $MOTION_DOODLES_HOME, where plain names are looked up). The big ones (a
100 MB YAML file, a million points) are made at test time. Rows run two at a time, all
collected rows at once, the first time any row's result is asked for.

The default run keeps a sample (SMOKE: a file for each kind of finding the issue names)
with analyze --json, scene --json of two broken levels and characters, and a few
command-line and output rows (SMOKE_MISC); every file with every command (analyze,
simulate, render, export, play, character new), every row and the big files are `slow`
(`python -m pytest -m slow tests/test_bad_input_table.py`, run by .ci/run: ~7 minutes).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml
from bvh import Bvh
from conftest import REPO_ROOT
from PIL import Image

BAD = REPO_ROOT / "tests" / "data" / "bad"
MAIN = REPO_ROOT / "main.py"
TIMEOUT_S = 20.0          # wall time before a child is killed and called a hang
CPU_BOUND_S = 5.0         # the bound: "within 5 s", on the child's own CPU time
MEMORY_LIMIT_BYTES = 2 << 30     # address space of each child (a normal run needs < 1 GB)
RSS_BOUND_MB = 1024.0
WORKERS = 2               # the machine has two cores, shared
MAX_FRAMES_PER_S = 600    # a result's frames: at most 10 minutes at its fps (long rests bounded)
HOME = Path(os.environ["MOTION_DOODLES_HOME"])
UMASK = os.umask(0o022)        # the only way to read it: set, then put back at once
os.umask(UMASK)
NEW_FILE_MODE = 0o666 & ~UMASK
GOOD_DRAWING = "doodles/data/sessions/characters/stilts-drawing.yaml"
SHIPPED_STILTS = REPO_ROOT / "doodles" / "data" / "characters" / "stilts.yaml"


def fingerprint(path: Path) -> tuple[str, str]:
    mode = os.lstat(path).st_mode
    if stat.S_ISLNK(mode):
        return "link", os.readlink(path)
    if stat.S_ISDIR(mode):
        return "folder", ""
    if stat.S_ISFIFO(mode):
        return "fifo", ""
    return "file", hashlib.sha256(path.read_bytes()).hexdigest()


def relative(path: Path) -> str:
    return str(path.relative_to(REPO_ROOT))


SESSIONS = sorted(relative(p) for p in (BAD / "sessions").iterdir())
LEVELS = sorted(p.stem for p in (BAD / "levels").glob("*.yaml"))
CHARACTERS = sorted(p.stem for p in (BAD / "characters").glob("*.yaml"))
# odd but valid: README says these are not errors, so they must work
MUST_WORK = {"good.yaml", "one-point.yaml", "no-strokes.yaml", "empty-stroke.yaml",
             "pen-still.yaml", "same-time.yaml", "backwards-times.yaml", "many-strokes.yaml",
             "3d-default-camera.yaml", "3d-good-camera.yaml"}
# broken for certain: README lists these kinds as bad input (exit 2); the rest (absurd but
# finite numbers and clocks, odd cameras) may be refused in one line or give a finite result
MUST_FAIL = {
    "truncated.yaml", "truncated.json", "binary.yaml", "latin1.yaml", "empty.yaml",
    "empty.json", "whitespace.yaml", "comment-only.yaml", "scalar.yaml", "list.yaml",
    "python-tag.yaml", "python-tag-point.yaml", "deep.yaml", "deep.json", "deep-point.yaml",
    "alias-bomb-points.yaml", "alias-bomb-nested.yaml", "recursive.yaml",
    "nan.yaml", "inf.yaml", "neg-inf-time.yaml", "float-overflow.yaml", "nan.json",
    "infinity.json", "float-overflow.json", "booleans.yaml", "bool-time.yaml",
    "bool-version.yaml", "strings.yaml", "null-number.yaml", "yes-no.yaml",
    "version-string.yaml", "version-2.yaml", "format-wrong.yaml", "missing-strokes.yaml",
    "strokes-dict.yaml", "strokes-string.yaml", "stroke-string.yaml", "point-dict.yaml",
    "point-short.yaml", "point-long.yaml", "level-number.yaml", "level-list.yaml",
    "character-null.yaml", "mode-4d.yaml", "mode-bool.yaml", "date-time.yaml",
    "unknown-level.yaml", "unknown-character.yaml", "path-level.yaml", "path-character.yaml",
    "path-level-home.yaml", "name-too-long.yaml", "camera-nan.yaml", "camera-fov-0.yaml",
    "camera-fov-1e308.yaml", "camera-fov-bool.yaml", "camera-fov-string.yaml",
    "camera-eye-is-target.yaml", "camera-up-along-view.yaml", "camera-up-zero.yaml",
    "camera-short.yaml", "camera-strings.yaml", "camera-string.yaml"}
assert MUST_WORK | MUST_FAIL <= {Path(p).name for p in SESSIONS}, "a listed file is missing"
# The default run's sample (issue 15: a suite one runs often): a good file and one file of
# each kind of finding of issue 13 (absurd places, a clock's epoch and month-long rests,
# nesting, an alias bomb, binary); the other findings' files (bigints, 1e300 clocks, NaN
# JSON, truncation, cameras) and every file with every command run in the slow run
# (.ci/run); tests/test_absurd_numbers.py and test_cli.py run the commands in-process.
SMOKE = {"good.yaml", "x-1e308.yaml", "epoch.yaml", "rest-month.yaml", "deep.yaml",
         "alias-bomb-points.yaml", "binary.yaml"}
SMOKE_DATA = {"bad-width-1e9", "bad-thigh-1e308"}
SMOKE_MISC = {"scene-json:level:../../etc/passwd", "args:render-fps-0", "args:unknown-command",
              "character-new:path-name", "render:out-session-yaml", "export:out-read-only"}
assert SMOKE <= {Path(p).name for p in SESSIONS}, "a smoke file is missing"
assert SMOKE_DATA <= set(LEVELS) | set(CHARACTERS), "a smoke level or character is missing"


@dataclass(frozen=True)
class Row:
    """One command line and what its answer must look like."""

    id: str
    args: tuple[str, ...]           # after main.py; "{out}" is the row's own empty folder
    check: str                      # the validator of a success (see CHECKS)
    names: tuple[str, ...]          # what the one error line must name (any of them)
    expect: str = "either"          # "either", "ok" (must be exit 0) or "bad" (exit 2)
    output: str = ""                # the file a success writes, in {out}
    setup: str = ""                 # what is in {out} before the run (see SETUPS)
    keeps: tuple[str, ...] = ()     # files of the repository the run must leave as they are
    slow: bool = False


@dataclass
class Outcome:
    code: int | None                # None: killed after TIMEOUT_S
    stdout: str
    stderr: str
    cpu_s: float
    wall_s: float
    peak_rss_mb: float
    out: Path
    before: dict = field(default_factory=dict)   # setup files: name -> (kind, sha256)


# --- the rows ---------------------------------------------------------------------------

def expectation(path: str) -> str:
    name = Path(path).name
    if name in MUST_WORK:
        return "ok"
    return "bad" if name in MUST_FAIL else "either"


def session_commands(path: str, tag: str) -> list[tuple[str, tuple[str, ...], str, str, bool]]:
    """(command id, args, check, output, slow) for every command that reads a session."""
    return [
        ("analyze-json", ("analyze", "--json", path), "analyze-json", "", False),
        # slow too: tests/test_absurd_numbers.py runs simulate (and every other command) over
        # the absurd clocks and places in the default run; a refusal is analyze's reader's
        ("simulate-json", ("simulate", "--json", path), "simulate-json", "", True),
        ("analyze", ("analyze", path), "analyze", "", True),
        ("render", ("render", path, "--out", "{out}/a.gif"), "gif", "a.gif", True),
        ("export-gif", ("export", path, "--out", "{out}/a.gif"), "gif", "a.gif", True),
        ("export-mp4", ("export", path, "--out", "{out}/a.mp4"), "mp4", "a.mp4", True),
        ("export-bvh", ("export", path, "--out", "{out}/a.bvh"), "bvh", "a.bvh", True),
        ("play", ("play", "--headless", "--uncapped", path), "play", "", True),
        ("character-new", ("character", "new", path, "--name", f"tbl-{tag}"), "character",
         "", True),
    ]


def session_rows(path: str, expect: str, names: tuple[str, ...] = (), *,
                 all_slow: bool = False) -> list[Row]:
    tag = re.sub(r"[^A-Za-z0-9]+", "-", Path(path).stem)[:40]
    rows = []
    for command, args, check, output, slow in session_commands(path, tag):
        slow = slow or Path(path).name not in SMOKE
        row_expect = expect
        if expect == "ok" and command == "character-new":    # it wants seven strokes
            row_expect = "either"
        # a refusal of the output (its format, its folder) names the output file
        rows.append(Row(f"{command}:{Path(path).name}", args, check,
                        (path, *names, *([output] if output else [])), row_expect, output,
                        slow=slow or all_slow))
    return rows


def scene_rows() -> list[Row]:
    rows = []
    for flag, names in (("--level", LEVELS), ("--character", CHARACTERS)):
        for name in names:
            where = (name, flag)
            rows.append(Row(f"scene-json:{flag[2:]}:{name}", ("scene", flag, name, "--json"),
                            "scene-json", where, slow=name not in SMOKE_DATA))
            rows.append(Row(f"scene:{flag[2:]}:{name}", ("scene", flag, name), "scene", where,
                            slow=True))
    for flag, name in (("--level", "../../etc/passwd"), ("--level", "no-such-level"),
                       ("--character", "/etc/passwd"), ("--character", "no-such-one"),
                       ("--level", "a" * 300)):
        row_id = f"scene-json:{flag[2:]}:{name[:20]}"
        rows.append(Row(row_id, ("scene", flag, name, "--json"), "scene-json",
                        (name[:64], flag), "bad", slow=row_id not in SMOKE_MISC))
    return rows


def uses_rows() -> list[Row]:
    """Sessions that name each bad level and character: the data reaches every command."""
    rows = []
    for what, names in (("level", LEVELS), ("character", CHARACTERS)):
        for name in names:
            path = str(USES_DIR / f"uses-{what}-{name}.yaml")
            rows += session_rows(path, "either", (name,), all_slow=True)
    return rows


def misc_rows() -> list[Row]:
    """The command line and the output's place; those not in SMOKE_MISC run when slow."""
    return [dataclasses.replace(row, slow=row.id not in SMOKE_MISC) for row in _misc_rows()]


def _misc_rows() -> list[Row]:
    good = relative(BAD / "sessions" / "good.yaml")
    return [
        # argparse: one line too (issue 13: "argparse errors are two lines")
        Row("args:render-fps-0", ("render", good, "--out", "{out}/a.gif", "--fps", "0"), "gif",
            ("--fps",), "bad"),
        Row("args:render-size", ("render", good, "--out", "{out}/a.gif", "--size", "1e9x1"),
            "gif", ("--size",), "bad"),
        Row("args:simulate-fps", ("simulate", good, "--fps", "fast"), "simulate-json",
            ("--fps",), "bad"),
        Row("args:analyze-no-file", ("analyze",), "analyze", ("FILE", "file"), "bad"),
        Row("args:unknown-command", ("frobnicate",), "analyze", ("frobnicate",), "bad"),
        Row("args:export-no-out", ("export", good), "gif", ("--out",), "bad"),
        # character new: never over a shipped character, never a path as a name
        Row("character-new:shipped-name", ("character", "new", GOOD_DRAWING, "--name", "stilts"),
            "character", ("stilts",), "bad", keeps=(relative(SHIPPED_STILTS),)),
        Row("character-new:path-name",
            ("character", "new", GOOD_DRAWING, "--name", "../../evil"), "character",
            ("evil", "--name"), "bad"),
        Row("character-new:good", ("character", "new", GOOD_DRAWING, "--name", "tbl-good"),
            "character", (GOOD_DRAWING,), "ok"),
        # where the result goes: never replace what the child did not choose to replace
        Row("render:out-session-yaml", ("render", good, "--out", "{out}/keep.yaml"), "gif",
            ("keep.yaml",), "bad", setup="session"),
        Row("render:out-bvh-suffix", ("render", good, "--out", "{out}/a.bvh"), "bvh",
            ("a.bvh",), output="a.bvh"),
        Row("render:out-fifo", ("render", good, "--out", "{out}/pipe.gif"), "gif",
            ("pipe.gif",), "bad", setup="fifo"),
        Row("export:out-folder", ("export", good, "--out", "{out}/folder.gif"), "gif",
            ("folder.gif",), "bad", setup="folder"),
        Row("export:out-read-only", ("export", good, "--out", "{out}/ro.gif"), "gif",
            ("ro.gif",), "bad", setup="read-only"),
        Row("export:out-missing-folder", ("export", good, "--out", "{out}/nope/a.gif"), "gif",
            ("nope",), "bad"),
        Row("render:out-link-to-folder", ("render", good, "--out", "{out}/link.gif"), "gif",
            ("link.gif",), "bad", setup="link-to-folder"),
        Row("export-bvh:out-missing-folder", ("export", good, "--out", "{out}/nope/a.bvh"),
            "bvh", ("nope",), "bad"),
    ]


def big_rows() -> list[Row]:
    rows = []
    for name in ("huge-100mb.yaml", "million-points.json"):
        path = str(BIG_DIR / name)
        rows += [row for row in session_rows(path, "either", all_slow=True)
                 if not row.id.startswith(("character-new", "export-mp4", "analyze:"))]
    return rows


USES_DIR = Path(tempfile.gettempdir()) / f"doodles-bad-table-{os.getpid()}"
BIG_DIR = USES_DIR / "big"
ROWS: list[Row] = ([row for path in SESSIONS for row in session_rows(path, expectation(path))]
                   + scene_rows() + misc_rows() + uses_rows() + big_rows())
assert len({row.id for row in ROWS}) == len(ROWS), "row ids must be unique"
assert SMOKE_MISC <= {row.id for row in ROWS}, "a smoke row is missing"
KEPT = {path: fingerprint(REPO_ROOT / path) for row in ROWS for path in row.keeps}


def params(rows: list[Row]) -> list:
    return [pytest.param(row, id=row.id, marks=[pytest.mark.slow] if row.slow else [])
            for row in rows]


# --- running them -----------------------------------------------------------------------

def child_environment() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYGAME_HIDE_SUPPORT_PROMPT", None)     # run as a user would: banner and all
    # nothing written into the checkout: compiled modules go to the run's folder
    # (tests/conftest.py: compiled once, not by every child) or, without it, nowhere
    if not env.get("PYTHONPYCACHEPREFIX"):
        env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def limit_memory() -> None:     # runs in the child, before exec
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))


# The child's peak memory is its own VmHWM, written at exit: wait4's ru_maxrss also counts
# the pages a forked child inherited from this (large) pytest process before its exec.
LAUNCH = """
import atexit, os, runpy, sys
def _peak():
    with open("/proc/self/status") as status:
        kb = next((line.split()[1] for line in status if line.startswith("VmHWM")), "0")
    with open(os.environ["DOODLES_PEAK_FILE"], "w") as out:
        out.write(kb)
if os.path.exists("/proc/self/status"):
    atexit.register(_peak)
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


def start(row: Row, out: Path, env: dict[str, str]):
    args = [a.replace("{out}", str(out)) for a in row.args]
    stdout, stderr = tempfile.TemporaryFile(), tempfile.TemporaryFile()
    env = {**env, "DOODLES_PEAK_FILE": str(out.with_name(out.name + ".peak"))}
    proc = subprocess.Popen([sys.executable, "-c", LAUNCH, str(MAIN), *args], cwd=REPO_ROOT,
                            env=env, stdin=subprocess.DEVNULL, stdout=stdout, stderr=stderr,
                            preexec_fn=limit_memory)
    return proc, stdout, stderr, time.monotonic()


def peak_mb(out: Path) -> float:
    try:
        return int(out.with_name(out.name + ".peak").read_text()) / 1024.0
    except (OSError, ValueError):
        return 0.0          # killed before it could say: the hang or the exit code tells


def finish(proc, stdout, stderr, began: float, status: int, usage, killed: bool,
           out: Path, before: dict) -> Outcome:
    proc.returncode = os.waitstatus_to_exitcode(status)   # reaped here, by wait4
    texts = []
    for handle in (stdout, stderr):
        handle.seek(0)
        texts.append(handle.read().decode("utf-8", "replace"))
        handle.close()
    return Outcome(None if killed else proc.returncode, texts[0], texts[1],
                   usage.ru_utime + usage.ru_stime, time.monotonic() - began,
                   peak_mb(out), out, before)


def run_rows(rows: list[Row], root: Path) -> dict[str, Outcome]:
    """Run rows WORKERS at a time; each child reaped with wait4 for its CPU time and RSS."""
    env, pending, running, results = child_environment(), list(rows), {}, {}
    while pending or running:
        while pending and len(running) < WORKERS:
            row = pending.pop(0)
            out = root / re.sub(r"[^A-Za-z0-9._-]+", "_", row.id)
            out.mkdir(parents=True)
            before = SETUPS[row.setup](out) if row.setup else {}
            running[row.id] = (*start(row, out, env), out, before, False)
        reaped = False
        for row_id, (proc, so, se, began, out, before, killed) in list(running.items()):
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                results[row_id] = finish(proc, so, se, began, status, usage, killed, out, before)
                del running[row_id]
                reaped = True
            elif not killed and time.monotonic() - began > TIMEOUT_S:
                os.kill(proc.pid, signal.SIGKILL)
                running[row_id] = (proc, so, se, began, out, before, True)
        if not reaped:
            time.sleep(0.01)
    return results


_RESULTS: dict[str, Outcome] = {}


@pytest.fixture(scope="module")
def bad_data():
    """The bad levels and characters where plain names are looked up, the sessions that
    use them, and the big files; removed afterwards."""
    copied = []
    for kind in ("levels", "characters"):
        (HOME / kind).mkdir(parents=True, exist_ok=True)
        for source in (BAD / kind).glob("*.yaml"):
            copied.append(HOME / kind / source.name)
            shutil.copyfile(source, copied[-1])
    USES_DIR.mkdir(parents=True, exist_ok=True)
    for what, names in (("level", LEVELS), ("character", CHARACTERS)):
        for name in names:
            data = {"format": "motion-doodles-session", "version": 1, "level": "default",
                    "character": "default", "mode": "2d", what: name,
                    "strokes": [[[200, 620, 0.0], [230, 590, 0.1], [260, 580, 0.2],
                                 [290, 590, 0.3], [320, 620, 0.4]]]}
            (USES_DIR / f"uses-{what}-{name}.yaml").write_text(yaml.safe_dump(data),
                                                                 encoding="utf-8")
    yield
    for path in copied:
        path.unlink(missing_ok=True)
    for made in (HOME / "characters").glob("tbl-*"):
        made.unlink()
    shutil.rmtree(USES_DIR, ignore_errors=True)


def make_big_files() -> None:
    """A 100 MB YAML session and a one-million-point stroke (issue 13: over a minute each)."""
    BIG_DIR.mkdir(parents=True, exist_ok=True)
    head = ("format: motion-doodles-session\nversion: 1\nlevel: default\ncharacter: default\n"
            "mode: 2d\nstrokes:\n- ")
    line = "- [200, 620, 0.5]\n  "
    count = 100_000_000 // len(line)
    (BIG_DIR / "huge-100mb.yaml").write_text(head + line * count + "- [320, 620, 1]\n",
                                             encoding="utf-8")
    i = np.arange(1_000_000)
    x = 200 + (i % 2000) * 0.5
    y = 620 - 40 * np.abs(np.sin(i * np.pi / 100))
    # a long wavy stroke: arcs one after another, 200 points a second
    points = np.column_stack([x, np.round(y, 2), i / 200.0])
    body = ",".join(f"[{a:g},{b:g},{c:g}]" for a, b, c in points.tolist())
    (BIG_DIR / "million-points.json").write_text(
        '{"format":"motion-doodles-session","version":1,"level":"default","character":'
        '"default","mode":"2d","strokes":[[' + body + "]]}", encoding="utf-8")


@pytest.fixture(scope="module")
def table(request, bad_data, tmp_path_factory) -> dict[str, Outcome]:
    """The outcome of every collected row of this module, run once, together."""
    wanted = [item.callspec.params["row"] for item in request.session.items
              if item.module is request.module and hasattr(item, "callspec")
              and "row" in item.callspec.params]
    todo = [row for row in wanted if row.id not in _RESULTS
            and not (row.check == "mp4" and not has_mp4())]
    if any(str(BIG_DIR) in " ".join(row.args) for row in todo):
        make_big_files()
    _RESULTS.update(run_rows(todo, tmp_path_factory.mktemp("rows")))
    return _RESULTS


def has_mp4() -> bool:
    import importlib.util
    return importlib.util.find_spec("imageio_ffmpeg") is not None


# --- what is in {out} before a run, and must be there after it --------------------------

def setup_files(make: Callable[[Path], None]) -> Callable[[Path], dict]:
    def setup(out: Path) -> dict:
        make(out)
        return {p.name: fingerprint(p) for p in out.iterdir()}
    return setup


def _session(out: Path) -> None:
    shutil.copyfile(BAD / "sessions" / "good.yaml", out / "keep.yaml")


def _read_only(out: Path) -> None:
    (out / "ro.gif").write_bytes(b"GIF89a an old picture")
    os.chmod(out / "ro.gif", 0o444)


def _link_to_folder(out: Path) -> None:
    (out / "real-folder").mkdir()
    (out / "link.gif").symlink_to(out / "real-folder")


SETUPS = {"session": setup_files(_session),
          "fifo": setup_files(lambda o: os.mkfifo(o / "pipe.gif")),
          "folder": setup_files(lambda o: (o / "folder.gif").mkdir()),
          "read-only": setup_files(_read_only), "link-to-folder": setup_files(_link_to_folder)}


# --- what a success must look like -------------------------------------------------------

def refuse_constant(name: str) -> float:
    raise ValueError(f"{name} in JSON output")


def finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{text} in JSON output is not finite")
    return value


def strict_json(text: str):
    return json.loads(text, parse_constant=refuse_constant, parse_float=finite_float)


# a number printed as nan or inf, not a file name that has the word in it ("ground-nan.yaml")
NOT_FINITE_WORD = re.compile(r"(?<![\w.-])[-+]?(nan|inf|infinity)(?![\w.-])", re.IGNORECASE)


def check_analyze(row: Row, o: Outcome) -> None:
    lines = o.stdout.splitlines()
    assert lines and lines[0] == row.args[-1], "the table starts with the file's name"
    assert not NOT_FINITE_WORD.search(o.stdout), "a number that is not finite in the table"


def check_analyze_json(row: Row, o: Outcome) -> None:
    lines = o.stdout.splitlines()
    assert len(lines) == 1, f"one JSON line per file, got {len(lines)}"
    data = strict_json(lines[0])
    assert data["file"] == row.args[-1]
    assert isinstance(data["tokens"], str) and isinstance(data["gestures"], list)
    assert isinstance(data["motions"], list)


def check_frames(frames: int, fps: float) -> None:
    assert 0 <= frames <= MAX_FRAMES_PER_S * fps, f"{frames} frames at {fps} fps: unbounded"


def check_simulate_json(row: Row, o: Outcome) -> None:
    data = strict_json(o.stdout)
    assert isinstance(data["frames"], list) and isinstance(data["motions"], list)
    check_frames(len(data["frames"]), data["fps"])


def check_play(row: Row, o: Outcome) -> None:
    lines = o.stdout.strip().splitlines()
    assert lines, "play --headless prints one JSON line"
    data = strict_json(lines[-1])
    assert set(data) >= {"frames", "frame_ms_p50", "frame_ms_p99"}
    check_frames(data["frames"], 60)


def check_scene_json(row: Row, o: Outcome) -> None:
    data = strict_json(o.stdout)
    for key in ("width", "height", "ground_y", "start_x", "jump_threshold", "max_step_length"):
        assert isinstance(data[key], (int, float)), key
    assert data["width"] > 0 and data["height"] > 0


def check_scene(row: Row, o: Outcome) -> None:
    assert len(o.stdout.splitlines()) == 1, "one readable line"
    assert not NOT_FINITE_WORD.search(o.stdout), "a number that is not finite in the line"


def wrote_line(row: Row, o: Outcome) -> None:
    lines = o.stdout.splitlines()
    assert len(lines) == 1 and lines[0].startswith("wrote "), \
        f"stdout must be the one 'wrote' line, not {o.stdout[:200]!r}"


def check_gif(row: Row, o: Outcome) -> None:
    wrote_line(row, o)
    data = (o.out / row.output).read_bytes()
    assert data[:6] in (b"GIF87a", b"GIF89a") and data.endswith(b";"), "not a whole GIF"
    with Image.open(o.out / row.output) as image:
        assert image.format == "GIF" and image.n_frames >= 1


def check_mp4(row: Row, o: Outcome) -> None:
    wrote_line(row, o)
    data = (o.out / row.output).read_bytes()
    assert data[4:8] == b"ftyp" and len(data) > 1000, "not an MP4"


def check_bvh(row: Row, o: Outcome) -> None:
    wrote_line(row, o)
    text = (o.out / row.output).read_text(encoding="ascii")
    assert text.startswith("HIERARCHY"), "not a BVH file"
    channels = sum(int(n) for n in re.findall(r"CHANNELS\s+(\d+)", text))
    head, _, motion = text.partition("MOTION")
    frames_line, time_line, *rows = motion.strip().splitlines()
    frames = int(frames_line.split(":")[1])
    frame_time = finite_float(time_line.split(":")[1])
    assert frames >= 1 and len(rows) == frames and frame_time > 0
    check_frames(frames, 1 / frame_time)
    for line in rows:
        values = [finite_float(v) for v in line.split()]
        assert len(values) == channels
    assert Bvh(text).nframes == frames      # an independent reader agrees


def check_character(row: Row, o: Outcome) -> None:
    name = row.args[row.args.index("--name") + 1]
    made = HOME / "characters" / f"{name}.yaml"
    assert made.is_file(), f"{made} was not written"
    assert isinstance(yaml.safe_load(made.read_text(encoding="utf-8")), dict)
    assert stat.S_IMODE(made.stat().st_mode) == NEW_FILE_MODE, "a new file has the umask's mode"


CHECKS: dict[str, Callable[[Row, Outcome], None]] = {
    "analyze": check_analyze, "analyze-json": check_analyze_json,
    "simulate-json": check_simulate_json, "play": check_play, "scene-json": check_scene_json,
    "scene": check_scene, "gif": check_gif, "mp4": check_mp4, "bvh": check_bvh,
    "character": check_character}


# --- the table ---------------------------------------------------------------------------

def describe(row: Row, o: Outcome) -> str:
    """One line (pytest -rf shows it whole): the answer, then the command."""
    first = (o.stderr.strip().splitlines() or [""])[0][:240]
    return (f" | exit {o.code}, {o.cpu_s:.1f} s CPU, {o.wall_s:.1f} s wall, "
            f"{o.peak_rss_mb:.0f} MB, stderr {first!r} | main.py "
            f"{' '.join(a[:80] for a in row.args)}")


@pytest.mark.parametrize("row", params(ROWS))
def test_bad_input_row(row: Row, table: dict[str, Outcome]) -> None:
    if row.check == "mp4" and not has_mp4():
        pytest.skip("MP4 export needs imageio-ffmpeg (the mp4 extra)")
    o = table[row.id]
    info = describe(row, o)
    assert o.code is not None, f"no answer within {TIMEOUT_S:.0f} s (killed): a hang{info}"
    assert "Traceback" not in o.stderr, f"a traceback{info}"
    assert o.code in (0, 2), f"exit status must be 0 or 2{info}"
    if row.expect != "either":
        assert o.code == {"ok": 0, "bad": 2}[row.expect], f"expected {row.expect}{info}"
    if o.code == 2:
        lines = o.stderr.strip().splitlines()
        assert len(lines) == 1, f"exactly one line on stderr, got {len(lines)}{info}"
        assert any(name in lines[0] for name in row.names), f"the line names {row.names}{info}"
        assert "internal error" not in lines[0], f"bad data is not a bug{info}"
    else:
        assert o.stderr.strip() == "", f"a success prints nothing on stderr{info}"
        try:
            CHECKS[row.check](row, o)
        except (AssertionError, ValueError, KeyError, OSError, IndexError) as exc:
            why = (str(exc).splitlines() or [type(exc).__name__])[0]
            raise AssertionError(f"exit 0 but not a valid finite result: {why}{info}") from None
    assert o.cpu_s < CPU_BOUND_S, f"took more than {CPU_BOUND_S:.0f} s of CPU{info}"
    assert o.peak_rss_mb < RSS_BOUND_MB, f"used more than {RSS_BOUND_MB:.0f} MB{info}"
    left = {p.name: fingerprint(p) for p in o.out.iterdir()}
    expected = dict(o.before)
    if o.code == 0 and row.output:
        expected[row.output] = left.get(row.output)
    assert left == expected, f"{o.out} must hold only the result and what was there " \
                             f"before, unchanged: {sorted(set(left) ^ set(expected))}{info}"
    for path in row.keeps:
        assert fingerprint(REPO_ROOT / path) == KEPT[path], f"{path} was changed{info}"
    strays = [p.name for p in (HOME / "characters").glob(".*")]
    assert not strays, f"temporary files left in {HOME / 'characters'}: {strays}{info}"
