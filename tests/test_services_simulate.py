"""The simulate service (doodles/services/simulate.py; README, "simulate --json"): a
version 1 session's JSON as it always was, a version 2 session's frames per character,
each the character alone with the strokes that drive it, from where the app stands it."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from doodles.cli import main
from doodles.io.level import load_level
from doodles.io.session import Session, character_session, load_session
from doodles.motion.simulate import simulate_motions
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from doodles.services.simulate import character_of, perform_cast, simulate_session

ROOT = Path(__file__).resolve().parent.parent
STEP = ((100.0, 620.0, 0.0), (140.0, 600.0, 0.2), (180.0, 620.0, 0.4))
LEAP = ((600.0, 620.0, 1.0), (650.0, 560.0, 1.3), (700.0, 620.0, 1.6))
STEP2 = ((180.0, 620.0, 2.0), (220.0, 600.0, 2.2), (260.0, 620.0, 2.4))
TWO = Session(level="default", character="default", mode="2d", strokes=(STEP, LEAP, STEP2),
              characters=("default", "stilts"), drives=(0, 1, 0))


def test_a_version_1_session_gives_the_json_it_always_did():
    session = load_session(ROOT / "doodles/data/sessions/walk.yaml")
    got = simulate_session(session, 30.0)
    assert sorted(got) == ["fps", "frames", "motions"]
    scene = scene_for(session.level, session.character)
    motions = analyze(session.strokes, scene).motions
    frames = simulate_motions(motions, character_of(session.character), scene, 30.0,
                              recover=True)
    assert got["motions"] == [m.to_json() for m in motions]
    assert got["frames"] == [f.to_json() for f in frames]


def test_a_version_2_session_gives_each_characters_frames():
    got = simulate_session(TWO, 30.0)
    assert got["version"] == 2 and got["fps"] == 30.0
    parts = got["characters"]
    assert [p["character"] for p in parts] == ["default", "stilts"]
    assert [p["strokes"] for p in parts] == [[0, 2], [1]]
    assert [len(p["motions"]) for p in parts] == [2, 1]
    for i, part in enumerate(parts):            # each is that character alone, as version 1
        alone = simulate_session(character_session(TWO, i), 30.0)
        assert part["motions"] == alone["motions"] and part["frames"] == alone["frames"]
    heights = [max(f["joints"]["ankle_l"][1] - f["joints"]["head"][1] for f in p["frames"])
               for p in parts]
    assert heights[1] > heights[0] + 20          # the second is the one on stilts


def test_a_character_with_no_strokes_stands_where_the_app_stands_it():
    idle = Session(level="default", character="default", mode="2d", strokes=(STEP,),
                   characters=("default", "default"), drives=(0,))
    first, second = perform_cast(idle, 30.0)
    assert second.motions == () and len(second.frames) == 1
    x = second.frames[0].joints["ankle_l"][0]
    start = load_level("default").cast_starts(2)[1]
    assert abs(x - start) < 15 and abs(x - first.frames[0].joints["ankle_l"][0]) > 100


def test_simulate_json_of_a_version_2_file(tmp_path: Path, capsys):
    data = {"format": "motion-doodles-session", "version": 2, "level": "default",
            "characters": ["default", "stilts"], "drives": [0, 1, 0], "mode": "2d",
            "strokes": [[list(p) for p in s] for s in TWO.strokes]}
    path = tmp_path / "two.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert main(["simulate", str(path), "--json", "--fps", "30"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(simulate_session(TWO, 30.0)))
    assert main(["simulate", str(path), "--fps", "30"]) == 0
    lines = capsys.readouterr().out.splitlines()
    kinds = [" ".join(m["kind"] for m in part["motions"]) for part in printed["characters"]]
    assert lines == [f"{path} [{name}]: {len(part['frames'])} frames at 30 fps; motions: {k}"
                     for part, name, k in zip(printed["characters"], ("default", "stilts"),
                                              kinds, strict=True)]
