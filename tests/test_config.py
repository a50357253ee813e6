"""config.yaml: loads into frozen dataclasses; every mistake names the file and the key."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
import yaml

from doodles.config import CONFIG_PATH, Config, default_config, load_config, read_yaml
from doodles.errors import DataError

RAW = yaml.safe_load(CONFIG_PATH.read_text(encoding="utf-8"))


def write_config(tmp_path: Path, data: object) -> Path:
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def changed(section: str, key: str, value: object) -> dict:
    data = {name: dict(values) for name, values in RAW.items()}
    if value is None:
        del data[section][key]
    else:
        data[section][key] = value
    return data


def test_default_config_loads_once_and_is_frozen() -> None:
    config = default_config()
    assert isinstance(config, Config)
    assert default_config() is config
    assert config.motion.step_legs_angle_deg == 70.0
    assert config.motion.jump_threshold_leg_ratio == 0.75
    assert config.sketch.linear_ratio_max == 1.025            # thesis 4.2.3
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.sketch.pause_s = 1.0  # type: ignore[misc]


def test_every_tunable_has_a_comment() -> None:
    for line in CONFIG_PATH.read_text(encoding="utf-8").splitlines():
        if re.match(r"\s+\w+:\s*\S", line):        # a leaf "key: value" line
            assert "#" in line, f"config.yaml line without a comment: {line.strip()}"


@pytest.mark.parametrize("section,key,value,expected", [
    ("sketch", "pause_s", None, "missing key sketch.pause_s"),
    ("sketch", "pause_s", "long", "sketch.pause_s must be a number"),
    ("sketch", "pause_s", True, "sketch.pause_s must be a number"),
    ("sketch", "corner_d_min_px", float("nan"), "sketch.corner_d_min_px must be a finite"),
    ("motion", "step_legs_angle_deg", float("inf"), "motion.step_legs_angle_deg must be a finite"),
    ("motion", "no_such_key", 3, "unknown key motion.no_such_key"),
])
def test_config_errors_name_file_and_key(tmp_path: Path, section: str, key: str,
                                         value: object, expected: str) -> None:
    path = write_config(tmp_path, changed(section, key, value))
    with pytest.raises(DataError) as caught:
        load_config(path)
    assert str(caught.value).startswith(f"{path}: ")
    assert expected in str(caught.value)


@pytest.mark.parametrize("data,expected", [
    ([1, 2], "must be a mapping"),
    ({"sketch": RAW["sketch"]}, "missing key motion"),
    ({**RAW, "extra": {}}, "unknown key extra"),
    ({**RAW, "sketch": [1]}, "sketch must be a mapping"),
])
def test_config_shape_errors(tmp_path: Path, data: object, expected: str) -> None:
    path = write_config(tmp_path, data)
    with pytest.raises(DataError, match=re.escape(expected)):
        load_config(path)


def test_unreadable_config_files(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no such file"):
        load_config(tmp_path / "none.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("sketch: [\n", encoding="utf-8")
    with pytest.raises(DataError, match="is not valid YAML/JSON at line"):
        load_config(bad)


def test_read_yaml_is_safe(tmp_path: Path) -> None:
    evil = tmp_path / "evil.yaml"
    evil.write_text("x: !!python/object/apply:os.system ['echo hacked']\n", encoding="utf-8")
    with pytest.raises(DataError, match="is not valid YAML"):
        read_yaml(evil)
