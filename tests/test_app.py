"""The app driven headless: strokes posted as events move the character where they say."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pygame
import pytest
from app_helpers import STEPS, draw_stroke, joints_now, make_app, pixel, post_mouse, settle

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

from doodles.app import palette  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.pipeline import analyze  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402
from doodles.render import draw  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app


def test_stroke_moves_the_character_where_it_says(app, tmp_path):
    draw_stroke(app, STEPS)
    settle(app)
    work = app.draw_screen.work
    kinds = [m.kind for m in work.drawing.motions()]
    assert kinds == ["walk", "walk", "walk", "leap"]
    # the live analysis is the batch analysis of what was recorded
    assert kinds == [m.kind for m in analyze(work.session().strokes, work.scene).motions]
    ankles = joints_now(app)[[10, 14], 0]  # ankle_l, ankle_r (screen x)
    assert np.mean(ankles) == pytest.approx(STEPS[-1][0], abs=12)
    app.saver.close()
    saved = load_session(tmp_path / "autosave.json")  # autosaved after the stroke
    assert len(saved.strokes) == 1 and len(saved.strokes[0]) == len(work.session().strokes[0])


def test_the_character_moves_before_the_pen_lifts(app):
    started_at = []
    original = app.draw_screen.work.performer.update

    def spy(dt):
        kinds = original(dt)
        if kinds and app.draw_screen.work.drawing_now:
            started_at.append(app.clock.now())
        return kinds

    app.draw_screen.work.performer.update = spy
    draw_stroke(app, STEPS)
    assert started_at, "no motion started while the stroke was still being drawn"


def test_frame_pixels_show_scene_ink_and_character(app):
    draw_stroke(app, shapes.stroke(shapes.arc_path(300, 200, 150)))
    settle(app)
    app.frame()
    assert pixel(app, 640, 300) == draw.SKY  # sky
    assert pixel(app, 640, 680) == draw.GROUND  # ground
    assert pixel(app, 301, 620 - 2) in {palette.BLUE, palette.WHITE}  # an arc: blue ink
    head = joints_now(app)[4]
    neck = joints_now(app)[3]
    centre = ((head + neck) / 2).round().astype(int)
    head_colour = tuple(app.draw_screen.work.character.drawing["colour"])
    assert pixel(app, *centre) == head_colour  # the character's head
    colours = {
        tuple(c) for c in pygame.surfarray.array3d(app.window)[300:500, 560:630].reshape(-1, 3)
    }
    assert palette.BLUE in colours


def test_touch_draws_once_and_synthesised_mouse_is_ignored(app):
    w, h = app.size
    pts = shapes.stroke(shapes.arc_path(300, 95, 32))
    fid = 7

    def post(kind, x, y):
        event = {"down": pygame.FINGERDOWN, "move": pygame.FINGERMOTION, "up": pygame.FINGERUP}[
            kind
        ]
        pygame.event.post(
            pygame.event.Event(
                event, finger_id=fid, touch_id=1, x=x / w, y=y / h, dx=0.0, dy=0.0, pressure=1.0
            )
        )
        post_mouse(kind, x + 40, y, touch=True)  # what SDL makes of the touch

    draw_stroke(app, pts, post=post)
    strokes = app.draw_screen.work.session().strokes
    assert len(strokes) == 1
    xs = [p[0] for p in strokes[0]]
    assert min(xs) == pytest.approx(300, abs=1.5) and max(xs) == pytest.approx(395, abs=1.5)


def test_buttons_act_on_press_and_keys_undo_redo(app):
    draw_stroke(app, STEPS)
    screen = app.draw_screen
    undo = next(b for b in screen.toolbar.buttons if b.name == "undo")
    post_mouse("down", *undo.rect.center)
    app.frame()
    assert screen.work.drawing.strokes == ()  # on press, before any release
    post_mouse("up", *undo.rect.center)
    pygame.event.post(
        pygame.event.Event(
            pygame.KEYDOWN, key=pygame.K_z, mod=pygame.KMOD_CTRL | pygame.KMOD_SHIFT, unicode=""
        )
    )
    app.frame()
    assert len(screen.work.drawing.strokes) == 1
    pygame.event.post(
        pygame.event.Event(pygame.KEYDOWN, key=pygame.K_z, mod=pygame.KMOD_CTRL, unicode="")
    )
    app.frame()
    assert screen.work.drawing.strokes == ()
    assert all(b.rect.w >= 80 and b.rect.h >= 80 for b in screen.toolbar.visible())


def test_replaying_a_saved_session_twice_gives_the_same_poses(tmp_path):
    session = load_session(BUNDLED_SESSIONS / "flips.yaml")
    runs = []
    for n in range(2):
        app = make_app(tmp_path / str(n))
        app.play(session)
        poses = []
        while not app.draw_screen.finished:
            app.frame()
            poses.append(joints_now(app))
        runs.append(np.array(poses))
        app.close()
    assert runs[0].shape == runs[1].shape and len(runs[0]) > 100
    assert np.array_equal(runs[0], runs[1])


def test_a_file_that_will_not_load_keeps_the_work(app, tmp_path):
    draw_stroke(app, STEPS)
    bad = tmp_path / "broken.yaml"
    bad.write_text("format: motion-doodles-session\nversion: 1\nstrokes: [[[1, 2]]\n")
    app.open_file(bad)
    app.frame()
    assert app.toast.visible(app.now) and app.toast.icon == "sad"
    assert len(app.draw_screen.work.drawing.strokes) == 1


@pytest.mark.parametrize(
    "name,points",
    [
        ("tap", [[400, 300, 0.0]]),
        pytest.param(            # the live analyser on 400 points of scribble: ~10 s,
            "scribble",          # so with the long checks (-m slow)
            [
                [640 + 200 * np.sin(i * 1.7), 360 + 150 * np.cos(i * 2.3), i * 0.01]
                for i in range(400)
            ],
            marks=pytest.mark.slow,
        ),
        ("off the edge", [[1100 + 4 * i, 600 - 3 * i, i * 0.01] for i in range(200)]),
        ("far off screen", [[-5000 + 100 * i, -3000 + 50 * i, i * 0.01] for i in range(100)]),
    ],
)
def test_child_sized_mistakes_never_break_it(app, name, points):
    draw_stroke(app, points)
    for _ in range(30):
        app.frame()
    draw_stroke(app, STEPS)  # and it still works afterwards
    settle(app)
    assert app.draw_screen.work.drawing.motions()[-1].kind == "leap"


@pytest.mark.slow      # ~6 s of demo frames: with the long checks (-m slow)
def test_idle_demo_plays_and_a_touch_brings_the_work_back(tmp_path):
    demo = BUNDLED_SESSIONS / "demo.yaml"
    app = make_app(tmp_path, demo_files=[demo])
    try:
        draw_stroke(app, STEPS)
        screen = app.draw_screen
        for _ in range(int(app.config.app.idle_demo_s * 60) + 90):
            app.frame()
        assert screen.mode == "demo" and screen.stage is not screen.work
        post_mouse("down", 700, 400)
        app.frame()
        assert screen.mode == "drawing" and len(screen.work.drawing.strokes) == 1
    finally:
        app.close()
