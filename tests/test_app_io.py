"""The app's files and command line: headless play, no display, atomic saves, sounds, demos."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from doodles.app import sound
from doodles.app.live import record_of
from doodles.app.player import schedule
from doodles.config import default_config
from doodles.io.session import load_session
from doodles.motion.synth.registry import SOUNDS, default_registry
from doodles.pipeline import analyze
from doodles.places import BUNDLED_SESSIONS
from doodles.services.scene import scene_for

ROOT = Path(__file__).resolve().parent.parent
SESSIONS = BUNDLED_SESSIONS


def run_main(
    *args: str, env: dict | None = None, timeout: float = 60
) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(ROOT / "main.py"), *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        cwd=ROOT,
    )


def test_headless_uncapped_play_prints_one_json_line():
    done = run_main("play", "doodles/data/sessions/example.yaml", "--headless", "--uncapped")
    assert done.returncode == 0, done.stderr
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    assert len(lines) == 1
    result = json.loads(lines[0])
    assert set(result) == {"frames", "frame_ms_p50", "frame_ms_p99"}
    assert result["frames"] > 60 and 0 < result["frame_ms_p50"] <= result["frame_ms_p99"]


def test_play_of_a_bad_file_is_one_line_and_status_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("hello: [", encoding="utf-8")
    done = run_main("play", str(bad), "--headless", "--uncapped")
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1


def test_no_display_says_so_in_one_line():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["SDL_VIDEODRIVER"] = "x11"
    done = run_main(env=env)
    assert done.returncode == 1
    ours = [line for line in done.stderr.splitlines() if "Motion Doodles" in line]
    assert len(ours) == 1
    assert "motion-doodles render demo --out demo.gif" in ours[0]


SAVER = """
import sys
sys.path.insert(0, {root!r})
from pathlib import Path
import numpy as np
from doodles.app.live import StrokeRecord
from doodles.app.store import AutosaveText
from doodles.io.atomic import write_atomic
texts, strokes, path = AutosaveText(), (), Path({path!r})
for n in range(1, 100000):
    pts = np.column_stack([np.arange(3000.0), np.full(3000, 600.0), np.arange(3000) / 100])
    strokes = strokes + (StrokeRecord(pts, (), ()),)
    text = texts.text("default", "default", strokes)
    print("saving", n, flush=True)       # the parent kills on this line: during this save
    write_atomic(path, text)             # what the saver thread does
    print("saved", n, flush=True)
"""


def test_killing_it_during_a_save_loses_nothing_saved_before(tmp_path):
    """The child says when a save starts; it is killed then, so every kill lands in (or
    just before) a save of a bigger page, whatever the machine's speed."""
    target = tmp_path / "autosave.json"
    script = SAVER.format(root=str(ROOT), path=str(target))
    for kill_at in (2, 5):
        target.unlink(missing_ok=True)
        proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                                text=True)
        assert proc.stdout is not None
        saved = 0
        for line in proc.stdout:
            word, n = line.split()
            if word == "saved":
                saved = int(n)
            elif int(n) == kill_at:
                proc.send_signal(signal.SIGKILL)
                break
        proc.communicate()
        assert saved == kill_at - 1
        # never a broken or half-written file: the last finished save, or the one killed
        # (read as JSON: the page outgrows what a session may hold for the commands,
        # doodles/io/session.py MAX_POINTS, within a few saves)
        data = json.loads(target.read_text(encoding="utf-8"))
        assert data["format"] == "motion-doodles-session"
        assert len(data["strokes"]) in (saved, saved + 1)   # every finished save is there
        assert all(len(s) == 3000 for s in data["strokes"])


def test_sounds_are_made_with_numpy_and_silence_is_fine():
    for name, synth in sound.SYNTHS.items():
        wave = synth(22050)
        assert np.all(np.isfinite(wave)) and np.max(np.abs(wave)) <= 1.0
        assert np.sqrt(np.mean(wave**2)) > 0.02, name  # audible
    silent = sound.Sounds(22050, 0.5, enabled=False)
    silent.play("spring")  # no device: nothing, no error
    assert not silent.available
    # every sound a controller file may name is made, and every motion names one
    assert set(SOUNDS) == set(sound.SYNTHS)
    registry = default_registry()
    assert {registry.sound_of(kind) for kind in registry.kinds()} == set(sound.SYNTHS)
    assert registry.sound_of("back-flip") == "whoosh" and registry.sound_of("hop") == "spring"


def test_bundled_demo_sessions_show_their_moves():
    scene = scene_for()
    kinds = {
        name: [
            m.kind for m in analyze(load_session(SESSIONS / f"{name}.yaml").strokes, scene).motions
        ]
        for name in ("demo", "walk", "flips", "moves")
    }
    assert set(kinds["walk"]) == {"walk"} and len(kinds["walk"]) >= 6
    assert {"front-flip", "back-flip"} <= set(kinds["flips"])
    assert set(kinds["moves"]) == {
        "walk",
        "tiptoe",
        "stomp",
        "jump",
        "leap",
        "moonwalk",
        "hop",
        "shuffle",
        "slide",
        "front-flip",
        "back-flip",
        "jump-stomp",
        "stiff-walk",
    }
    assert len(kinds["demo"]) >= 5


def test_live_analysis_matches_the_batch_pipeline():
    config, scene = default_config(), scene_for()
    for name in ("demo", "moves"):
        session = load_session(SESSIONS / f"{name}.yaml")
        live = []
        for i, stroke in enumerate(session.strokes):
            live += [m.to_json() for m in record_of(stroke, i, scene, config).motions]
        assert live == [m.to_json() for m in analyze(session.strokes, scene, config).motions]


def test_playback_keeps_timing_and_caps_long_pauses():
    params = default_config().app
    strokes = [
        [[0, 0, 0.0], [1, 0, 0.5]],
        [[2, 0, 100.0], [3, 0, 100.25]],
        [[4, 0, 0.0], [5, 0, 0.1]],
    ]
    steps = schedule(strokes, params)
    downs = [s.at_s for s in steps if s.kind == "down"]
    assert downs[1] - downs[0] == pytest.approx(0.5 + params.stroke_gap_max_s)
    assert downs[2] - downs[1] == pytest.approx(0.25 + params.stroke_gap_default_s)
    moves = [s for s in steps if s.kind == "move"]
    assert moves[0].at_s - downs[0] == pytest.approx(0.5)
