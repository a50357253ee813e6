"""Issue 13: every value of the settings, a level and a character has a kind and a range,
and no data file can hang, exhaust or crash the reader (size, depth, aliases, digits).

Each bad value is one DataError line naming the file and the key; `scene` turns it into
one line on stderr and exit status 2.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
import os
import subprocess
import sys
import time
import typing
from pathlib import Path

import pytest
import yaml

from doodles.character.model import character_from_dict
from doodles.config import (
    CONFIG_PATH,
    FALLBACK,
    MAX_DEPTH,
    MAX_FILE_BYTES,
    AppParams,
    MotionParams,
    SketchParams,
    load_config,
    read_yaml,
    setting_limits,
)
from doodles.errors import DataError
from doodles.io.character import load_character
from doodles.io.level import load_level
from doodles.io.names import CHARACTERS_DIR, LEVELS_DIR

ROOT = Path(__file__).resolve().parents[1]
RAW_CONFIG = yaml.safe_load(CONFIG_PATH.read_text(encoding="utf-8"))
LEVEL = yaml.safe_load((LEVELS_DIR / "park.yaml").read_text(encoding="utf-8"))
CHARACTER = yaml.safe_load((CHARACTERS_DIR / "default.yaml").read_text(encoding="utf-8"))
HUGE_INT = 10**400                     # a valid YAML int that overflows float()


def one_line_error(call, *args) -> str:
    with pytest.raises(DataError) as caught:
        call(*args)
    message = str(caught.value)
    assert "\n" not in message
    return message


# --- settings -------------------------------------------------------------------------

def test_every_setting_has_a_range_from_its_unit_or_its_own() -> None:
    for cls in (SketchParams, MotionParams, AppParams):
        hints = typing.get_type_hints(cls)
        loose = [f.name for f in dataclasses.fields(cls)
                 if hints[f.name] in (int, float)
                 and setting_limits(f.name, hints[f.name]) is FALLBACK]
        assert loose == [], f"settings with no range rule: {loose}"


def test_every_shipped_setting_is_within_its_range() -> None:
    config = load_config(CONFIG_PATH)
    assert config.sketch.resample_spacing_px == 3.0 and config.app.undo_levels == 50


def write_config(tmp_path: Path, section: str, key: str, value: object) -> Path:
    data = copy.deepcopy(RAW_CONFIG)
    data[section][key] = value
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


@pytest.mark.parametrize("section,key,value,expected", [
    ("sketch", "resample_spacing_px", 0, "sketch.resample_spacing_px must be more than 0 and "
                                         "at most 5000 px, not 0"),
    ("sketch", "pause_s", -0.1, "sketch.pause_s must be more than 0 and at most 3600 s, "
                                "not -0.1"),
    ("sketch", "corner_alpha_max_deg", 200.0, "corner_alpha_max_deg must be between 0 and "
                                              "180 degrees, not 200"),
    ("sketch", "loop_turn_min_deg", 1000, "loop_turn_min_deg must be between 0 and 720"),
    ("sketch", "hook_ratio", 1.5, "sketch.hook_ratio must be between 0 and 1, not 1.5"),
    ("sketch", "linear_ratio_max", 0.9, "linear_ratio_max must be between 1 and 2, not 0.9"),
    ("sketch", "linearity_pieces", 0, "linearity_pieces must be between 1 and 100"),
    ("sketch", "corner_d_max_px", 1e308, "corner_d_max_px must be more than 0 and at most "
                                         "5000 px, not 1e308"),
    ("sketch", "corner_d_min_px", float("nan"), "corner_d_min_px must be a finite number"),
    ("sketch", "min_point_distance_px", HUGE_INT, "must be a finite number more than 0 and "
                                                  "at most 5000 px, not a number too large"),
    ("motion", "apex_band", "wide", "motion.apex_band must be a number between 0 and 1, "
                                    "not 'wide'"),
    ("motion", "step_legs_angle_deg", 0, "step_legs_angle_deg must be more than 0"),
    ("app", "update_hz", 0.0, "app.update_hz must be between 1 and 1000 Hz, not 0"),
    ("app", "window_width_px", 1e9, "app.window_width_px must be a whole number between 320 "
                                    "and 7680 px, not 1e9"),
    ("app", "undo_levels", 0, "app.undo_levels must be between 1 and 1000, not 0"),
    ("app", "undo_levels", True, "app.undo_levels must be a whole number"),
    ("app", "volume", 2, "app.volume must be between 0 and 1, not 2"),
])
def test_bad_settings_are_one_line_naming_file_and_key(tmp_path: Path, section: str,
                                                        key: str, value: object,
                                                        expected: str) -> None:
    path = write_config(tmp_path, section, key, value)
    message = one_line_error(load_config, path)
    assert message.startswith(f"{path}: ") and expected in message


@pytest.mark.parametrize("section,key,value,expected", [
    ("sketch", "bin_h_max_deg", 70.0, "sketch.bin_h_max_deg (70) must not be more than "
                                      "sketch.bin_g_min_deg (65)"),
    ("sketch", "corner_d_min_px", 40.0, "sketch.corner_d_min_px (40) must not be more"),
    ("motion", "tiptoe_apex_max", 0.8, "motion.tiptoe_apex_max (0.8) must not be more"),
])
def test_settings_that_must_keep_their_order(tmp_path: Path, section: str, key: str,
                                             value: object, expected: str) -> None:
    message = one_line_error(load_config, write_config(tmp_path, section, key, value))
    assert expected in message


# --- reading any data file --------------------------------------------------------------

def billion_laughs() -> str:
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for prev, name in zip("abcdefghi", "bcdefghij"):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\n"


BAD_FILES = {
    # before the limit, libyaml's C composer overflowed its stack: a segfault
    "deep flow": ("[" * 100_000 + "]" * 100_000, f"is nested more than {MAX_DEPTH} levels"),
    "deep block": ("- " * 5000 + "x\n", f"is nested more than {MAX_DEPTH} levels"),
    "alias bomb": (billion_laughs(), "holds more than 1,000,000 values (aliases expanded)"),
    "5000 digits": ("width: 1" + "0" * 5000 + "\n", "has a number too long to read"),
    "bad date": ("when: 2024-13-45\n", "has a value that cannot be read"),
    "binary": (b"\x89PNG\r\n\x1a\n\xff\xfe", "is not UTF-8 text"),
    "truncated": ("name: [1, 2", "is not valid YAML/JSON"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_hostile_files_are_refused_quickly_in_one_line(tmp_path: Path, case: str) -> None:
    text, expected = BAD_FILES[case]
    path = tmp_path / "bad.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    start = time.process_time()          # this process's CPU: a busy machine does not count
    message = one_line_error(read_yaml, path)
    assert message == f"{path}: {expected}" or message.startswith(f"{path}: {expected}")
    assert time.process_time() - start < 5.0


def test_a_file_over_the_size_limit_is_refused_before_parsing(tmp_path: Path,
                                                              monkeypatch) -> None:
    path = tmp_path / "huge.yaml"
    with path.open("wb") as handle:          # sparse: 100 MB of nothing, written at once
        handle.truncate(100_000_000)
    parsed = []
    monkeypatch.setattr(yaml, "parse", lambda *a, **k: parsed.append(1) or iter(()))
    message = one_line_error(read_yaml, path)
    assert message == (f"{path}: is too large (100.0 MB; data files are read up to "
                       f"{MAX_FILE_BYTES / 1e6:g} MB)")
    assert parsed == []


def test_a_real_sized_session_is_well_within_the_size_limit() -> None:
    # a minute at 200 Hz, written as the app writes points: [x, y, t] with t in ms steps
    line = "  - [1234.567, 678.901, 59.995]\n"
    assert len(line) * 12_000 * 4 < MAX_FILE_BYTES


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_or_device_is_refused_not_waited_on(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    assert one_line_error(read_yaml, fifo) == f"{fifo}: is not a regular file"
    if Path("/dev/zero").exists():
        assert one_line_error(read_yaml, "/dev/zero") == "/dev/zero: is not a regular file"


def test_aliases_that_stay_small_still_load(tmp_path: Path) -> None:
    path = tmp_path / "anchors.yaml"
    path.write_text("colour: &c [1, 2, 3]\nother: *c\n", encoding="utf-8")
    assert read_yaml(path) == {"colour": [1, 2, 3], "other": [1, 2, 3]}


# --- levels ---------------------------------------------------------------------------

def broken_level(tmp_path: Path, **changes: object) -> Path:
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump({**LEVEL, **changes}), encoding="utf-8")
    return path


BOX = {"kind": "box", "x": 850, "width": 180}
BAD_LEVELS = {
    "huge box": ({"props": [{**BOX, "height": 1e9}]},
                 "props[0].height must be between 1 and 2000 px, not 1e9"),
    "wide box": ({"props": [{**BOX, "height": 50, "width": 1e308}]},
                 "props[0].width must be between 1 and width (1280) px, not 1e308"),
    "huge int width": ({"width": HUGE_INT}, "width must be a finite number between 320 and "
                                           "8000 px, not a number too large"),
    "huge width": ({"width": 10**9}, "width must be between 320 and 8000 px, not 1000000000"),
    "ground deep": ({"ground": [[0, 620], [1280, 1e308]]},
                    "ground[1][1] must be between 0 and height (720) px, not 1e308"),
    "ground far": ({"ground": [[-1e308, 620], [1280, 620]]},
                   "ground[0][0] must be between 0 and width (1280) px, not -1e308"),
    "cloud high": ({"props": [{"kind": "cloud", "x": 5, "y": -1e9}]},
                   "props[0].y must be between 0 and height (720) px, not -1e9"),
    "tree size": ({"props": [{"kind": "tree", "x": 5, "size": 1e9}]},
                  "props[0].size must be between 0.1 and 5, not 1e9"),
    "size text": ({"props": [{"kind": "tree", "x": 5, "size": "big"}]},
                  "props[0].size must be a number between 0.1 and 5, not 'big'"),
    "size bool": ({"props": [{"kind": "tree", "x": 5, "size": True}]},
                  "props[0].size must be a number between 0.1 and 5, not true"),
    "loops": ({"goal": {"kind": "flip_onto", "from_x": 1, "to_x": 9, "loops": 10**6}},
              "goal.loops must be between 1 and 10, not 1000000"),
    "goal x": ({"goal": {"kind": "reach", "x": float("nan")}}, "goal.x must be a finite"),
    "colour text": ({"sky": ["blue", 0, 0]}, "sky[0] must be a whole number between 0 and "
                                             "255, not 'blue'"),
    "name long": ({"name": "x" * 500}, "name must be 1 to 60 characters long, not 500"),
    "many props": ({"props": [{"kind": "tree", "x": 5}] * 1000},
                   "props must be at most 200, not 1000"),
    "kind list": ({"props": [{"kind": ["box"], "x": 5}]}, "props[0].kind must be one of"),
}


@pytest.mark.parametrize("case", sorted(BAD_LEVELS))
def test_every_level_number_is_range_checked(tmp_path: Path, case: str) -> None:
    changes, expected = BAD_LEVELS[case]
    path = broken_level(tmp_path, **changes)
    assert one_line_error(load_level, "broken", tmp_path).startswith(f"{path}: {expected}")


def test_every_shipped_level_is_within_the_ranges() -> None:
    for name in ("default", "gap", "hills", "park", "steps"):
        assert load_level(name).width == 1280


# --- characters -----------------------------------------------------------------------

def broken_character(tmp_path: Path, change) -> Path:
    data = copy.deepcopy(CHARACTER)
    change(data)
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


BAD_CHARACTERS = {
    "width_px huge": (lambda d: d["drawing"].update(width_px=1e9),
                      "drawing.width_px must be between 1 and 40 px, not 1e9"),
    "width_px text": (lambda d: d["drawing"].update(width_px="thick"),
                      "drawing.width_px must be a number between 1 and 40 px, not 'thick'"),
    "colour text": (lambda d: d["drawing"].update(colour="red"),
                    "drawing.colour must be a colour [red, green, blue], not 'red'"),
    "far colour": (lambda d: d["drawing"].update(far_colour=[0, 0, 999]),
                   "drawing.far_colour[2] must be between 0 and 255, not 999"),
    "head ratio": (lambda d: d["drawing"].update(head_radius_ratio=float("nan")),
                   "drawing.head_radius_ratio must be a finite number"),
    "link huge": (lambda d: d["links"].update(thigh=1e308),
                  "links.thigh must be between 0.5 and 500 px, not 1e308"),
    "link int": (lambda d: d["links"].update(shin=HUGE_INT),
                 "links.shin must be a finite number between 0.5 and 500 px, not a number "
                 "too large"),
    "mass zero": (lambda d: d["masses"].update(head=0),
                  "masses.head must be more than 0 and at most 1000, not 0"),
    "rest pose": (lambda d: d.update(rest_pose={"shin_l": 1e9}),
                  "rest_pose.shin_l must be between -360 and 360 degrees, not 1e9"),
    "stroke far": (lambda d: d["drawing"].update(strokes={"head": [[[0, 0], [1e9, 0]]]}),
                   "drawing.strokes.head[0] link lengths must be between -100 and 100, "
                   "not 1e9"),
    "stroke many": (lambda d: d["drawing"].update(strokes={"head": [[[0, 0], [1, 0]]] * 500}),
                    "drawing.strokes must have at most 100 lines"),
    "drawing list": (lambda d: d.update(drawing=[1]), "drawing must be a mapping"),
    "name long": (lambda d: d.update(name="x" * 100), "name must be 1 to 60 characters"),
}


@pytest.mark.parametrize("case", sorted(BAD_CHARACTERS))
def test_every_character_number_is_range_checked_when_read(tmp_path: Path,
                                                           case: str) -> None:
    change, expected = BAD_CHARACTERS[case]
    path = broken_character(tmp_path, change)
    message = one_line_error(load_character, "broken", tmp_path)
    assert message.startswith(f"{path}: {expected}")


def test_shipped_characters_build_with_their_drawing() -> None:
    for name in ("default", "bobble", "reach", "stilts", "thighs"):
        character = character_from_dict(load_character(name), name)
        assert 1 <= character.drawing["width_px"] <= 40
        assert all(0 <= c <= 255 for c in character.drawing["colour"])


# --- the command line: one line, exit 2, quickly -------------------------------------------

def run_scene(home: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "MOTION_DOODLES_HOME": str(home), "SDL_VIDEODRIVER": "dummy",
           "SDL_AUDIODRIVER": "dummy"}
    return subprocess.run([sys.executable, str(ROOT / "main.py"), "scene", *args, "--json"],
                          capture_output=True, text=True, env=env, timeout=60, cwd=home)


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_scene_over_broken_files_is_one_line_and_exit_2(tmp_path: Path) -> None:
    (tmp_path / "levels").mkdir()
    (tmp_path / "characters").mkdir()
    (tmp_path / "levels" / "tall.yaml").write_text(
        yaml.safe_dump({**LEVEL, "props": [{**BOX, "height": 1e9}]}), encoding="utf-8")
    (tmp_path / "levels" / "bomb.yaml").write_text(billion_laughs(), encoding="utf-8")
    legs = copy.deepcopy(CHARACTER)
    legs["links"].update(thigh=1e308, shin=1e308)      # used to print "Infinity" as JSON
    (tmp_path / "characters" / "legs.yaml").write_text(yaml.safe_dump(legs), "utf-8")
    cases = {("--level", "tall"): "props[0].height must be between 1 and 2000 px",
             ("--level", "bomb"): "holds more than 1,000,000 values",
             ("--character", "legs"): "links.shin must be between 0.5 and 500 px"}
    for args, expected in cases.items():
        start = time.perf_counter()
        done = run_scene(tmp_path, *args)
        assert time.perf_counter() - start < 10.0      # interpreter start-up included
        assert done.returncode == 2 and done.stdout == ""
        assert len(done.stderr.splitlines()) == 1 and expected in done.stderr


def test_scene_json_of_a_good_level_is_strict_json(tmp_path: Path) -> None:
    done = run_scene(tmp_path, "--level", "park", "--character", "stilts")
    assert done.returncode == 0
    scene = json.loads(done.stdout, parse_constant=lambda name: pytest.fail(name))
    assert all(math.isfinite(v) for v in (scene["jump_threshold"], scene["max_step_length"]))
