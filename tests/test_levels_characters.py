"""Levels, characters, the plain-name rule and the Scene built from them."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
import yaml

from doodles.character.model import REQUIRED_LINKS
from doodles.config import default_config
from doodles.errors import DataError
from doodles.io.character import load_character
from doodles.io.level import Level, load_level
from doodles.io.names import (
    CHARACTERS_DIR,
    LEVELS_DIR,
    check_plain_name,
    known_names,
    level_file,
)
from doodles.services.scene import scene_for

DEFAULT_LEVEL = {"name": "Meadow", "width": 1280, "height": 720,
                 "ground": [[0, 620], [1280, 620]], "start_x": 200}
DEFAULT_CHARACTER = yaml.safe_load((CHARACTERS_DIR / "default.yaml").read_text("utf-8"))


def write_yaml(directory: Path, name: str, data: object) -> Path:
    path = directory / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


# --- names ----------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["default", "a", "Level_2", "my-level", "x" * 64, "007"])
def test_plain_names_are_accepted(name: str) -> None:
    assert check_plain_name(name, "level", "s.yaml") == name


@pytest.mark.parametrize("name", ["a/b", "../default", "..", "/etc/passwd", "a\\b",
                                  "C:evil", "~root", "levels/default"])
def test_names_with_a_path_are_refused(name: str) -> None:
    with pytest.raises(DataError) as caught:
        check_plain_name(name, "level", "s.yaml")
    assert str(caught.value) == f"s.yaml: level {name!r} must be a plain name, not a path"


@pytest.mark.parametrize("name", ["", "x" * 65, "a b", "default.yaml", "é", "a\n"])
def test_other_bad_names_are_refused(name: str) -> None:
    with pytest.raises(DataError, match="must be a plain name"):
        check_plain_name(name, "character", "s.yaml")


@pytest.mark.parametrize("value", [None, 3, ["default"], True])
def test_names_must_be_text(value: object) -> None:
    with pytest.raises(DataError, match="level must be a name"):
        check_plain_name(value, "level", "s.yaml")


def test_known_names_list_the_shipped_files() -> None:
    assert "default" in known_names(LEVELS_DIR)
    assert "default" in known_names(CHARACTERS_DIR)
    assert known_names(Path("/no/such/folder")) == []


def test_unknown_name_lists_the_known_ones(tmp_path: Path) -> None:
    write_yaml(tmp_path, "beach", DEFAULT_LEVEL)
    write_yaml(tmp_path, "alps", DEFAULT_LEVEL)
    with pytest.raises(DataError) as caught:
        level_file("moon", "s.yaml", tmp_path)
    assert str(caught.value) == "s.yaml: unknown level 'moon' (known: alps, beach)"


# --- levels ---------------------------------------------------------------------------

def test_default_level() -> None:
    level = load_level("default")
    assert (level.key, level.name, level.width, level.height) == ("default", "Meadow", 1280, 720)
    assert level.ground == ((0.0, 620.0), (1280.0, 620.0)) and level.start_x == 200.0
    assert level.sky == (236, 244, 252) and level.ground_colour == (120, 170, 90)
    assert {p.kind for p in level.props} == {"cloud", "tree", "flag"}
    assert level.goal is not None and level.goal.kind == "reach"
    bare = Level(key="x", name="x", width=10, height=10, ground=((0, 5), (10, 5)), start_x=1)
    assert bare.props == () and bare.goal is None


def test_every_shipped_level_loads() -> None:
    for name in known_names(LEVELS_DIR):
        level = load_level(name)
        assert level.width > 0 and len(level.ground) >= 2


def test_unknown_level_keys_are_kept(tmp_path: Path) -> None:
    write_yaml(tmp_path, "hills", {**DEFAULT_LEVEL, "weather": "sunny", "music": {"x": 1}})
    level = load_level("hills", tmp_path)
    assert level.extra == {"weather": "sunny", "music": {"x": 1}}


def test_level_name_defaults_to_file_name(tmp_path: Path) -> None:
    data = dict(DEFAULT_LEVEL)
    del data["name"]
    write_yaml(tmp_path, "plain", data)
    assert load_level("plain", tmp_path).name == "plain"


def test_uneven_ground_with_a_step(tmp_path: Path) -> None:
    write_yaml(tmp_path, "step", {**DEFAULT_LEVEL,
                                  "ground": [[0, 620], [600, 620], [600, 560], [1280, 560]]})
    level = load_level("step", tmp_path)
    assert level.ground[2] == (600.0, 560.0)


BAD_LEVELS = {
    "no width": ({"width": None}, "missing key 'width'"),
    "no ground": ({"ground": None}, "missing key 'ground'"),
    "no start_x": ({"start_x": None}, "missing key 'start_x'"),
    "width text": ({"width": "wide"}, "width must be a whole number"),
    "width float": ({"width": 1280.5}, "width must be a whole number"),
    "width zero": ({"width": 0}, "width must be between 320 and 8000 px, not 0"),
    "height negative": ({"height": -5}, "height must be between 240 and 4000 px, not -5"),
    "height bool": ({"height": True}, "height must be a whole number"),
    "ground one point": ({"ground": [[0, 620]]}, "at least two"),
    "ground not list": ({"ground": "flat"}, "ground must be a list"),
    "ground bad point": ({"ground": [[0, 620], [5]]}, "ground[1] must be a point"),
    "ground text": ({"ground": [[0, 620], [1280, "low"]]}, "ground[1][1] must be a number"),
    "ground nan": ({"ground": [[0, float("nan")], [1280, 620]]}, "ground[0][1] must be a finite"),
    "ground backwards": ({"ground": [[0, 620], [700, 600], [500, 620]]},
                         "ground[2] goes back to x=500"),
    "ground no width": ({"ground": [[5, 620], [5, 500]]}, "must span some width"),
    "start_x off": ({"start_x": 5000}, "start_x must be between 0 and width (1280) px, not 5000"),
    "start_x inf": ({"start_x": float("inf")}, "start_x must be a finite"),
    "name number": ({"name": 5}, "name must be text"),
}


@pytest.mark.parametrize("case", list(BAD_LEVELS))
def test_bad_level_names_file_and_key(tmp_path: Path, case: str) -> None:
    changes, expected = BAD_LEVELS[case]
    data = {k: v for k, v in {**DEFAULT_LEVEL, **changes}.items() if v is not None}
    path = write_yaml(tmp_path, "bad", data)
    with pytest.raises(DataError) as caught:
        load_level("bad", tmp_path)
    assert str(caught.value).startswith(f"{path}: ")
    assert expected in str(caught.value)


def test_level_that_is_not_a_mapping(tmp_path: Path) -> None:
    write_yaml(tmp_path, "list", [1, 2])
    with pytest.raises(DataError, match="the level must be a mapping"):
        load_level("list", tmp_path)


# --- characters -----------------------------------------------------------------------

def test_default_character() -> None:
    character = load_character("default")
    assert character["name"] == "Stick"
    assert character["links"]["thigh"] == 56.0 and character["links"]["shin"] == 56.0
    assert set(REQUIRED_LINKS) <= set(character["links"])


def test_every_shipped_character_loads() -> None:
    for name in known_names(CHARACTERS_DIR):
        links = load_character(name)["links"]
        assert all(links[link] > 0 for link in REQUIRED_LINKS)


def test_other_character_keys_pass_through_untouched(tmp_path: Path) -> None:
    # checked when read (issue 13: a broken drawing is refused at load, not at draw time),
    # but returned exactly as written
    extra = {"masses": {"thigh": 7.5}, "rest_pose": {"shin_l": 12},
             "drawing": {"width_px": 3}, "later_key": {"anything": [0, 1]}}
    write_yaml(tmp_path, "kid", {**DEFAULT_CHARACTER, **extra})
    character = load_character("kid", tmp_path)
    for key, value in extra.items():
        assert character[key] == value


def test_extra_zero_length_links_are_allowed(tmp_path: Path) -> None:
    links = {**DEFAULT_CHARACTER["links"], "hip_offset": 0, "shoulder_offset": 6}
    write_yaml(tmp_path, "d3", {**DEFAULT_CHARACTER, "links": links})
    assert load_character("d3", tmp_path)["links"]["hip_offset"] == 0.0


BAD_CHARACTERS = {
    "no name": (lambda d: d.pop("name"), "missing key 'name'"),
    "no links": (lambda d: d.pop("links"), "missing key 'links'"),
    "name number": (lambda d: d.update(name=3), "name must be text"),
    "links list": (lambda d: d.update(links=[1, 2]), "links must be a mapping"),
    "no thigh": (lambda d: d["links"].pop("thigh"), "missing key 'links.thigh'"),
    "zero shin": (lambda d: d["links"].update(shin=0),
                  "links.shin must be between 0.5 and 500 px, not 0"),
    "negative head": (lambda d: d["links"].update(head=-3),
                      "links.head must be between 0.5 and 500 px, not -3"),
    "text toe": (lambda d: d["links"].update(toe="long"), "links.toe must be a number"),
    "nan heel": (lambda d: d["links"].update(heel=float("nan")), "links.heel must be a finite"),
    "negative extra": (lambda d: d["links"].update(hip_offset=-1),
                       "links.hip_offset must be between 0 and 500 px, not -1"),
}


@pytest.mark.parametrize("case", list(BAD_CHARACTERS))
def test_bad_character_names_file_and_key(tmp_path: Path, case: str) -> None:
    change, expected = BAD_CHARACTERS[case]
    data = {**DEFAULT_CHARACTER, "links": dict(DEFAULT_CHARACTER["links"])}
    change(data)
    path = write_yaml(tmp_path, "bad", data)
    with pytest.raises(DataError) as caught:
        load_character("bad", tmp_path)
    assert str(caught.value).startswith(f"{path}: ")
    assert expected in str(caught.value)


# --- the scene ------------------------------------------------------------------------

def test_default_scene_values() -> None:
    scene = scene_for("default", "default")
    assert scene.width == 1280 and scene.height == 720
    assert scene.ground_y == 620.0 and scene.start_x == 200.0
    assert scene.max_step_length == pytest.approx(2 * (56 + 56) * math.sin(math.radians(35)))
    assert scene.max_step_length == pytest.approx(128.481, abs=1e-3)
    assert scene.jump_threshold == pytest.approx(84.0)
    assert scene.to_json() == {"width": 1280, "height": 720, "ground_y": 620.0,
                               "start_x": 200.0, "jump_threshold": 84.0,
                               "max_step_length": 128.481,
                               "ground": [[0.0, 620.0], [1280.0, 620.0]]}


def test_scene_follows_the_config() -> None:
    config = default_config()
    wider = dataclasses.replace(config, motion=dataclasses.replace(
        config.motion, step_legs_angle_deg=90.0, jump_threshold_leg_ratio=0.5))
    scene = scene_for(config=wider)
    assert scene.max_step_length == pytest.approx(2 * 112 * math.sin(math.radians(45)))
    assert scene.jump_threshold == pytest.approx(56.0)


def test_scene_refuses_bad_names() -> None:
    with pytest.raises(DataError, match="not a path"):
        scene_for("../levels/default")
    with pytest.raises(DataError, match="unknown character 'zorro'"):
        scene_for("default", "zorro")
