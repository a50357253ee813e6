"""Session files: loading, validation (one-line DataErrors) and atomic saving."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
import yaml
from conftest import good_session_data

from doodles.errors import DataError
from doodles.io import atomic
from doodles.io import session as session_io
from doodles.io.session import Session, load_session, save_session


def write(path: Path, data: object, as_json: bool = False) -> Path:
    text = json.dumps(data) if as_json else yaml.safe_dump(data, default_flow_style=None)
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("suffix", [".yaml", ".yml", ".json"])
def test_valid_session_loads_into_a_session(tmp_path: Path, suffix: str) -> None:
    path = write(tmp_path / f"s{suffix}", good_session_data(), as_json=suffix == ".json")
    session = load_session(path)
    assert session == Session(level="default", character="default", mode="2d",
                              strokes=(((200.0, 620.0, 0.0), (230.0, 590.0, 0.1),
                                        (260.0, 580.0, 0.2), (290.0, 590.0, 0.3),
                                        (320.0, 620.0, 0.4)),), version=1, camera=None)
    assert all(isinstance(v, float) for point in session.strokes[0] for v in point)


def test_shipped_example_session_loads() -> None:
    root = Path(__file__).resolve().parent.parent
    for path in sorted((root / "doodles" / "data" / "sessions").glob("*.yaml")):
        assert load_session(path).strokes


ODD_BUT_VALID = {
    "no strokes": [],
    "empty stroke": [[]],
    "one point": [[[100, 600, 0]]],
    "pen held still": [[[100, 600, i / 100] for i in range(300)]],
    "repeated timestamps": [[[100 + i, 600, 0.5] for i in range(50)]],
    "backwards timestamps": [[[100 + i, 600, 10 - i / 10] for i in range(50)]],
    "far off screen": [[[-20000, 20000, 0], [1e4, -1e4, 1], [19999.5, 5, 2]]],
    "floats and ints": [[[100.25, 600, 0], [101, 599.5, 0.016]]],
    "several strokes": [[[1, 2, 0]], [], [[3, 4, 1], [5, 6, 2]]],
}
# issue 13: times load on one timeline from the first point, never running backwards
# (doodles/sketch/clock.py); these two start at 0 and stay there
LOADED_TIMES = {"repeated timestamps": [[0.0] * 50], "backwards timestamps": [[0.0] * 50]}


@pytest.mark.parametrize("name", list(ODD_BUT_VALID))
@pytest.mark.parametrize("as_json", [False, True])
def test_odd_but_valid_strokes_load(tmp_path: Path, name: str, as_json: bool) -> None:
    strokes = ODD_BUT_VALID[name]
    path = write(tmp_path / ("s.json" if as_json else "s.yaml"),
                 good_session_data(strokes=strokes), as_json)
    session = load_session(path)
    assert [[list(p[:2]) for p in s] for s in session.strokes] == \
        [[p[:2] for p in s] for s in strokes]
    times = LOADED_TIMES.get(name, [[p[2] for p in s] for s in strokes])
    assert [[p[2] for p in s] for s in session.strokes] == times


@pytest.mark.parametrize("as_json", [False, True])
def test_the_most_points_load(tmp_path: Path, as_json: bool) -> None:
    # issue 13: MAX_POINTS (12,000: a minute at 200 Hz) is the largest session accepted
    stroke = [[i % 1280, 600 - (i % 97), i / 200] for i in range(session_io.MAX_POINTS)]
    if as_json:
        path = write(tmp_path / "s.json", good_session_data(strokes=[stroke]), as_json=True)
    else:                       # written by hand: PyYAML's pure-Python dumper is slow
        head = yaml.safe_dump(good_session_data(strokes=None))
        body = "".join(f"  - [{x}, {y}, {t}]\n" for x, y, t in stroke)
        path = tmp_path / "s.yaml"
        path.write_text(f"{head}strokes:\n- \n{body}", encoding="utf-8")
    session = load_session(path)
    last = session_io.MAX_POINTS - 1
    assert len(session.strokes[0]) == session_io.MAX_POINTS
    assert session.strokes[0][-1] == (last % 1280, 600 - last % 97, last / 200)


def test_camera_mapping_is_kept(tmp_path: Path) -> None:
    path = write(tmp_path / "s.yaml", good_session_data(mode="3d", camera={"height": 1.6}))
    session = load_session(path)
    assert session.mode == "3d" and session.camera == {"height": 1.6}


BAD_DATA = {
    "not a mapping": ([1, 2, 3], "is not a Motion Doodles session"),
    "empty file": (None, "is not a Motion Doodles session"),
    "no format": (good_session_data(format=None), "is not a Motion Doodles session"),
    "other format": (good_session_data(format="svg"), "is not a Motion Doodles session"),
    "version 7": (good_session_data(version=7),
                  "version 7 is not supported (this program reads versions 1 and 2)"),
    "version text": (good_session_data(version="1"), "version must be a whole number"),
    "version bool": (good_session_data(version=True), "version must be a whole number"),
    "no version": (good_session_data(version=None), "missing key 'version'"),
    "no level": (good_session_data(level=None), "missing key 'level'"),
    "no strokes": (good_session_data(strokes=None), "missing key 'strokes'"),
    "no mode": (good_session_data(mode=None), "missing key 'mode'"),
    "level a/b": (good_session_data(level="a/b"),
                  "level 'a/b' must be a plain name, not a path"),
    "level ..": (good_session_data(level=".."), "must be a plain name, not a path"),
    "level ../default": (good_session_data(level="../default"), "not a path"),
    "level absolute": (good_session_data(level="/etc/passwd"), "not a path"),
    "level backslash": (good_session_data(level="..\\default"), "not a path"),
    "level with suffix": (good_session_data(level="default.yaml"), "must be a plain name"),
    "level empty": (good_session_data(level=""), "must be a plain name"),
    "level too long": (good_session_data(level="a" * 65), "must be a plain name"),
    "level number": (good_session_data(level=3), "level must be a name"),
    "unknown level": (good_session_data(level="moon"), "unknown level 'moon' (known: "),
    "character path": (good_session_data(character="../characters/default"), "not a path"),
    "unknown character": (good_session_data(character="zorro"),
                          "unknown character 'zorro' (known: "),
    "mode 4d": (good_session_data(mode="4d"), "mode must be one of 2d, 3d"),
    "strokes mapping": (good_session_data(strokes={"a": 1}), "strokes must be a list"),
    "stroke number": (good_session_data(strokes=[5]), "strokes[0] must be a list"),
    "point short": (good_session_data(strokes=[[[1, 2]]]), "strokes[0][0] must be a point"),
    "point long": (good_session_data(strokes=[[[1, 2, 3, 4]]]), "strokes[0][0] must be a point"),
    "point mapping": (good_session_data(strokes=[[{"x": 1}]]), "strokes[0][0] must be a point"),
    "text number": (good_session_data(strokes=[[[1, "2", 3]]]),
                    "strokes[0][0][1] must be a number"),
    "bool number": (good_session_data(strokes=[[[0, 0, 0], [1, True, 3]]]),
                    "strokes[0][1][1] must be a number"),
    "null number": (good_session_data(strokes=[[[1, 2, None]]]),
                    "strokes[0][0][2] must be a number"),
    "nan": (good_session_data(strokes=[[[1, float("nan"), 3]]]), "must be a finite number"),
    "inf": (good_session_data(strokes=[[[float("inf"), 2, 3]]]), "must be a finite number"),
    "minus inf": (good_session_data(strokes=[[[1, 2, float("-inf")]]]), "finite number"),
    "camera list": (good_session_data(camera=[1]), "camera must be a mapping"),
}


@pytest.mark.parametrize("name", list(BAD_DATA))
def test_bad_session_is_one_line_data_error_naming_the_file(tmp_path: Path, name: str) -> None:
    data, expected = BAD_DATA[name]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(DataError) as caught:
        load_session(str(path))
    message = str(caught.value)
    assert message.startswith(f"{path}: ")
    assert expected in message
    assert "\n" not in message


BAD_TEXT = {
    "yaml syntax": ("bad.yaml", b"format: [unclosed\n", "is not valid YAML/JSON"),
    "not utf-8": ("bad.yaml", b"\xff\xfe\x00f\x00o", "is not UTF-8"),
    "json NaN": ("bad.json", json.dumps(good_session_data(strokes=[[[1, 2, float("nan")]]]))
                 .encode(), "NaN"),
    "json Infinity": ("bad.json", json.dumps(good_session_data(strokes=[[[1e999, 2, 3]]]))
                      .encode(), "Infinity"),
    "json huge integer": ("bad.json", json.dumps(good_session_data(strokes=[[[10**400, 2, 3]]]))
                          .encode(), "must be a finite number"),
    "json syntax": ("bad.json", b'{"format": ', "is not valid JSON"),
    "yaml .nan": ("bad.yaml", yaml.safe_dump(good_session_data()).encode()
                  .replace(b"0.1", b".nan"), "must be a finite number"),
    "yaml .inf": ("bad.yaml", yaml.safe_dump(good_session_data()).encode()
                  .replace(b"0.1", b"-.inf"), "must be a finite number"),
    "yaml yes": ("bad.yaml", yaml.safe_dump(good_session_data()).encode()
                 .replace(b"0.1", b"yes"), "must be a number"),
    "yaml python tag": ("bad.yaml", b"format: !!python/object/apply:os.system ['true']\n",
                        "is not valid YAML/JSON"),
    "deep json": ("bad.json", b"[" * 100_000 + b"]" * 100_000, "nested too deeply"),
    "binary": ("bad.yaml", bytes(range(256)), "is not UTF-8"),
}


@pytest.mark.parametrize("name", list(BAD_TEXT))
def test_bad_file_content_is_a_data_error(tmp_path: Path, name: str) -> None:
    file_name, content, expected = BAD_TEXT[name]
    path = tmp_path / file_name
    path.write_bytes(content)
    with pytest.raises(DataError) as caught:
        load_session(path)
    assert str(caught.value).startswith(f"{path}: ")
    assert expected in str(caught.value)
    assert "\n" not in str(caught.value)


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no such file"):
        load_session(tmp_path / "nope.yaml")
    with pytest.raises(DataError, match="no such file"):
        load_session(tmp_path / "nope.json")
    (tmp_path / "dir.yaml").mkdir()
    with pytest.raises(DataError, match="is a directory"):
        load_session(tmp_path / "dir.yaml")


def test_file_is_named_as_given(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    write(tmp_path / "v.yaml", good_session_data(version=9))
    with pytest.raises(DataError) as caught:
        load_session("./v.yaml")
    assert str(caught.value).startswith("./v.yaml: version 9 is not supported")


def test_alias_bomb_is_refused_quickly(tmp_path: Path) -> None:
    lines = ["format: motion-doodles-session", "version: 1", "level: default",
             "character: default", "mode: 2d", "p: &p [1, 2, 3]"]
    lines.append("s: &s [" + ", ".join(["*p"] * 1000) + "]")
    lines.append("strokes: [" + ", ".join(["*s"] * 3000) + "]")
    path = tmp_path / "bomb.yaml"
    path.write_text("\n".join(lines), encoding="utf-8")
    with pytest.raises(DataError, match="more than"):
        load_session(path)


# --- saving ---------------------------------------------------------------------------

SESSION = Session(level="default", character="default", mode="2d",
                  strokes=(((200.0, 620.0, 0.0), (230.5, 590.25, 0.016), (1e-05, -3.0, 0.5)),
                           (), ((5.0, 5.0, 5.0),)))   # times as they load (clock.py)


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_save_then_load_round_trips(tmp_path: Path, suffix: str) -> None:
    path = tmp_path / f"round{suffix}"
    save_session(SESSION, path)
    assert load_session(path) == SESSION
    with_camera = Session(mode="3d", strokes=SESSION.strokes, camera={"eye": [0, 1.5, -4]})
    save_session(with_camera, path)
    assert load_session(path) == with_camera


def test_saved_yaml_is_readable(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    save_session(SESSION, path)
    text = path.read_text(encoding="utf-8")
    assert "format: motion-doodles-session" in text
    assert "[200, 620, 0]" in text            # whole numbers are written plainly
    assert yaml.safe_load(text)["version"] == 1


def test_save_replaces_an_existing_file(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("old", encoding="utf-8")
    save_session(SESSION, path)
    assert load_session(path) == SESSION
    assert sorted(os.listdir(tmp_path)) == ["s.yaml"]


def _old_file(tmp_path: Path) -> Path:
    path = tmp_path / "s.yaml"
    save_session(Session(strokes=(((1.0, 2.0, 3.0),),)), path)
    return path


@pytest.mark.parametrize("failing", ["os.replace", "os.fsync"])
def test_failed_save_leaves_old_file_and_no_temp_files(tmp_path: Path, failing: str,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    path = _old_file(tmp_path)
    before = path.read_bytes()

    def broken(*args: object, **kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic.os, failing.split(".")[1], broken)
    with pytest.raises(DataError) as caught:
        save_session(SESSION, path)
    monkeypatch.undo()
    assert str(caught.value).startswith(f"{path}: cannot be saved")
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["s.yaml"]


def test_writer_failing_mid_write_leaves_old_file(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    path = _old_file(tmp_path)
    before = path.read_bytes()
    real_write = session_io.write_atomic

    def half_write(target: Path, text: str) -> None:
        real_write(target, text[: len(text) // 2] + "\udcff")   # cannot be encoded

    monkeypatch.setattr(session_io, "write_atomic", half_write)
    with pytest.raises(UnicodeEncodeError):
        save_session(SESSION, path)
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["s.yaml"]


@pytest.mark.parametrize("bad", [
    Session(level="../x"), Session(character="nobody"), Session(mode="4d"),
    Session(strokes=(((1.0, float("nan"), 0.0),),)), Session(strokes=(((1.0, 2.0),),)),
])
def test_save_refuses_a_session_it_could_not_load(tmp_path: Path, bad: Session) -> None:
    path = _old_file(tmp_path)
    before = path.read_bytes()
    with pytest.raises(DataError):
        save_session(bad, path)
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["s.yaml"]


def test_save_into_missing_folder_is_a_data_error(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="cannot be saved"):
        save_session(SESSION, tmp_path / "no" / "such" / "s.yaml")


def test_a_json_session_is_read_only_if_it_is_a_regular_file_of_bounded_size(
        tmp_path: Path) -> None:
    from doodles.config import MAX_FILE_BYTES
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)                                # reading it would block for ever
    with pytest.raises(DataError, match="not a regular file"):
        load_session(fifo)
    huge = tmp_path / "huge.json"
    with open(huge, "wb") as out:                  # sparse: nothing is written or read
        out.truncate(MAX_FILE_BYTES + 1)
    with pytest.raises(DataError, match="too large"):
        load_session(huge)


def test_more_strokes_than_points_a_session_may_hold_is_one_line(tmp_path: Path) -> None:
    """300,000 empty strokes fit in a 2 MB file and took seconds to analyse for nothing."""
    from doodles.io.session import MAX_POINTS
    path = tmp_path / "empty.json"
    path.write_text(json.dumps(good_session_data(strokes=[[]] * (MAX_POINTS + 1))))
    with pytest.raises(DataError, match=f"has more than {MAX_POINTS} strokes"):
        load_session(path)
    path.write_text(json.dumps(good_session_data(strokes=[[]] * MAX_POINTS)))
    assert len(load_session(path).strokes) == MAX_POINTS


def test_a_session_saved_with_a_byte_order_mark_opens(tmp_path: Path) -> None:
    """Windows editors write UTF-8 with a BOM; JSON's parser refused it."""
    for name, text in (("bom.json", json.dumps(good_session_data())),
                       ("bom.yaml", yaml.safe_dump(good_session_data()))):
        path = tmp_path / name
        path.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
        assert len(load_session(path).strokes[0]) == 5
