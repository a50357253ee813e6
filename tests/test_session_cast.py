"""Session format version 2 (issue 18, several characters): `characters:` and per stroke
`drives:`; a one-character session still saves as version 1 exactly as before, and a
version 1 file opens as one character driven by every stroke."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from doodles.errors import DataError
from doodles.io.session import (
    MAX_CHARACTERS,
    Session,
    character_session,
    load_session,
    save_session,
    session_from_data,
    session_to_data,
)
from doodles.places import BUNDLED_SESSIONS

A = ((100.0, 620.0, 0.0), (140.0, 600.0, 0.2), (180.0, 620.0, 0.4))
B = ((600.0, 620.0, 1.0), (640.0, 600.0, 1.2), (680.0, 620.0, 1.4))
C = ((200.0, 620.0, 2.0), (240.0, 600.0, 2.2), (280.0, 620.0, 2.4))


def two_characters() -> Session:
    return Session(level="default", character="default", mode="2d", strokes=(A, B, C),
                   characters=("default", "stilts"), drives=(0, 1, 0))


def cast_data(**changes) -> dict:
    data = {"format": "motion-doodles-session", "version": 2, "level": "default",
            "characters": ["default", "stilts"], "drives": [0, 1, 0], "mode": "2d",
            "strokes": [[list(p) for p in s] for s in (A, B, C)]}
    data.update(changes)
    return data


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_two_characters_save_as_version_2_and_open_the_same(tmp_path: Path, suffix):
    path = tmp_path / f"two{suffix}"
    save_session(two_characters(), path)
    text = path.read_text(encoding="utf-8")
    data = json.loads(text) if suffix == ".json" else yaml.safe_load(text)
    assert data["version"] == 2 and "character" not in data
    assert data["characters"] == ["default", "stilts"] and data["drives"] == [0, 1, 0]
    again = load_session(path)
    assert again.cast == ("default", "stilts") and again.character == "default"
    assert again.drives == (0, 1, 0) and again.version == 2
    assert [again.driver_of(i) for i in range(3)] == [0, 1, 0]
    assert again.strokes == two_characters().strokes


def test_one_character_saves_as_version_1_as_before(tmp_path: Path):
    session = load_session(BUNDLED_SESSIONS / "walk.yaml")
    assert session.version == 1 and session.cast == (session.character,)
    assert session.characters == () and session.drives == ()
    assert [session.driver_of(i) for i in range(len(session.strokes))] == \
        [0] * len(session.strokes)
    data = session_to_data(session)
    assert data["version"] == 1 and data["character"] == session.character
    assert "characters" not in data and "drives" not in data
    # a version 2 file of one character is read too, and saved back as version 1
    one = session_from_data(cast_data(characters=["stilts"], drives=[0, 0, 0]), "one.yaml")
    assert one.cast == ("stilts",) and one.character == "stilts"
    assert session_to_data(one)["version"] == 1


def test_each_character_alone_has_its_own_strokes():
    session = two_characters()
    first, second = character_session(session, 0), character_session(session, 1)
    assert first.character == "default" and first.strokes == (A, C)
    assert second.character == "stilts" and second.strokes == (B,)
    assert first.cast == ("default",) and second.version == 1
    assert session_to_data(second)["strokes"] == [[list(p) for p in B]]


@pytest.mark.parametrize(("changes", "problem"), [
    ({"characters": []}, "characters must be a list of 1 to 4 character names"),
    ({"characters": "default"}, "characters must be a list of 1 to 4 character names"),
    ({"characters": ["default"] * (MAX_CHARACTERS + 1), "drives": [0, 0, 0]},
     "has 5 characters; a scene holds at most 4"),
    ({"characters": ["default", "nobody-here"]}, "nobody-here"),
    ({"drives": [0, 1]}, "drives must list one character number per stroke (3)"),
    ({"drives": [0, 2, 0]}, "drives[1] must be a character number from 0 to 1, not 2"),
    ({"drives": [0, True, 0]}, "drives[1] must be a character number from 0 to 1"),
    ({"drives": [0, -1, 0]}, "drives[1] must be a character number from 0 to 1, not -1"),
    ({"drives": None}, "drives must list one character number per stroke"),
    ({"version": 3}, "version 3 is not supported (this program reads versions 1 and 2)"),
])
def test_a_bad_version_2_file_is_one_line_naming_it(changes, problem):
    with pytest.raises(DataError) as caught:
        session_from_data(cast_data(**changes), "cast.yaml")
    message = str(caught.value)
    assert message.startswith("cast.yaml: ") and problem in message
    assert "\n" not in message


def test_a_version_2_file_needs_its_characters_and_drives():
    for key in ("characters", "drives"):
        data = cast_data()
        del data[key]
        with pytest.raises(DataError, match=f"missing key '{key}'"):
            session_from_data(data, "cast.yaml")


def test_strokes_drawn_at_once_keep_their_overlap_and_one_after_another_as_version_1():
    from doodles.config import default_config
    from doodles.io.session import cast_timeline
    from doodles.sketch.clock import session_strokes
    params = default_config().sketch
    apart = (A, B, C)                      # one after another: the version 1 timeline
    assert cast_timeline(apart, params) == session_strokes(apart, params)
    late = ((100.0, 620.0, 1000.0), (120.0, 610.0, 1000.5))   # a long wait: shortened
    both = (((100.0, 620.0, 10.0), (150.0, 600.0, 11.0), (200.0, 620.0, 12.0)),
            ((600.0, 620.0, 10.5), (650.0, 600.0, 11.5)), late)
    timed = cast_timeline(both, params)
    assert [p[2] for p in timed[0]] == [0.0, 1.0, 2.0]
    assert [p[2] for p in timed[1]] == [0.5, 1.5]                # beside the first
    assert timed[2][0][2] == pytest.approx(2.0 + params.rest_max_s)
    assert cast_timeline(timed, params) == timed                  # again: unchanged
    data = cast_data(strokes=[[list(p) for p in s] for s in both], drives=[0, 1, 0])
    loaded = session_from_data(data, "two.yaml")
    assert loaded.strokes == timed
    version_1 = session_from_data({**data, "version": 1, "character": "default"}, "one.yaml")
    assert version_1.strokes[1][0][2] == pytest.approx(2.0)      # after the first, as ever
