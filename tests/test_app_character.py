"""The character screen driven headless: seven strokes drawn in the app become the character."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pygame
import pytest
import yaml
from app_helpers import draw_stroke, make_app, pixel, post_mouse, settle, tool

sys.path.insert(0, str(Path(__file__).parent))
import figure_strokes  # noqa: E402
import shapes  # noqa: E402
from conftest import REPO_ROOT as ROOT  # noqa: E402

from doodles.app import palette  # noqa: E402
from doodles.app.silhouette import PART_COLOURS  # noqa: E402
from doodles.character.sketch import build_character  # noqa: E402
from doodles.io.character import load_character as read_character  # noqa: E402
from doodles.io.character import read_character as load_character  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.places import user_characters_dir  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

CHARACTERS = ROOT / "doodles" / "data" / "characters"
BOBBLE = load_session(ROOT / "doodles/data/sessions/characters/bobble-drawing.yaml").strokes
WALK = shapes.stroke(shapes.arc_path(220, 60, 24), shapes.arc_path(280, 60, 24))


@pytest.fixture
def app(tmp_path):
    app = make_app(tmp_path)
    yield app
    app.close()
    saved = app.screens["character"].saved_path  # the character a test drew
    if saved is not None:
        saved.unlink(missing_ok=True)


def tap(app, rect) -> None:
    post_mouse("down", *rect.center)
    post_mouse("up", *rect.center)
    app.frame()


def open_character_screen(app):
    """The character button opens the character list; its first card, the drawing page."""
    button = tool(app, "character")
    tap(app, button.rect)
    assert app.current.name == "characters"
    tap(app, app.current.cards[0])
    assert app.current.name == "character"
    return app.current


def test_a_bundled_character_is_picked_from_the_list(app):
    button = tool(app, "character")
    tap(app, button.rect)
    sheet = app.current
    index = sheet.names.index("bobble") + 1
    assert sheet.pictures[index - 1] is not None
    tap(app, sheet.cards[index])
    assert app.current.name == "draw"
    assert app.draw_screen.work.character_name == "bobble"
    assert app.draw_screen.work.scene == scene_for("default", "bobble")


def button(screen, name: str):
    return next(b for b in screen.buttons if b.name == name)


def draw_all(app, strokes) -> None:
    for stroke in strokes:
        draw_stroke(app, stroke)


def shuffled(strokes, seed: int = 3) -> list:
    order = np.random.default_rng(seed).permutation(len(strokes))
    return [strokes[i] for i in order]


def test_seven_parts_in_any_order_then_done_make_the_character(app, tmp_path):
    screen = open_character_screen(app)
    draw_all(app, shuffled(BOBBLE))
    assert screen.result.ok and len(screen.strokes) == 7
    head = screen.result.parts["head"]
    x, y, _ = screen.strokes[head][0]  # the head's stroke is tinted in the head's colour
    app.frame()
    assert pixel(app, x, y) == PART_COLOURS["head"]
    done = button(screen, "done").rect
    face = pygame.surfarray.array3d(app.window)[done.left:done.right, done.top:done.bottom]
    assert (face == palette.BLUISH_GREEN).all(axis=2).sum() > 50   # the tick is ready
    expected = build_character(screen.strokes, "same")["links"]
    tap(app, button(screen, "done").rect)

    assert app.current is app.draw_screen
    work = app.draw_screen.work
    name = work.character_name
    assert name != "default" and (user_characters_dir() / f"{name}.yaml").is_file()
    saved = read_character(name)["links"]
    assert saved.keys() == expected.keys()
    for link, length in expected.items():
        assert saved[link] == pytest.approx(length, rel=1e-3)
    bobble = yaml.safe_load((CHARACTERS / "bobble.yaml").read_text())["links"]
    for link, length in bobble.items():  # the same drawing, drawn again through the window
        assert expected[link] == pytest.approx(length, rel=0.05, abs=1.5)
    assert work.character == load_character(name)
    assert work.character.drawing.get("strokes")  # drawn with the child's own strokes
    # the thresholds follow the new legs, not the default character's
    assert work.scene.max_step_length == pytest.approx(scene_for("default", name).max_step_length)
    assert work.scene.max_step_length != pytest.approx(scene_for().max_step_length)
    # standing on the ground, then moving where a new doodle says, recorded with its name
    joints = work.performer.joint_map()
    lowest = max(joints[j][1] for j in ("heel_l", "toe_l", "heel_r", "toe_r"))
    assert lowest == pytest.approx(work.scene.ground_at(work.scene.start_x), abs=2)
    draw_stroke(app, WALK)
    settle(app)
    assert [m.kind for m in work.drawing.motions()] == ["walk", "walk"]
    assert work.session().character == name
    app.saver.close()
    assert load_session(tmp_path / "autosave.json").character == name


def test_six_strokes_and_done_say_what_is_missing_and_keep_the_strokes(app):
    screen = open_character_screen(app)
    strokes = shuffled(BOBBLE)
    missing = [i for i, s in enumerate(strokes) if s is BOBBLE[6]][0]  # leave the lower arm out
    draw_all(app, strokes[:missing] + strokes[missing + 1 :])
    assert screen.result.missing == ("lower_arm",)
    app.frame()
    done = button(screen, "done").rect
    face = pygame.surfarray.array3d(app.window)[done.left:done.right, done.top:done.bottom]
    assert not (face == palette.BLUISH_GREEN).all(axis=2).any()   # the tick is not ready yet
    tap(app, button(screen, "done").rect)
    assert app.current is screen and len(screen.strokes) == 6
    assert app.toast.visible(app.now) and "lower arm" in app.toast.text
    assert screen.saved_path is None  # no character file written
    assert app.draw_screen.work.character_name == "default"


def test_a_part_can_be_redrawn_by_tapping_it_or_by_undo(app):
    screen = open_character_screen(app)
    draw_all(app, BOBBLE)
    foot = screen.result.parts["foot"]
    foot_stroke = screen.strokes[foot]
    shape = screen.hint
    from doodles.app.silhouette import FIGURE

    middle = np.mean([shape.px(FIGURE["foot"].a), shape.px(FIGURE["foot"].b)], axis=0)
    app.frame()
    assert pixel(app, *middle) == PART_COLOURS["foot"]  # drawn: the hint's foot is filled in
    post_mouse("down", *middle)
    post_mouse("up", *middle)
    app.frame()
    assert screen.result.missing == ("foot",) and foot_stroke not in screen.strokes
    assert pixel(app, *middle) != PART_COLOURS["foot"]  # missing: pale again
    draw_stroke(app, BOBBLE[5])  # the foot again
    assert screen.result.ok
    tap(app, button(screen, "undo").rect)
    assert screen.result.missing == ("foot",)
    tap(app, button(screen, "undo").rect)  # undo brings back the foot the tap took away
    assert screen.result.ok and foot_stroke in screen.strokes
    tap(app, button(screen, "clear").rect)
    assert screen.strokes == () and set(screen.result.missing) == set(FIGURE)


@pytest.mark.parametrize(
    "case,words",
    [("arms-against-head", "close to the head"), ("scribble", "doesn't look like a body")],
)
def test_a_drawing_that_is_not_a_character_says_so_and_keeps_the_strokes(app, case, words):
    if case == "scribble":
        rng = np.random.default_rng(1)
        points = rng.uniform(150, 550, (7, 12, 2))
        strokes = [[(float(x), float(y), 0.01 * k) for k, (x, y) in enumerate(s)] for s in points]
    else:
        strokes, _ = figure_strokes.strokes(figure_strokes.WARNED[case], seed=2)
    screen = open_character_screen(app)
    draw_all(app, strokes)
    assert app.toast.visible(app.now) and words in app.toast.text  # said after the 7th
    app.toast.hide()
    tap(app, button(screen, "done").rect)
    assert app.current is screen and len(screen.strokes) == 7
    assert app.toast.visible(app.now) and words in app.toast.text
    assert app.draw_screen.work.character_name == "default"


def test_back_leaves_without_changes(app):
    draw_stroke(app, WALK)
    settle(app)
    work = app.draw_screen.work
    screen = open_character_screen(app)
    draw_all(app, BOBBLE)
    tap(app, button(screen, "back").rect)
    assert app.current is app.draw_screen and app.draw_screen.work is work
    assert work.character_name == "default" and len(work.drawing.strokes) == 1
    again = open_character_screen(app)  # a fresh page next time
    assert again.strokes == ()
    tap(app, button(again, "back").rect)
    draw_stroke(app, WALK)  # the drawing screen still draws after coming back
    assert len(work.drawing.strokes) == 2
