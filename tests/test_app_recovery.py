"""The app never loses the page (issue 13): switches keep the drawing, the autosave is what is
on screen and keeps the last few pages, a restart brings the page back, F11 does not crash,
and no broken file (session, level, character, dropped file) takes the app or the page down.
"""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pygame
import pytest
from app_helpers import draw_stroke, make_app, post_mouse, settle, tap_tool

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

import doodles.services.scene as build  # noqa: E402
from doodles.app import canvas  # noqa: E402
from doodles.app.canvas import View, marker_indices  # noqa: E402
from doodles.app.stage3d import Stage3D  # noqa: E402
from doodles.app.store import AUTOSAVE_KEEP, autosave_paths  # noqa: E402
from doodles.config import read_yaml  # noqa: E402
from doodles.io.level import level_from_data  # noqa: E402
from doodles.places import (  # noqa: E402
    BUNDLED_CHARACTERS,
    BUNDLED_LEVELS,
    user_characters_dir,
    user_dir,
)
from doodles.sketch.types import Gesture  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

STEPS = shapes.stroke(shapes.arc_path(200, 95, 32), shapes.arc_path(295, 95, 32))
HOP = shapes.stroke(shapes.arc_path(420, 95, 32))


def saved(app, n: int = 0) -> dict:
    """autosave.json (n = 0) or autosave-n.json, once the saver is done."""
    app.saver.flush()
    return json.loads(autosave_paths(app.sessions_dir)[n].read_text(encoding="utf-8"))


def on_screen(app) -> dict:
    """The page as the screen shows it, in a session file's terms."""
    session = app.draw_screen.work.session()
    return {"level": session.level, "character": session.character, "mode": session.mode,
            "strokes": [np.round(np.asarray(s, dtype=float), 6).tolist()
                        for s in session.strokes]}


def assert_autosave_is_screen(app) -> None:
    data = saved(app)
    screen = on_screen(app)
    assert {k: data[k] for k in screen} == screen


def strokes_of(data: dict) -> list:
    return data["strokes"]


def tap_card(app, sheet: str, wanted) -> None:
    """Open a sheet from its toolbar button and press the card whose name is wanted."""
    tap_tool(app, {"characters": "character", "level": "level", "open": "open"}[sheet])
    current = app.current
    names = {"characters": lambda: [None, *current.names], "level": lambda: current.levels,
             "open": lambda: [e.path.name for e in current.entries]}[sheet]()
    post_mouse("down", *current.cards[names.index(wanted)].center)
    app.frame()
    post_mouse("up", *current.cards[names.index(wanted)].center)
    app.frame()


# --- switching keeps the page --------------------------------------------------------------

def test_another_character_keeps_the_page_and_the_old_one_is_kept_too(app):
    draw_stroke(app, STEPS)
    settle(app)
    drawn = on_screen(app)["strokes"]
    tap_card(app, "characters", "stilts")
    work = app.draw_screen.work
    assert app.current.name == "draw" and work.character_name == "stilts"
    assert on_screen(app)["strokes"] == drawn and work.drawing.motions()
    assert saved(app)["character"] == "stilts" and strokes_of(saved(app)) == drawn
    assert saved(app, 1)["character"] == "default" and strokes_of(saved(app, 1)) == drawn
    settle(app)
    tap_tool(app, "undo")                       # undo still takes the strokes back
    assert work.drawing.strokes == () and strokes_of(saved(app)) == []
    assert_autosave_is_screen(app)


def test_another_level_keeps_the_page(app):
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    tap_card(app, "level", "hills")
    assert app.draw_screen.work.level == "hills" and on_screen(app)["strokes"] == drawn
    assert_autosave_is_screen(app)


def test_the_3d_button_keeps_the_page_both_ways(app):
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    tap_tool(app, "3d")
    assert isinstance(app.draw_screen.work, Stage3D)
    assert on_screen(app)["strokes"] == drawn and app.draw_screen.work.drawing.motions()
    assert saved(app)["mode"] == "3d" and strokes_of(saved(app)) == drawn
    settle(app)
    tap_tool(app, "3d")
    assert not app.draw_screen.is_3d and on_screen(app)["strokes"] == drawn
    assert_autosave_is_screen(app)


# --- the autosave is the screen, and keeps the last pages ----------------------------------

def test_clear_and_undo_to_an_empty_page_are_autosaved_and_the_page_is_kept(app):
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    tap_tool(app, "clear")
    assert strokes_of(saved(app)) == [] and strokes_of(saved(app, 1)) == drawn
    tap_tool(app, "undo")
    assert strokes_of(saved(app)) == drawn
    assert_autosave_is_screen(app)
    tap_tool(app, "undo")                                   # back to the empty page
    assert app.draw_screen.work.drawing.strokes == () and strokes_of(saved(app)) == []


def test_in_3d_too_undo_brings_a_cleared_page_back(app):
    tap_tool(app, "3d")
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    tap_tool(app, "clear")
    assert app.draw_screen.work.drawing.strokes == [] and strokes_of(saved(app)) == []
    tap_tool(app, "undo")
    assert on_screen(app)["strokes"] == drawn and strokes_of(saved(app)) == drawn
    assert_autosave_is_screen(app)


def test_a_growing_page_is_one_autosave_and_the_rotation_is_bounded(tmp_path):
    app = make_app(tmp_path)
    try:
        stage = app.draw_screen.work
        for n in range(AUTOSAVE_KEEP + 3):                  # a page, cleared, a page, ...
            for x in (200.0, 400.0):
                stage.pen_down(x, 600.0, n * 10.0)
                stage.pen_move(x + 60.0, 560.0, n * 10.0 + 0.3)
                stage.pen_up(x + 120.0, 600.0, n * 10.0 + 0.6)
                app.autosave(stage)
            app.draw_screen.clear()
        app.saver.flush()
        files = sorted(p.name for p in tmp_path.glob("autosave*.json"))
        assert len(files) == AUTOSAVE_KEEP
        pages = [strokes_of(saved(app, i)) for i in range(AUTOSAVE_KEEP)]
        assert pages[0] == [] and all(len(p) == 2 for p in pages[1:])  # whole pages, not halves
    finally:
        app.close()


# --- a restart brings the page back --------------------------------------------------------

def drawn_then_closed(tmp_path, three_d: bool = False) -> dict:
    """An app that drew the steps and closed: what its page was."""
    first = make_app(tmp_path)
    if three_d:
        tap_tool(first, "3d")
    draw_stroke(first, STEPS)
    before = on_screen(first)
    first.close()
    return before


def test_a_restart_brings_the_page_back_and_the_first_stroke_keeps_the_old_file(tmp_path):
    before = drawn_then_closed(tmp_path)
    app = make_app(tmp_path)
    try:
        assert app.restore_last() is True
        assert on_screen(app) == before and not app.draw_screen.work.performer.busy
        draw_stroke(app, HOP)
        assert len(strokes_of(saved(app))) == 2 and strokes_of(saved(app, 1)) == before["strokes"]
        assert_autosave_is_screen(app)
        tap_tool(app, "undo")                      # the restored strokes undo one by one
        assert on_screen(app) == before
    finally:
        app.close()


def test_a_restart_in_3d_comes_back_in_3d(tmp_path):
    before = drawn_then_closed(tmp_path, three_d=True)
    app = make_app(tmp_path)
    try:
        assert app.restore_last() and app.draw_screen.is_3d and on_screen(app) == before
    finally:
        app.close()


def test_a_damaged_autosave_gives_back_the_one_before(tmp_path):
    before = drawn_then_closed(tmp_path)
    autosave = tmp_path / "autosave.json"
    autosave.replace(tmp_path / "autosave-1.json")
    autosave.write_bytes(b'{"format": "motion-doodles-session", "strokes": [[[1, 2')   # torn
    app = make_app(tmp_path)
    try:
        assert app.restore_last() and on_screen(app) == before
        assert app.toast.icon == "sad" and "autosave-1.json" in app.toast.text
    finally:
        app.close()


def test_nothing_to_restore_is_an_empty_page(app):
    assert app.restore_last() is False and app.draw_screen.work.drawing.strokes == ()


def test_our_stale_temporary_files_are_removed_at_start(tmp_path):
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()                                     # a writer killed mid-save: its pid is free
    stale = tmp_path / f".autosave.json.{gone.pid}-0123abcd.doodles-tmp"
    drawn = user_characters_dir() / f".drawn-1.yaml.{gone.pid}-0123abcd.doodles-tmp"
    drawn.parent.mkdir(parents=True, exist_ok=True)
    for path in (stale, drawn):
        path.write_text("half a file")
    other = tmp_path / ".notes.txt"
    other.write_text("not ours")
    app = make_app(tmp_path)
    app.close()
    assert not stale.exists() and not drawn.exists() and other.exists()


# --- F11 -----------------------------------------------------------------------------------

def f11(app) -> None:
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_F11, mod=0, unicode="",
                                         scancode=0))
    app.frame()


def test_f11_goes_fullscreen_and_back_to_the_size_it_had_after_a_resize(app):
    app.window = pygame.display.set_mode((900, 500), pygame.RESIZABLE)   # resized
    app.handle(pygame.event.Event(pygame.WINDOWSIZECHANGED, x=900, y=500))
    draw_stroke(app, STEPS)
    f11(app)
    desktop = pygame.display.get_desktop_sizes()[0]
    assert app.fullscreen and app.size == desktop and pygame.display.is_fullscreen()
    assert app.draw_screen.work.view.window_size == desktop      # the page follows the size
    f11(app)
    assert not app.fullscreen and app.size == (900, 500)
    assert app.draw_screen.work.view.window_size == (900, 500)
    assert len(app.draw_screen.work.drawing.strokes) == 1


def test_escape_leaves_fullscreen_on_the_page_and_goes_back_from_a_sheet(app):
    f11(app)
    assert app.fullscreen
    app.switch("help")
    escape = pygame.event.Event(pygame.KEYDOWN, key=pygame.K_ESCAPE, mod=0, unicode="\x1b",
                                scancode=0)
    pygame.event.post(escape)
    app.frame()
    assert app.current is app.draw_screen and app.fullscreen      # the sheet closed first
    pygame.event.post(escape)
    app.frame()
    assert not app.fullscreen and not pygame.display.is_fullscreen()


# --- no broken file takes the app down -----------------------------------------------------

def copy_with(source: Path, target: Path, old: str, new: str) -> Path:
    text = source.read_text(encoding="utf-8")
    assert old in text
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text.replace(old, new), encoding="utf-8")
    return target


@pytest.fixture
def user_levels(monkeypatch):
    """Levels from the child's folder (listed by the level sheet), read like shipped ones."""
    folder = user_dir() / "levels"
    folder.mkdir(parents=True, exist_ok=True)
    shipped = build.load_level

    def load(name: str):
        path = folder / f"{name}.yaml"
        if path.is_file():
            return level_from_data(read_yaml(path), name, str(path))
        return shipped(name)

    monkeypatch.setattr(build, "load_level", load)
    yield folder
    for path in folder.glob("*.yaml"):
        path.unlink()


def page_kept(app, drawn) -> None:
    assert app.toast.visible(app.now) and app.toast.icon == "sad"
    assert app.draw_screen.work.character_name == "default"
    assert app.draw_screen.work.level == "default"
    assert on_screen(app)["strokes"] == drawn
    app.frame()                                               # and it still draws


@pytest.mark.parametrize("case", ["colour as text", "width 1e9", "huge head", "no links"])
def test_a_broken_character_is_a_message_and_the_page_stays(app, case):
    bad = {"colour as text": ("colour: [40, 40, 60]", 'colour: "red"'),
           "width 1e9": ("width_px: 5", "width_px: 1000000000"),
           "huge head": ("head_radius_ratio: 0.42", "head_radius_ratio: 100000.0"),
           "no links": ("links:", "linkz:")}[case]
    copy_with(BUNDLED_CHARACTERS / "default.yaml", user_characters_dir() / "broken-1.yaml", *bad)
    try:
        draw_stroke(app, STEPS)
        drawn = on_screen(app)["strokes"]
        tap_card(app, "characters", "broken-1")           # the sheet itself opened fine
        page_kept(app, drawn)
        assert_autosave_is_screen(app)
    finally:
        (user_characters_dir() / "broken-1.yaml").unlink()


def test_any_error_building_a_stage_is_a_message(app, monkeypatch):
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]

    def boom(*args, **kwargs):
        raise KeyError("links")                  # not the program's own error type
    monkeypatch.setattr("doodles.app.stage.load_character", boom)
    tap_card(app, "characters", "stilts")
    page_kept(app, drawn)
    tap_tool(app, "3d")
    page_kept(app, drawn)


def test_a_character_that_cannot_be_drawn_is_refused_before_it_replaces_the_page(
        app, monkeypatch):
    from doodles.app.stage import Stage
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    real = Stage.draw

    def draw(self, *args):
        if self.character_name == "stilts":
            raise ValueError("invalid color")      # what pygame says of a colour that is not
        return real(self, *args)
    monkeypatch.setattr(Stage, "draw", draw)
    tap_card(app, "characters", "stilts")
    page_kept(app, drawn)


def test_any_error_reading_a_session_is_a_message_and_a_sad_card(app, monkeypatch, tmp_path):
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]

    def boom(path):
        raise RecursionError("maximum recursion depth exceeded")
    monkeypatch.setattr("doodles.app.app.open_session", boom)
    monkeypatch.setattr("doodles.app.sheets.load_session", boom)
    app.saver.flush()                                # the autosave is there to be listed
    tap_tool(app, "open")
    assert app.current is app.screens["open"] and set(app.current.pictures.values()) == {None}
    app.switch("draw")
    app.open_file(tmp_path / "autosave.json")
    page_kept(app, drawn)
    assert "recursion" not in app.toast.text          # no program insides for the child


def test_a_level_with_a_huge_box_is_a_message_and_the_page_stays(app, user_levels):
    copy_with(BUNDLED_LEVELS / "park.yaml", user_levels / "huge.yaml",
              "width: 180, height: 50", "width: 1000000000, height: 1000000000")
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    app.switch("level")
    assert app.current.pictures[app.current.levels.index("huge")][0] is None
    app.switch("draw")
    assert app.draw_screen.choose_level("huge") is False
    page_kept(app, drawn)


BAD_SESSIONS = {
    "5000 digits": "format: motion-doodles-session\nversion: 1\nlevel: default\n"
                   "character: default\nstrokes: [[[200, 620, 0.0], [2" + "0" * 5000
                   + ", 1, 1]]]\n",
    "binary": b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe",
    "alias bomb": "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
                  "c: &c [*b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c]\n",
    "deep": "[" * 5000 + "]" * 5000,
    "far away": json.dumps({"format": "motion-doodles-session", "version": 1,
                            "level": "default", "character": "default", "mode": "2d",
                            "strokes": [[[200, 620, 0], [1e308, 600, 0.1],
                                         [-1e308, 600, 0.2], [300, 620, 0.3]]]}),
    "unknown character": json.dumps({"format": "motion-doodles-session", "version": 1,
                                     "level": "default", "character": "nobody",
                                     "strokes": []}),
}


@pytest.mark.parametrize("case", sorted(BAD_SESSIONS))
def test_a_bad_session_opened_or_dropped_is_a_message_and_the_page_stays(app, tmp_path, case):
    data = BAD_SESSIONS[case]
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(data if isinstance(data, bytes) else data.encode())
    draw_stroke(app, STEPS)
    drawn = on_screen(app)["strokes"]
    before = saved(app)                             # (and the saver is done)
    tap_tool(app, "open")                           # the sheet shows it as a sad card
    sheet = app.current
    names = [e.path.name for e in sheet.entries]
    assert sheet.pictures[names.index("bad.yaml")] is None or case == "far away"
    app.switch("draw")
    pygame.event.post(pygame.event.Event(pygame.DROPFILE, file=str(bad)))
    app.frame()
    if case == "far away" and app.toast.icon != "sad":  # readable: it opened, in bounded work
        assert len(app.draw_screen.work.drawing.strokes) == 1
        return
    page_kept(app, drawn)
    assert saved(app) == before


# --- bounded work for far points -----------------------------------------------------------

def test_a_point_far_away_costs_what_its_points_cost(monkeypatch):
    points = np.array([[200, 600, 0], [1e9, 600, 0.1], [-1e9, 600, 0.2], [1e308, 0, 0.3],
                       [-1e308, 0, 0.4], [300, 600, 0.5]], dtype=float)
    assert len(marker_indices(points, 34.0)) <= len(points)
    view = View((1280, 720), (1280, 720))
    assert view.px(1e308, -1e308) == (canvas.PX_LIMIT, -canvas.PX_LIMIT)
    assert all(abs(c) <= canvas.PX_LIMIT for p in view.px_many(points) for c in p)
    pygame.display.init()
    from doodles.app.canvas import InkLayer
    from doodles.config import default_config
    from doodles.services.scene import scene_for
    layer = InkLayer(scene_for(), view, default_config().app)
    drawn = []
    from doodles.render import doodle  # the app's doodles are painted by render's

    monkeypatch.setattr(doodle, "draw_marker", lambda *a: drawn.append(a))
    gesture = Gesture(kind="line", direction="right", loops=0, start=0, end=len(points) - 1)
    layer.paint_gesture(points, gesture)
    assert 0 < len(drawn) <= len(points)


def test_markers_are_where_they_were():
    points = np.column_stack([np.arange(0.0, 300.0, 7.0), np.zeros(43)])
    assert marker_indices(points, 34.0) == [3, 8, 13, 17, 22, 27, 32, 37, 42]


# --- a full disk or a read-only folder -----------------------------------------------------

def test_a_full_disk_is_a_message_a_parent_understands_and_the_old_file_stays(app, monkeypatch):
    draw_stroke(app, STEPS)
    old = autosave_paths(app.sessions_dir)[0]
    app.saver.flush()
    before = old.read_bytes()

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(os, "fsync", full)
    draw_stroke(app, HOP)
    app.saver.flush()
    app.frame()
    assert app.toast.icon == "sad"
    assert app.toast.text == ("Could not save autosave.json: the disk is full. The drawing is "
                              "still here and the old file is safe.")
    assert old.read_bytes() == before
    assert not [p for p in app.sessions_dir.iterdir() if "doodles-tmp" in p.name]


def test_a_read_only_folder_says_so_when_saving(app, monkeypatch):
    draw_stroke(app, STEPS)
    app.saver.flush()
    monkeypatch.setattr(os, "access", lambda *a, **k: False)
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_s, mod=pygame.KMOD_CTRL,
                                         unicode="s", scancode=0))
    app.frame()
    app.saver.flush()
    app.frame()
    assert app.toast.icon == "sad" and "is read-only. The drawing is still here" in app.toast.text
    assert "Traceback" not in app.toast.text and not list(app.sessions_dir.glob("doodle-*"))
