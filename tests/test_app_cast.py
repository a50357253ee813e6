"""Several characters in the app (issue 18): who a stroke drives, one undo, saved as
session version 2 and opened again the same, and two fingers drawing at once, each its
own stroke driving its own character."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pygame
import pytest
from app_helpers import make_app, post_mouse

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

from doodles.app.player import schedule  # noqa: E402
from doodles.app.pointer import PointerInput  # noqa: E402
from doodles.app.stage import Stage  # noqa: E402
from doodles.config import default_config  # noqa: E402
from doodles.io.level import level_from_data, load_level  # noqa: E402
from doodles.io.session import load_session  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

CAST = ("default", "stilts")


def hop_from(x: float, t0: float = 0.0, steps: int = 2) -> list[list[float]]:
    """Steps forward from x, drawn at a steady pace (times from t0)."""
    points = shapes.stroke(*(shapes.arc_path(x + 90 * k, 90, 30) for k in range(steps)))
    return [[px, py, t + t0] for px, py, t in points]


def two_character_app(tmp_path: Path):
    app = make_app(tmp_path)
    assert app.draw_screen.add_character("stilts")
    work = app.draw_screen.work
    assert isinstance(work, Stage) and work.cast == CAST
    return app, work


def settle_all(app, max_frames: int = 3000) -> None:
    screen = app.draw_screen
    for _ in range(max_frames):
        if not screen.work.busy and not screen.work.drawing_now and screen.player is None:
            return
        app.frame()
    raise AssertionError("the characters never stopped")


def feet_x(stage: Stage) -> list[float]:
    return [round(actor.feet()[0], 1) for actor in stage.actors]


def draw_at_once(app, strokes, fingers=(3, 8)) -> None:
    """Post the strokes as fingers, their events interleaved by time (several at once)."""
    w, h = app.size
    kinds = {"down": pygame.FINGERDOWN, "move": pygame.FINGERMOTION, "up": pygame.FINGERUP}
    events = []
    for finger, points in zip(fingers, strokes):
        for i, (x, y, t) in enumerate(points):
            events.append((t, finger, "down" if i == 0 else "move", x, y))
        x, y, t = points[-1]
        events.append((t + 1e-6, finger, "up", x, y))
    events.sort(key=lambda e: e[0])
    t0 = app.clock.now()
    for t, finger, kind, x, y in events:
        while app.clock.now() + app.clock.period_s < t0 + t:
            app.frame()
        pygame.event.post(pygame.event.Event(kinds[kind], finger_id=finger, touch_id=1,
                                             x=x / w, y=y / h, dx=0.0, dy=0.0, pressure=1.0))
    app.frame()


def test_add_puts_a_second_character_at_its_own_start(tmp_path):
    app, work = two_character_app(tmp_path)
    starts = load_level("default").cast_starts(2)
    assert feet_x(work) == pytest.approx(starts, abs=1.0)
    assert starts[1] - starts[0] >= 150
    app.close()


def test_a_stroke_from_each_ones_feet_drives_that_one(tmp_path):
    app, work = two_character_app(tmp_path)
    before = feet_x(work)
    for x in before[::-1]:                       # the second one's first
        points = hop_from(x)
        for i, (px, py, _t) in enumerate(points):
            post_mouse("down" if i == 0 else "move", px, py)
            if i % 3 == 0:
                app.frame()
        post_mouse("up", *points[-1][:2])
        app.frame()
        settle_all(app)
    after = feet_x(work)
    assert work.drawing.drives == (1, 0)
    assert [len(a.drawing.strokes) for a in work.actors] == [1, 1]
    for b, a in zip(before, after):
        assert a - b == pytest.approx(180, abs=25)     # each walked its own two steps
    app.close()


def test_a_stroke_far_from_everyone_drives_the_nearest_placed_there(tmp_path):
    config = default_config()
    stage = Stage(config, (1280, 720), cast=CAST)
    far = stage.actors[1].feet()[0] + 400
    assert stage.pen_down(far, 620, 0.0) == 1
    assert stage.pen_down(stage.actors[0].feet()[0] - 150, 620, 0.0, "other") == 0


def test_undo_takes_back_the_newest_stroke_whoever_it_drove(tmp_path):
    config = default_config()
    stage = Stage(config, (1280, 720), cast=CAST)
    xs = feet_x(stage)
    for n, x in enumerate((xs[0], xs[1], xs[0])):
        points = hop_from(x, 3.0 * n)
        stage.pen_down(*points[0])
        for p in points[1:]:
            stage.pen_move(*p)
        stage.pen_up(*points[-1])
    assert stage.drawing.drives == (0, 1, 0)
    assert stage.undo() and stage.drawing.drives == (0, 1)
    assert stage.undo() and stage.drawing.drives == (0,)
    assert stage.redo() and stage.drawing.drives == (0, 1)
    assert stage.clear() and stage.drawing.strokes == ()
    assert stage.undo() and stage.drawing.drives == (0, 1)     # clear is one step


def test_two_characters_saved_reopened_and_replayed_the_same(tmp_path):
    """The golden test: a scene of two, drawn, saved as version 2, opened again in a
    fresh app: the same strokes drive the same characters, which end where they did."""
    app, work = two_character_app(tmp_path / "a")
    xs = feet_x(work)
    draw_at_once(app, [hop_from(xs[0]), hop_from(xs[1], 0.3)])
    settle_all(app)
    drawn = work.session()
    ends = feet_x(work)
    kinds = [[m.kind for m in a.drawing.motions()] for a in work.actors]
    path = tmp_path / "two.yaml"
    app.saver.save_session(drawn, path)
    app.saver.flush()
    app.close()
    saved = load_session(path)
    assert saved.version == 2 and saved.cast == CAST and saved.drives == drawn.drives
    again = make_app(tmp_path / "b")
    again.open_file(path)
    reopened = again.draw_screen.work
    assert isinstance(reopened, Stage) and reopened.cast == CAST
    settle_all(again)
    assert [[m.kind for m in a.drawing.motions()] for a in reopened.actors] == kinds
    assert feet_x(reopened) == pytest.approx(ends, abs=0.5)
    assert reopened.session().drives == drawn.drives
    again.close()


def test_two_fingers_at_once_draw_two_strokes_each_its_own_character(tmp_path):
    app, work = two_character_app(tmp_path)
    xs = feet_x(work)
    a, b = hop_from(xs[0], steps=4), hop_from(xs[1], 0.05, steps=4)
    moved = []
    original = [actor.performer.update for actor in work.actors]

    def watch(i):
        def update(dt):
            if work.drawing_now and len(work.drawing.lives) == 2 and \
                    work.actors[i].performer.busy:
                moved.append(i)
            return original[i](dt)
        return update

    for i, actor in enumerate(work.actors):
        actor.performer.update = watch(i)
    draw_at_once(app, [a, b])
    assert set(moved) == {0, 1}          # both moved while both fingers were still down
    settle_all(app)
    strokes = [actor.drawing.strokes for actor in work.actors]
    assert [len(s) for s in strokes] == [1, 1]
    for mine, drawn in zip(strokes, (a, b)):
        points = mine[0].point_list()
        assert [p[:2] for p in points] == [tuple(map(float, p[:2])) for p in drawn]
    assert [m.kind for m in work.actors[0].drawing.motions()] == ["walk"] * 4
    assert [m.kind for m in work.actors[1].drawing.motions()] == ["walk"] * 4
    session = work.session()
    assert session.strokes[0][0][2] < session.strokes[1][0][2] < session.strokes[0][-1][2]
    app.close()


def test_one_finger_per_character_the_others_wait():
    pointer = PointerInput(limit=1)
    kinds = {"down": pygame.FINGERDOWN, "move": pygame.FINGERMOTION, "up": pygame.FINGERUP}

    def event(kind, finger, x):
        return pygame.event.Event(kinds[kind], finger_id=finger, touch_id=1, x=x, y=0.5,
                                  dx=0.0, dy=0.0)

    assert [p.kind for p in pointer.handle(event("down", 1, 0.1), 0.0, (100, 100))] == ["down"]
    assert pointer.handle(event("down", 2, 0.5), 0.0, (100, 100)) == []
    out = pointer.handle(event("up", 1, 0.1), 0.1, (100, 100))
    assert [(p.kind, p.pointer) for p in out] == [("up", "finger:1:1"), ("down", "finger:1:2")]
    pointer.limit = 2
    out = pointer.handle(event("down", 3, 0.9), 0.2, (100, 100))
    assert [(p.kind, p.pointer) for p in out] == [("down", "finger:1:3")]


def test_a_replay_plays_strokes_drawn_at_once_at_once():
    params = default_config().app
    a = [[0, 0, 0.0], [1, 0, 1.0]]
    b = [[5, 0, 0.5], [6, 0, 1.5]]
    c = [[9, 0, 4.0], [9, 1, 4.5]]
    steps = schedule([a, b, c], params, drives=(0, 1, 0))
    downs = {s.stroke: s.at_s for s in steps if s.kind == "down"}
    assert downs[1] - downs[0] == pytest.approx(0.5)
    assert downs[2] > max(s.at_s for s in steps if s.stroke in (0, 1))
    one_by_one = schedule([a, b, c], params)           # one character: as always
    assert [s.who for s in one_by_one] == [-1] * len(one_by_one)
    assert [s.at_s for s in one_by_one] == sorted(s.at_s for s in one_by_one)


def test_a_level_may_place_several_starts():
    data = {"width": 1280, "height": 720, "ground": [[0, 620], [1280, 620]], "start_x": 100,
            "starts": [900, 500]}
    level = level_from_data(data, "x", "x.yaml")
    assert level.cast_starts(4)[:3] == (100, 900, 500)
    assert len(set(level.cast_starts(4))) == 4
    with pytest.raises(Exception, match="starts"):
        level_from_data({**data, "starts": [1, 2, 3, 4]}, "x", "x.yaml")
    with pytest.raises(Exception, match=r"starts\[0\]"):
        level_from_data({**data, "starts": [5000]}, "x", "x.yaml")


def test_three_d_plays_the_first_character_and_back_in_2d_the_cast_returns(tmp_path):
    app, work = two_character_app(tmp_path)
    xs = feet_x(work)
    stage = work
    for n, x in enumerate(xs):
        points = hop_from(x, 3.0 * n)
        stage.pen_down(*points[0])
        for p in points[1:]:
            stage.pen_move(*p)
        stage.pen_up(*points[-1])
    app.draw_screen.toggle_3d()
    three = app.draw_screen.work
    assert app.draw_screen.is_3d and three.character_name == "default"
    assert len(three.session().strokes) == 2
    app.draw_screen.toggle_3d()
    back = app.draw_screen.work
    assert isinstance(back, Stage) and back.cast == CAST
    assert back.drawing.drives == (0, 1)
    app.close()


def test_the_autosave_of_two_characters_opens_as_them(tmp_path):
    app, work = two_character_app(tmp_path)
    points = hop_from(feet_x(work)[1])
    work.pen_down(*points[0])
    for p in points[1:]:
        work.pen_move(*p)
    work.pen_up(*points[-1])
    app.autosave(work)
    app.saver.flush()
    saved = load_session(tmp_path / "autosave.json")
    assert saved.cast == CAST and saved.drives == (1,)
    assert np.allclose(np.array(saved.strokes[0]), np.array(work.session().strokes[0]))
    app.close()


def tap(app, rect) -> None:
    post_mouse("down", *rect.center)
    app.frame()
    post_mouse("up", *rect.center)
    app.frame()


def test_the_character_sheet_adds_beside_replacing(tmp_path):
    app = make_app(tmp_path)
    sheet = app.screens["characters"]
    app.switch("characters")
    app.frame()
    tap(app, sheet.add_rect)
    assert sheet.mode == "add"
    tap(app, sheet.cards[sheet.names.index("stilts") + 1])
    assert app.current is app.draw_screen and app.draw_screen.work.cast == CAST
    work = app.draw_screen.work
    points = hop_from(feet_x(work)[1])         # the new one drives the next stroke
    work.pen_down(*points[0])
    work.pen_up(*points[-1])
    app.switch("characters")
    app.frame()
    assert sheet.mode == "replace"             # each visit starts at "replace"
    tap(app, sheet.cards[sheet.names.index("reach") + 1])
    assert app.draw_screen.work.cast == ("default", "reach")   # the one last driven
    for name in ("thighs", "bobble"):
        assert app.draw_screen.add_character(name)
    assert not app.draw_screen.can_add()
    app.switch("characters")
    app.frame()
    tap(app, sheet.add_rect)
    assert sheet.mode == "replace" and app.toast.visible(app.now)   # four at most
    app.close()


GOLDEN = Path(__file__).parent / "data" / "two-characters.yaml"   # drawn at once, 2 fingers
GOLDEN_KINDS = [["walk", "walk", "walk"], ["jump", "walk", "walk"]]
GOLDEN_FEET = [470.0, 816.0]


def test_golden_two_characters_play_and_open_the_same(tmp_path):
    """The committed scene of two (default walks three steps while stilts jumps and walks
    two, drawn at the same time): played stroke by stroke as drawn, and opened at once,
    each character does the same moves and ends in the same pose; saved again it is the
    same file."""
    session = load_session(GOLDEN)
    assert session.version == 2 and session.cast == CAST and session.drives == (0, 1)
    assert session.strokes[1][0][2] < session.strokes[0][-1][2]      # drawn at once
    app = make_app(tmp_path / "play")
    app.play(session)
    both = 0
    while not app.draw_screen.finished:
        app.frame()
        work = app.draw_screen.work
        both += all(p.busy for p in work.performers)
    played = app.draw_screen.work
    assert both > 10                            # they moved at the same time, as drawn
    kinds = [[m.kind for m in a.drawing.motions()] for a in played.actors]
    poses = [np.array(a.performer.joints) for a in played.actors]
    assert kinds == GOLDEN_KINDS
    assert feet_x(played) == pytest.approx(GOLDEN_FEET, abs=3.0)
    again = tmp_path / "again.yaml"
    app.saver.save_session(played.session(), again)
    app.saver.flush()
    app.close()
    resaved = load_session(again)
    assert (resaved.cast, resaved.drives) == (session.cast, session.drives)
    for mine, theirs in zip(resaved.strokes, session.strokes, strict=True):
        assert np.allclose(np.array(mine), np.array(theirs), atol=1e-9)   # replay's clock
    opened = make_app(tmp_path / "open")
    opened.open_file(GOLDEN)
    settle_all(opened)
    work = opened.draw_screen.work
    assert [[m.kind for m in a.drawing.motions()] for a in work.actors] == kinds
    for pose, actor in zip(poses, work.actors):
        assert np.allclose(np.array(actor.performer.joints), pose, atol=1e-6)
    opened.close()


def test_a_scene_whose_second_character_is_broken_is_one_line_or_a_message(tmp_path):
    """Every character of a scene is checked: `play` says what is wrong in one line
    (exit 2) and the app keeps the page with a message."""
    import subprocess

    import yaml

    from doodles.places import user_characters_dir
    folder = user_characters_dir()
    folder.mkdir(parents=True, exist_ok=True)
    broken = folder / "brokenlegs.yaml"
    broken.write_text("name: Broken\nlinks: 5\n")
    try:
        data = yaml.safe_load(GOLDEN.read_text())
        data["characters"] = ["default", "brokenlegs"]
        path = tmp_path / "two.yaml"
        path.write_text(yaml.safe_dump(data))
        done = subprocess.run([sys.executable, str(Path(__file__).parent.parent / "main.py"),
                               "play", str(path), "--headless", "--uncapped"],
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 2 and "brokenlegs.yaml" in done.stderr
        assert len(done.stderr.strip().splitlines()) == 1
        app = make_app(tmp_path / "app")
        before = app.draw_screen.work
        app.open_file(path)
        assert app.draw_screen.work is before and app.toast.visible(app.now)
        app.close()
    finally:
        broken.unlink()
