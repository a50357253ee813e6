"""Issue 17: the app for a child. The first minute (the demo's end, the hint, the
toolbar), any window size, fingers, and the loop sleeping when nothing moves."""

from __future__ import annotations

import sys
import threading
import time
from pathlib import Path

import numpy as np
import pygame
import pytest
from app_helpers import STEPS, draw_stroke, make_app, post_mouse, settle, tap_tool, tool

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

from doodles.app import palette  # noqa: E402
from doodles.app.app import App, AppOptions  # noqa: E402
from doodles.app.pointer import TOUCH_MOUSEID  # noqa: E402
from doodles.config import default_config  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app


def orange_pixels(app) -> int:
    shot = pygame.surfarray.array3d(app.window)
    top = app.draw_screen.toolbar.height + 10        # the scene, not the buttons
    return int((shot[:, top:] == palette.ORANGE).all(axis=2).sum())


def end_the_demo(app, x=700, y=400) -> None:
    screen = app.draw_screen
    screen.start_demo()
    for _ in range(20):
        app.frame()
    assert screen.mode == "demo"
    post_mouse("down", x, y)
    app.frame()
    for k in range(5):
        post_mouse("move", x + 10 * k, y - 5 * k)
        app.frame()
    post_mouse("up", x + 50, y - 25)
    app.frame()


# --- the first minute -----------------------------------------------------------------------
def test_the_tap_that_ends_the_demo_is_no_stroke_and_a_hint_plays_until_the_child_draws(
        tmp_path):
    app = make_app(tmp_path, demo_files=[BUNDLED_SESSIONS / "demo.yaml"])
    try:
        screen = app.draw_screen
        end_the_demo(app)
        assert screen.mode == "drawing"
        assert screen.work.drawing.strokes == () and not screen.work.drawing_now   # no dot
        assert not screen.work.drawing.can_undo                                    # no undo step
        assert not tool(app, "export").enabled()                     # nothing to export
        assert screen.hint.on
        seen = []
        for _ in range(int(60 * 1.0)):
            app.frame()
            seen.append(orange_pixels(app))
        assert min(seen) > 30                      # the dashed arc and the pencil are there...
        assert max(seen) > min(seen) + 30          # ...and they move (the pencil draws the arc)
        x0, y0, step = screen.work.hint_anchor()   # it starts at the character's feet
        feet = np.array(app.draw_screen.work.performer.joints)[[10, 14]].mean(axis=0)
        fx, fy = screen.work.view.px(*feet)
        assert abs(x0 - fx) < 15 and abs(y0 - fy) < 30 and step > 40
        screen.toggle_3d()                         # in 3D too, from the feet the camera sees
        app.frame()
        assert screen.hint.on and orange_pixels(app) > 30
        x0, y0, step = screen.work.hint_anchor()
        head = screen.work.view.px(*screen.work.camera.project(
            screen.work.performer.frame.joints["head"])[:2])
        assert abs(x0 - head[0]) < 40 and y0 > head[1] + 50 and step > 20
        screen.toggle_3d()
        draw_stroke(app, STEPS)                    # the child draws: the hint goes
        assert not screen.hint.on and len(screen.work.drawing.strokes) == 1
        settle(app)
        app.frame()
        assert orange_pixels(app) < 30
    finally:
        app.close()


def test_a_button_pressed_during_the_demo_still_acts(tmp_path):
    app = make_app(tmp_path, demo_files=[BUNDLED_SESSIONS / "demo.yaml"])
    try:
        draw_stroke(app, STEPS)
        settle(app)
        screen = app.draw_screen
        screen.start_demo()
        app.frame()
        tap_tool(app, "undo")
        assert screen.mode == "drawing" and screen.work.drawing.strokes == ()
    finally:
        app.close()


def test_the_main_row_is_the_most_used_buttons_and_more_opens_the_rest(app):
    toolbar = app.draw_screen.toolbar
    names = [b.name for b in toolbar.visible()]
    assert names[:4] == ["undo", "redo", "clear", "replay"] and "slow" in names
    assert names[-1] == "more" and "save" not in names and "export" not in names
    assert toolbar.height <= 0.15 * app.size[1]       # the sky is the child's
    tap_tool(app, "more")
    shown = {b.name for b in toolbar.visible()}
    assert {"save", "export", "open", "character", "level", "3d", "help", "sound"} <= shown
    post_mouse("down", 640, 400)                      # drawing folds the second row away
    app.frame()
    post_mouse("up", 660, 400)
    app.frame()
    assert not toolbar.expanded


@pytest.mark.parametrize("size", [(800, 600), (1024, 768), (1280, 720), (1920, 1080),
                                  (2560, 1440), (3840, 2160), (1280, 1024), (3440, 1440)])
@pytest.mark.parametrize("three_d", [False, True])
def test_every_button_is_on_screen_whole_and_scaled_at_any_window_size(tmp_path, size, three_d):
    app = make_app(tmp_path, size=size)
    try:
        toolbar = app.draw_screen.toolbar
        if three_d:
            tap_tool(app, "3d")
        tap_tool(app, "more") if not toolbar.expanded else None
        window = pygame.Rect(0, 0, *size)
        buttons = toolbar.visible()
        assert len(buttons) == len([b for b in toolbar.buttons if b.shown()])
        for button in buttons:
            assert window.contains(button.rect), button.name
        rects = [b.rect for b in buttons]
        assert not any(a.colliderect(b) for i, a in enumerate(rects) for b in rects[i + 1:])
        scale = min(size[0] / 1280, size[1] / 720)
        side = max(b.rect.w for b in buttons)
        assert side == max(64, round(88 * scale))     # bigger windows, bigger buttons
        assert toolbar.main_height <= 0.16 * size[1]
        for _ in range(15):                           # past the pressed button's flash
            app.frame()
        shot = pygame.surfarray.array3d(app.window)
        for button in buttons:                        # painted where they are
            x, y = button.rect.center
            assert tuple(shot[x, y - button.rect.h // 2 + 1]) == palette.PANEL_EDGE, button.name
    finally:
        app.close()


# --- quiet when idle ------------------------------------------------------------------------
def real_app(tmp_path, **options) -> App:
    opts = AppOptions(headless=True, uncapped=False, sound=False, sessions_dir=tmp_path,
                      **options)
    return App(default_config(), opts)


def test_the_loop_sleeps_when_nothing_moves_and_a_touch_wakes_it_at_once(tmp_path):
    app = real_app(tmp_path)
    try:
        for _ in range(3):
            app.frame()
        assert app.draw_screen.wake_in(app.now) is None      # nothing will change by itself
        woke = {}

        def touch_later():
            time.sleep(0.6)
            woke["posted"] = time.perf_counter()
            pygame.event.post(pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=(700, 400),
                                                 button=1, touch=False))

        thread = threading.Thread(target=touch_later)
        before = app.stats.count
        thread.start()
        app.run(until=lambda: app.draw_screen.work.drawing_now, max_frames=200)
        thread.join()
        frames = app.stats.count - before
        # at 60 fps, 0.6 s is 36 frames; asleep, it is the frame before and the one after
        assert frames <= 3 and app.rests >= 1
        assert app.draw_screen.work.drawing_now             # the touch was handled...
        live = app.draw_screen.work.drawing.live.points
        assert live[0][2] == pytest.approx(0.0)              # ...as a stroke's first point
    finally:
        app.close()


def test_while_anything_moves_the_loop_does_not_sleep(tmp_path):
    app = real_app(tmp_path)
    try:
        draw_stroke_real(app)
        assert app.draw_screen.work.performer.busy
        assert app.draw_screen.wake_in(app.now) == 0.0
        assert app.rest() == 0.0
        app.draw_screen.options.trail = True
        app.draw_screen.toolbar.press(*tool(app, "slow").rect.center, app.now)
        assert app.draw_screen.wake_in(app.now) == 0.0
    finally:
        app.close()


def draw_stroke_real(app) -> None:
    for i, (x, y, _t) in enumerate(STEPS[::4]):
        post_mouse("down" if i == 0 else "move", x, y)
        app.frame()
    post_mouse("up", *STEPS[-1][:2])
    app.frame()


def test_the_idle_demo_still_starts_after_a_long_sleep(tmp_path):
    app = real_app(tmp_path, demo_files=[BUNDLED_SESSIONS / "demo.yaml"])
    try:
        app.frame()
        screen = app.draw_screen
        left = screen.wake_in(app.now)
        assert left == pytest.approx(app.config.app.idle_demo_s, abs=0.5)
        screen.idle_since -= app.config.app.idle_demo_s - 0.3   # as if 45 s had passed
        assert screen.wake_in(app.now) < 0.35
        slept = app.rest()
        assert 0.2 < slept < 0.6
        app.frame()
        assert screen.mode == "demo"
    finally:
        app.close()


def test_a_finished_save_wakes_the_sleeping_loop(tmp_path):
    app = real_app(tmp_path)
    try:
        draw_stroke_real(app)
        settle(app)
        app.frame()
        app.save_now(app.draw_screen.work)
        slept = app.rest()                       # the saver's thread posts WAKE when done
        assert slept < 0.9
        app.frame()
        assert app.toast.visible(app.now) and "Saved" in app.toast.text
        app.toast.until = app.now + 0.3          # the message ends: one frame takes it away
        slept = app.rest()
        assert 0.2 < slept < 0.6
        app.frame()
        assert not app.toast.drawn and app._quiet_for(app.now) == float("inf")
    finally:
        app.close()


def test_a_message_on_the_page_shows_in_the_sky_not_over_the_feet(app):
    """The third outside review of issue 16: "Saved!" covered the character's feet and the
    ground line for 1.5 s. On the drawing page a message now sits under the toolbar;
    the ground band and the character are left as they were."""
    app.frame()
    before = pygame.surfarray.array3d(app.window).copy()
    app.toast.show("happy", "Saved! (doodle-x.yaml)", app.now)
    app.frame()
    after = pygame.surfarray.array3d(app.window)
    changed = np.flatnonzero((after != before).any(axis=2).any(axis=0))
    toolbar = app.draw_screen.toolbar
    ground = app.draw_screen.stage.view.px(0, app.draw_screen.stage.scene.ground_at(0))[1]
    assert changed.size and changed.min() >= toolbar.height
    assert changed.max() < ground - 150          # well above the ground and the feet


# --- fingers -------------------------------------------------------------------------------
def finger_poster(app, fid=3, touch_id=1, emulated=True):
    w, h = app.size

    def post(kind, x, y):
        event = {"down": pygame.FINGERDOWN, "move": pygame.FINGERMOTION,
                 "up": pygame.FINGERUP}[kind]
        pygame.event.post(pygame.event.Event(event, finger_id=fid, touch_id=touch_id,
                                             x=x / w, y=y / h, dx=0.0, dy=0.0, pressure=1.0))
        if emulated:   # what SDL makes of a touch, both ways it may say so
            post_mouse(kind, x + 40, y + 3, touch=True)
            pos = (int(x) - 30, int(y))
            mouse = {"down": pygame.MOUSEBUTTONDOWN, "move": pygame.MOUSEMOTION,
                     "up": pygame.MOUSEBUTTONUP}[kind]
            pygame.event.post(pygame.event.Event(mouse, pos=pos, button=1, rel=(0, 0),
                                                 buttons=(1, 0, 0), which=TOUCH_MOUSEID))
    return post


def readings(app):
    work = app.draw_screen.work
    strokes = work.session().strokes
    gestures = [(g.kind, g.start, g.end) for s in work.drawing.strokes for g in s.gestures]
    motions = [(m.kind, round(m.start[0], 3), round(m.end[0], 3))
               for m in work.drawing.motions()]
    return strokes, gestures, motions


def test_a_finger_draws_what_the_mouse_draws_and_emulated_mouse_events_are_dropped(tmp_path):
    results = []
    for post in ("mouse", "finger"):
        app = make_app(tmp_path / post)
        try:
            draw_stroke(app, STEPS, post=post_mouse if post == "mouse" else finger_poster(app))
            settle(app)
            results.append(readings(app))
        finally:
            app.close()
    (mouse_strokes, mouse_gestures, mouse_motions), (strokes, gestures, motions) = results
    assert len(strokes) == 1                                  # no duplicated stroke
    assert len(strokes[0]) == len(mouse_strokes[0])
    assert np.allclose(np.array(strokes[0])[:, :2], np.array(mouse_strokes[0])[:, :2],
                       atol=1e-6)
    assert gestures == mouse_gestures and motions == mouse_motions
    assert [m[0] for m in motions] == ["walk", "walk", "walk", "leap"]


def test_a_second_finger_waits_until_the_first_lifts(app):
    w, h = app.size
    one, two = finger_poster(app, fid=1, emulated=False), finger_poster(app, fid=2,
                                                                       emulated=False)
    first = shapes.stroke(shapes.arc_path(200, 95, 32))
    one("down", *first[0][:2])
    app.frame()
    two("down", 900, 500)               # a second finger, while the first draws
    app.frame()
    for x, y, _t in first[1:]:
        one("move", x, y)
        two("move", 905, 498)
        app.frame()
    assert len(app.draw_screen.work.drawing.strokes) == 0       # one stroke in progress
    two("move", 910, 495)
    one("up", *first[-1][:2])
    app.frame()
    work = app.draw_screen.work
    assert len(work.drawing.strokes) == 1 and work.drawing_now  # the waiting finger draws now
    for k in range(1, 20):
        two("move", 910 + 5 * k, 495 - 3 * k)
        app.frame()
    two("up", 1010, 435)
    app.frame()
    strokes = work.session().strokes
    assert len(strokes) == 2
    x, y = work.view.to_scene(910, 495)
    assert strokes[1][0][:2] == pytest.approx((x, y), abs=0.01)
    assert strokes[0][-1][0] < strokes[1][0][0]


@pytest.mark.parametrize("name", ["default", "bobble", "stilts"])
def test_every_help_card_shows_its_whole_character(tmp_path, name):
    """The third outside review: on the help sheet the big-headed bobble's head went off
    the card (the leap's top, the front flip's right edge, the back flip's left). Every
    card now fits its character in every frame: each joint, a head's circle around it."""
    app = make_app(tmp_path, size=(1280, 720))
    try:
        assert app.draw_screen.choose_character(name)
        app.switch("help")
        app.frame()
        sheet = app.current
        character = sheet._character()
        head = character.skeleton.length("head") * float(character.drawing["head_radius_ratio"])
        for index, rect in enumerate(sheet.cards[:sheet.count()]):
            scale, origin = sheet.placement(index, rect)
            pts = np.array([[p for p in f.joints.values()] for f in sheet.frames[index]])
            x = origin[0] + pts[..., 0] * scale
            y = origin[1] + pts[..., 1] * scale
            reach = 2 * head * scale
            assert x.min() - reach >= rect.left and x.max() + reach <= rect.right, index
            assert y.min() - reach >= rect.top, (index, sheet.samples[index].move)
    finally:
        app.close()


def test_the_help_cards_are_posed_again_for_a_new_character(tmp_path):
    """The help sheet posed its cards once, with the character on the page when it first
    opened: after a change to stilts, stilts' drawing went on the default's poses."""
    import math

    app = make_app(tmp_path, size=(1280, 720))
    try:
        app.switch("help")
        app.frame()
        app.switch("draw")
        assert app.draw_screen.choose_character("stilts")
        app.switch("help")
        app.frame()
        sheet = app.current
        stilts = sheet._character().skeleton
        for frames in sheet.frames:
            j = frames[0].joints
            assert math.dist(j["pelvis"], j["knee_l"]) == pytest.approx(stilts.length("thigh_l"),
                                                                        abs=0.5)
    finally:
        app.close()


# --- Open: every session, a page at a time ------------------------------------------------
def test_open_cards_show_who_is_on_the_page_and_a_3d_badge(app, tmp_path):
    """Pages that differ only by their character or their mode looked the same on the open
    sheet (the third outside review: six autosaves, all alike). Each card now shows the
    page's characters standing where they start, and a 3D page a badge."""
    from doodles.app.sheets import thumbnail

    strokes = (((300.0, 620.0, 0.0), (360.0, 580.0, 0.2), (420.0, 620.0, 0.4)),)
    size = (320, 180)

    def picture(cast=("default",), three_d=False):
        return pygame.surfarray.array3d(thumbnail(size, "default", cast[0], strokes, cast,
                                                  three_d))

    plain = pygame.surfarray.array3d(thumbnail(size, "default", "default", strokes))
    default, bobble = picture(), picture(("bobble",))
    two, flat_3d = picture(("default", "stilts")), picture(three_d=True)
    ink = (default != plain).any(axis=2)
    assert ink.sum() > 40                                  # the figure is drawn
    xs = np.flatnonzero(ink.any(axis=1))
    from doodles.services.scene import scene_for
    scene = scene_for("default", "default")
    start = scene.start_x * size[0] / scene.width          # the level's start, scaled
    assert abs(np.median(xs) - start) < 12                 # ... where it stands
    assert (bobble != default).any(axis=2).sum() > 40      # another character
    assert (two != default).any(axis=2).sum() > 40         # a second one beside it
    badge = (flat_3d != default).any(axis=2)
    assert badge.sum() > 40 and np.flatnonzero(badge.any(axis=0)).max() < size[1] // 2
    # a second character that cannot be read: the page is still pictured, without it
    missing = pygame.surfarray.array3d(thumbnail(size, "default", "default", strokes,
                                                 ("default", "no-such-character")))
    assert (missing == default).all()


def test_open_reaches_every_session_newest_first_a_page_at_a_time(app, tmp_path):
    import os

    from doodles.io.session import Session, save_session
    for k in range(29):
        path = tmp_path / f"doodle-{k:02d}.yaml"
        save_session(Session(strokes=(((100.0 + k, 600.0, 0.0), (160.0 + k, 560.0, 0.2),
                                       (220.0 + k, 600.0, 0.4)),)), path)
        os.utime(path, (1_000_000 + k * 60, 1_000_000 + k * 60))   # doodle-28 the newest
    tap_tool(app, "open")
    sheet = app.current
    assert sheet is app.screens["open"] and sheet.count() == 29 and sheet.pages == 3
    seen = []
    for page in range(3):
        assert sheet.page == page
        shown = [sheet.entries[sheet.first + i].path.name for i in range(len(sheet.cards))
                 if sheet.first + i < sheet.count()]
        assert all(sheet.pictures.get(sheet.entries.index(e)) is not None
                   for e in sheet.entries[sheet.first:sheet.first + len(shown)])
        seen += shown
        post_mouse("down", *sheet.next_rect.center)
        app.frame()
        post_mouse("up", *sheet.next_rect.center)
        app.frame()
    assert seen == [f"doodle-{k:02d}.yaml" for k in range(28, -1, -1)]   # all, newest first
    assert sheet.page == 2                                # the last page stays the last
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_LEFT, mod=0, unicode=""))
    app.frame()
    assert sheet.page == 1
    card = sheet.cards[0]
    post_mouse("down", *card.center)                      # a card on page 2 opens its file
    app.frame()
    post_mouse("up", *card.center)
    app.frame()
    assert app.current is app.draw_screen
    opened = app.draw_screen.work.session().strokes[0][0][0]
    assert opened == pytest.approx(100.0 + 28 - 12)
