"""Absurd numbers and clocks (issue 13, "A hang"): a one-line error or a finite result, fast.

The class: work downstream (resampled samples, motion frames, GIF frames) grows with the
distances and times in a stroke, so a point at 1e308 px, a clock that starts at a Unix
epoch or reaches 1e300, a pen resting for a month or a million points made commands hang
or run out of memory. One mechanism closes it (doodles/sketch/clock.py), used wherever a
stroke comes in (a loaded session, pipeline.analyze, the 3D planner, the live pen's
PenTrack and the motion parser): time from the stroke's first point, never backwards,
rests bounded by sketch.rest_max_s in all; points beyond ±DRAWING_RANGE_PX and sessions
beyond MAX_POINTS / MAX_DRAWING_S refused in one line at load.

Figures (this machine, 2 shared cores): the largest accepted session, 12,000 points in
60 s of drawing (moves.yaml's points tiled: 209 motions, 4776 frames), loads in 0.06 s,
is analysed in 0.44 s and synthesised in 3.9 s; 60 s drawn slowly (352 points) in 1.2 s.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from conftest import REPO_ROOT, good_session_data

from doodles import cli
from doodles.config import default_config
from doodles.errors import DataError
from doodles.io import session as session_io
from doodles.io.session import load_session, session_from_data
from doodles.motion.synth.recover import RECOVER_S
from doodles.pipeline import analyze
from doodles.places import BUNDLED_SESSIONS
from doodles.services.scene import scene_for
from doodles.services.simulate import simulate_session
from doodles.sketch.clock import DRAWING_RANGE_PX, PenClock, session_strokes, stroke_times
from doodles.sketch.track import MAX_SAMPLES_PER_POINT, PenTrack

SKETCH = default_config().sketch
PAUSE, REST = SKETCH.pause_s, SKETCH.rest_max_s
EXAMPLE = yaml.safe_load((BUNDLED_SESSIONS / "example.yaml").read_text(encoding="utf-8"))
STROKE = EXAMPLE["strokes"][0]                     # two steps and a leap, 1.8 s
HALF = len(STROKE) // 2
CAMERA = yaml.safe_load((BUNDLED_SESSIONS / "demo3d.yaml").read_text(encoding="utf-8"))["camera"]


def with_times(times) -> list:
    return [[x, y, t] for (x, y, _), t in zip(STROKE, times, strict=True)]


def rested(seconds: float) -> list:
    """The example stroke with the pen resting `seconds` half-way through."""
    return with_times([t + (seconds if i >= HALF else 0.0) for i, (_, _, t) in enumerate(STROKE)])


REFUSED = {   # name: (strokes, mode, the one line's problem)
    "x at +-1e308": ([[[1e308, 600, 0], [-1e308, 600, 0.1], [300, 600, 0.2]]], "2d",
                     "strokes[0][0][0] is 1e+308 px, outside the drawing range ±20000 px"),
    "3d at +-1e308": ([[[200, 690, 0], [1e308, 600, 0.1], [-1e308, 500, 0.2]]], "3d",
                      "strokes[0][1][0] is 1e+308 px, outside the drawing range ±20000 px"),
    "5e9 px tall jump": ([[[200, 620, 0], [300, -5e9, 0.5], [400, 620, 1.0]]], "2d",
                         "strokes[0][1][1] is -5e+09 px, outside the drawing range ±20000 px"),
    "too many points": ([[[200 + i % 900, 620, i / 200] for i in range(12_001)]], "2d",
                        "has more than 12000 points"),
    "too long a drawing": ([[[200 + i, 620 - i % 40, i * 0.17] for i in range(400)]], "2d",
                           "has 68 s of drawing even with its rests shortened; "
                           "a session holds at most 60 s"),
    "many strokes, each with an hour's rest": (
        [[[200, 620, k * 7200.0], [300, 620, k * 7200.0 + 3600]] for k in range(20)], "2d",
        "has 104 s of drawing even with its rests shortened; a session holds at most 60 s"),
}
FINITE = {    # name: (strokes, mode); each loads and plays like a sane drawing
    "epoch clock": ([with_times([t + 1.7e9 for _, _, t in STROKE])], "2d"),
    "epoch clock in ms": ([with_times([1.7e12 + 1000 * t for _, _, t in STROKE])], "2d"),
    "clock reaching 1e300": ([with_times([t * 1e300 / STROKE[-1][2] for _, _, t in STROKE])],
                             "2d"),
    "clock jumping to 1e300": ([with_times([t for _, _, t in STROKE[:-1]] + [1e300])], "2d"),
    "negative clock": ([with_times([t - 1e300 for _, _, t in STROKE])], "2d"),
    "an hour's rest": ([rested(3600)], "2d"),
    "a month's rest": ([rested(30 * 86400)], "2d"),
    "strokes a month apart": ([STROKE, with_times([t + 2.6e6 for _, _, t in STROKE])], "2d"),
    "at the drawing range's corners": (
        [[[-DRAWING_RANGE_PX, DRAWING_RANGE_PX, 0], [0, -DRAWING_RANGE_PX, 0.5],
          [DRAWING_RANGE_PX, DRAWING_RANGE_PX, 1.0], [-DRAWING_RANGE_PX, -DRAWING_RANGE_PX, 1.5]]],
        "2d"),
    "3d epoch clock": ([with_times([t + 1.7e9 for _, _, t in STROKE])], "3d"),
    "3d month's rest": ([rested(30 * 86400)], "3d"),
    "3d at the drawing range's corners": (
        [[[-DRAWING_RANGE_PX, DRAWING_RANGE_PX, 0], [0, -DRAWING_RANGE_PX, 0.5],
          [DRAWING_RANGE_PX, DRAWING_RANGE_PX, 1.0]]], "3d"),
}


def session_file(tmp_path: Path, strokes, mode: str) -> Path:
    data = good_session_data(strokes=strokes, mode=mode)
    if mode == "3d":
        data["camera"] = CAMERA
    path = tmp_path / "absurd.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


# --- the clock ------------------------------------------------------------------------

def test_time_runs_from_the_first_point_whatever_the_origin() -> None:
    plain = stroke_times([t for _, _, t in STROKE], SKETCH)
    epoch = stroke_times([t + 1.7e9 for _, _, t in STROKE], SKETCH)
    assert plain[0] == epoch[0] == 0.0
    assert epoch == pytest.approx(plain, abs=1e-6)       # no digits lost to 1.7e9


def test_a_rest_stays_a_pause_but_rests_together_add_at_most_rest_max_s() -> None:
    assert stroke_times([0.0, 0.1, 3600.0], SKETCH) == pytest.approx([0, 0.1, 0.1 + PAUSE + REST])
    assert stroke_times([0.0, 1.0], SKETCH) == pytest.approx([0, 1.0])   # a real pause kept
    # later rests are bare pauses: still longer than pause_s' threshold, so still pauses
    many = stroke_times([k * 1e6 for k in range(10)], SKETCH)
    assert many[-1] == pytest.approx(REST + 9 * PAUSE)
    assert all(b - a >= PAUSE - 1e-12 for a, b in zip(many, many[1:], strict=False))


def test_backwards_repeated_and_non_finite_times_hold_the_clock() -> None:
    raw = [5.0, 4.0, 5.0, math.nan, 5.1, math.inf, -math.inf, 5.2, 1e308, -1e308]
    assert stroke_times(raw, SKETCH) == pytest.approx(
        [0, 0, 0, 0, 0.1, 0.1, 0.1, 0.2, 0.2 + PAUSE + REST, 0.2 + PAUSE + REST])


def test_one_timeline_for_a_session_and_it_is_idempotent() -> None:
    strokes = [[[0, 0, 1.7e9], [1, 1, 1.7e9 + 1]], [], [[2, 2, 1.7e9 + 86400], [3, 3, 1e300]]]
    once = session_strokes(strokes, SKETCH)
    assert [p[2] for s in once for p in s] == pytest.approx(
        [0, 1, 1 + REST, 1 + REST + PAUSE + REST])   # the wait between: at most REST
    assert session_strokes(once, SKETCH) == once


def test_a_clock_counting_milli_micro_or_nanoseconds_is_read_in_its_unit() -> None:
    plain = session_strokes([STROKE], SKETCH)
    for ticks_per_s, origin in ((1e3, 1.7e12), (1e6, 0.0), (1e9, 1.7e18)):
        strokes = [with_times([origin + ticks_per_s * t for _, _, t in STROKE])]
        times = [p[2] for p in session_strokes(strokes, SKETCH)[0]]
        assert times == pytest.approx([p[2] for p in plain[0]], abs=1e-3)


def test_a_clock_run_on_to_1e300_keeps_the_rhythm_at_a_pens_rate() -> None:
    """Read as seconds, each of its steps was a pause: the 1.8 s stroke lasted 26 s."""
    strokes = [with_times([t * 1e300 / STROKE[-1][2] for _, _, t in STROKE])]
    times = [p[2] for p in session_strokes(strokes, SKETCH)[0]]
    steps = sorted(b - a for a, b in zip(times, times[1:], strict=False))
    assert steps[(len(steps) - 1) // 2] == pytest.approx(1 / 60)
    plain = [t for _, _, t in STROKE]
    ratio = times[-1] / plain[-1]
    assert times == pytest.approx([ratio * t for t in plain], rel=1e-9, abs=1e-9)


def test_strokes_of_few_points_rests_and_the_live_pen_keep_seconds() -> None:
    # two points an hour apart: an hour's rest, whatever the other strokes
    few = session_strokes([[[0, 0, 0.0], [5, 0, 3600.0]]] * 3, SKETCH)
    assert [p[2] for p in few[0]] == pytest.approx([0.0, PAUSE + REST])
    # a drawn stroke with one long rest is in seconds
    assert session_strokes([rested(30.0)], SKETCH)[0][-1][2] == pytest.approx(
        STROKE[-1][2] - (STROKE[HALF][2] - STROKE[HALF - 1][2]) + PAUSE + REST)
    live = PenTrack(SKETCH)          # the app's own pen: seconds, even at 1 px per 0.3 s
    for i in range(10):
        live.add(300 + 3 * i, 600, 0.3 * i)
    assert live.ts[-1] == pytest.approx(2.7, abs=0.05)


def test_the_live_pen_and_a_replay_see_the_same_times() -> None:
    raw = rested(3600)
    live = PenTrack(SKETCH)
    for x, y, t in raw:
        live.add(x, y, t + 1.7e9)
    loaded = session_from_data(good_session_data(strokes=[raw]), "s").strokes[0]
    replayed = PenTrack(SKETCH)
    for x, y, t in loaded:
        replayed.add(x, y, t)
    assert live.ts == pytest.approx(replayed.ts, abs=1e-6) and live.xs == replayed.xs
    step = STROKE[HALF][2] - STROKE[HALF - 1][2]          # where the hour was added
    assert loaded[-1][2] == pytest.approx(STROKE[-1][2] - step + PAUSE + REST)


# --- bounded work -----------------------------------------------------------------------

def test_a_point_at_1e308_costs_nothing_and_the_walk_ends() -> None:
    """The hang: _walk's distance was infinite and its loop never ended."""
    track = PenTrack(SKETCH)
    made = [track.add(x, y, t) for x, y, t in
            [(300, 600, 0), (1e308, 600, 0.1), (-1e308, 600, 0.2), (math.inf, 0, 0.3),
             (DRAWING_RANGE_PX, -DRAWING_RANGE_PX, 0.4), (-DRAWING_RANGE_PX, 600, 0.5)]]
    assert made[1:4] == [0, 0, 0]                  # beyond the drawing range: ignored
    assert all(n <= MAX_SAMPLES_PER_POINT + 1 for n in made)


def test_motions_from_any_caller_last_as_drawn_not_as_the_clock_says() -> None:
    scene = scene_for("default", "default")
    plain = analyze([STROKE], scene).motions
    for strokes in ([with_times([t + 1.7e9 for _, _, t in STROKE])],
                    [with_times([t * 1e300 / STROKE[-1][2] for _, _, t in STROKE])],
                    [rested(30 * 86400)]):
        motions = analyze(strokes, scene).motions      # raw strokes, not through a file
        assert [m.kind for m in motions] == [m.kind for m in plain]
        assert sum(m.duration_s for m in motions) <= REST + PAUSE * len(STROKE)


def test_an_hours_rest_plays_like_the_longest_rest_there_is(tmp_path: Path) -> None:
    hour = simulate_session(load_session(session_file(tmp_path, [rested(3600)], "2d")))
    capped = simulate_session(session_from_data(
        good_session_data(strokes=[rested(PAUSE + REST)]), "s"))
    # (+ the recovery to standing after the stroke, doodles/motion/synth/recover.py)
    assert len(hour["frames"]) == len(capped["frames"]) \
        < 60 * (STROKE[-1][2] + PAUSE + REST + 1 + RECOVER_S)


# --- loading and every command ----------------------------------------------------------

@pytest.mark.parametrize("name", list(REFUSED))
def test_what_no_drawing_can_be_is_refused_in_one_line(tmp_path: Path, name: str) -> None:
    strokes, mode, problem = REFUSED[name]
    path = session_file(tmp_path, strokes, mode)
    with pytest.raises(DataError) as caught:
        load_session(path)
    assert str(caught.value) == f"{path}: {problem}"


def test_the_largest_accepted_session_loads() -> None:
    n = session_io.MAX_POINTS
    stroke = [[200 + i % 900, 620 - i % 50, i * session_io.MAX_DRAWING_S / n] for i in range(n)]
    session = session_from_data(good_session_data(strokes=[stroke]), "s")
    assert len(session.strokes[0]) == n and session.strokes[0][-1][2] < session_io.MAX_DRAWING_S


COMMANDS = {
    "analyze": lambda f, out: ["analyze", "--json", f],
    "simulate": lambda f, out: ["simulate", "--json", f],
    "render": lambda f, out: ["render", f, "--out", str(out / "a.gif"), "--size", "160x90"],
    "export": lambda f, out: ["export", f, "--out", str(out / "a.bvh")],
    "play": lambda f, out: ["play", "--headless", "--uncapped", f],
}


@pytest.mark.parametrize("command", list(COMMANDS))
@pytest.mark.parametrize("name", list(REFUSED)[:3])
def test_every_command_refuses_in_one_line(tmp_path: Path, capsys, command: str,
                                           name: str) -> None:
    strokes, mode, problem = REFUSED[name]
    path = session_file(tmp_path, strokes, mode)
    assert cli.main(COMMANDS[command](str(path), tmp_path)) == 2
    captured = capsys.readouterr()
    assert captured.err == f"{path}: {problem}\n" and captured.out == ""


# The picture and replay commands (0.5-2 s each) run with the long checks (-m slow);
# analyze and simulate of each stay here. (The 1e300 clock, read as seconds, played 26 s:
# 4-6 s of CPU, near the bound; read as a clock in no unit, doodles/sketch/clock.py, 0.9 s.)
FINITE_SLOW = {"render", "export", "play"}


@pytest.mark.parametrize("name,command", [
    pytest.param(name, command, id=f"{name}-{command}",
                 marks=[pytest.mark.slow] if command in FINITE_SLOW else [])
    for name in ["clock reaching 1e300", "a month's rest", "3d month's rest",
                 "3d at the drawing range's corners"]
    for command in ["analyze", "simulate", "render", "export", "play"]])
def test_every_command_gives_a_finite_result_quickly(tmp_path: Path, capsys, command: str,
                                                     name: str) -> None:
    strokes, mode = FINITE[name]
    path = session_file(tmp_path, strokes, mode)
    # the bound guards the hang and work growing with the numbers (issue 13: minutes), on
    # this process's own CPU time, which a busy machine (or a parallel test run) does not
    # inflate the way it does wall time
    start = time.process_time()
    status = cli.main(COMMANDS[command](str(path), tmp_path))
    captured = capsys.readouterr()
    assert time.process_time() - start < 5.0
    assert status == 0, captured.err
    if command == "export":                      # a BVH, 2D or 3D (issue 18): finite
        text = (tmp_path / "a.bvh").read_text(encoding="ascii")
        assert all(math.isfinite(float(v)) for v in text.partition("Frame Time:")[2].split())
    if command in ("analyze", "simulate", "play"):
        result = json.loads(captured.out.splitlines()[-1])   # strict JSON: no Infinity
        assert result


# four in the default run (an epoch, a clock in no unit, a rest, 3D), all with the long checks
FINITE_HERE = {"epoch clock", "clock reaching 1e300", "a month's rest", "3d month's rest"}


@pytest.mark.parametrize("name", [
    pytest.param(name, marks=[] if name in FINITE_HERE else [pytest.mark.slow])
    for name in FINITE])
def test_absurd_clocks_and_far_points_load_and_simulate_finitely(tmp_path: Path,
                                                                 name: str) -> None:
    strokes, mode = FINITE[name]
    session = load_session(session_file(tmp_path, strokes, mode))
    result = simulate_session(session, 30)
    text = json.dumps(result, allow_nan=False)               # every number finite
    assert result["frames"] and len(text) < 5_000_000
    drawn = sum(s[-1][2] - s[0][2] for s in session.strokes if s)
    assert drawn <= len(session.strokes) * (REST + PAUSE * len(STROKE))


def test_the_hang_is_gone_in_a_real_process(tmp_path: Path) -> None:
    path = session_file(tmp_path, *REFUSED["x at +-1e308"][:2])
    month = tmp_path / "month.json"
    month.write_text(json.dumps(good_session_data(strokes=[rested(30 * 86400)])), "utf-8")
    result = subprocess.run([sys.executable, str(REPO_ROOT / "main.py"), "analyze", str(path),
                             str(month)], capture_output=True, text=True, timeout=20)
    assert result.returncode == 2
    assert result.stderr.splitlines() == [f"{path}: {REFUSED['x at +-1e308'][2]}"]
    assert "motion" in result.stdout


def test_pen_clock_is_the_one_streaming_rule() -> None:
    clock = PenClock(SKETCH)
    raw = [0.0, 0.01, 0.5, 0.4, 7200.0, 7200.01, 1e300]
    assert [clock(t) for t in raw] == stroke_times(raw, SKETCH)
