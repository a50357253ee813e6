"""A page holds what a session file may hold (doodles/app/page.py, issue 13): a stroke that
fills it ends there, the next one turns the page, and every page saved opens again.

The limits are lowered for the test (the same ones for the reader and the page), so a few
seconds of drawing fill a page; the mechanism is the one the real limits use.
"""

from __future__ import annotations

import math

import pytest
from app_helpers import draw_stroke, settle

from doodles.app import page
from doodles.io import session as session_io
from doodles.io.session import load_session

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

LIMIT_S = 3.0


def walk(seconds: float, x0: float = 150.0, hz: float = 60.0) -> list[tuple[float, float, float]]:
    """Steps along the ground for `seconds`, drawn at a steady pace."""
    n = int(seconds * hz)
    return [(x0 + 1.5 * i, 620 - 40 * abs(math.sin(i / 20)), i / hz) for i in range(n + 1)]


@pytest.fixture
def small_pages(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(session_io, "MAX_DRAWING_S", LIMIT_S)
    monkeypatch.setattr(page, "MAX_DRAWING_S", LIMIT_S)
    monkeypatch.setattr(page, "TURN_ROOM_S", 0.5)


def drawn_seconds(stroke) -> float:
    return stroke[-1][2] - stroke[0][2]


def test_a_stroke_that_fills_the_page_ends_there_and_the_page_still_opens(
        app, tmp_path, small_pages) -> None:
    draw_stroke(app, walk(5.0))
    settle(app)
    strokes = app.draw_screen.work.drawing.strokes
    assert len(strokes) == 1 and "page is full" in app.toast.text
    app.saver.close()
    saved = load_session(tmp_path / "autosave.json")          # the reader's own limits
    assert len(saved.strokes) == 1
    assert LIMIT_S - 0.1 <= drawn_seconds(saved.strokes[0]) <= LIMIT_S


def test_the_next_stroke_turns_the_page_and_the_full_one_is_saved_by_name(
        app, tmp_path, small_pages) -> None:
    draw_stroke(app, walk(2.8))
    settle(app)
    first = app.draw_screen.work.drawing.strokes[0]
    draw_stroke(app, walk(1.0, x0=300))
    settle(app)
    work = app.draw_screen.work
    assert len(work.drawing.strokes) == 1 and work.drawing.strokes[0] is not first
    assert "fresh page" in app.toast.text
    app.saver.close()
    named = sorted(tmp_path.glob("doodle-*.yaml"))
    assert len(named) == 1
    full = load_session(named[0])
    assert len(full.strokes) == 1 and len(full.strokes[0]) == len(first.points)
    assert len(load_session(tmp_path / "autosave.json").strokes) == 1     # the fresh page
    assert work.undo() and not work.drawing.strokes     # the new stroke taken back...
    assert work.undo()                                   # ...and the full page is back
    assert [len(s.points) for s in work.drawing.strokes] == [len(first.points)]


def test_a_page_with_room_is_not_turned(app, tmp_path, small_pages) -> None:
    draw_stroke(app, walk(1.0))
    draw_stroke(app, walk(1.0, x0=400))
    settle(app)
    assert len(app.draw_screen.work.drawing.strokes) == 2
    assert not list(tmp_path.glob("doodle-*.yaml"))


def test_the_real_limits_leave_room_for_a_long_play() -> None:
    """A child's page holds a minute of pure drawing: a few dozen doodles."""
    assert page.MAX_DRAWING_S == session_io.MAX_DRAWING_S >= 60
    assert page.MAX_POINTS == session_io.MAX_POINTS >= 60 * 200


def test_in_3d_too_a_full_page_ends_the_stroke_and_the_next_turns_it(
        app, tmp_path, small_pages) -> None:
    from app_helpers import tap_tool
    tap_tool(app, "3d")
    assert app.draw_screen.is_3d
    draw_stroke(app, walk(5.0))
    settle(app)
    assert len(app.draw_screen.work.drawing.strokes) == 1 and "page is full" in app.toast.text
    draw_stroke(app, walk(1.0, x0=300))
    settle(app)
    assert len(app.draw_screen.work.drawing.strokes) == 1 and "fresh page" in app.toast.text
    app.saver.close()
    saved = load_session(tmp_path / "autosave.json")
    assert saved.mode == "3d" and len(saved.strokes) == 1
    full = load_session(sorted(tmp_path.glob("doodle-*.yaml"))[0])
    assert full.mode == "3d" and drawn_seconds(full.strokes[0]) <= LIMIT_S
