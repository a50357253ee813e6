"""The 3D mode in the app (issue 6 item 3), driven headless like tests/test_app.py."""

from __future__ import annotations

import math

import numpy as np
import pygame
import pytest
import shapes
from app_helpers import draw_stroke, settle, tap_tool
from shapes import arc_chain, screen_arc

from doodles.app.stage import Stage
from doodles.app.stage3d import Stage3D
from doodles.io.session import load_session
from doodles.render import draw3d
from doodles.world.camera import Camera

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

arc, chain = screen_arc, arc_chain


# screen strokes below the horizon of the default camera: two steps, then a jump
STEPS = chain([(420, 600), (500, 596), (580, 600)], 30, 0.4)
JUMP = chain([(450, 620), (760, 580)], 110, 0.8)   # low enough that the camera stays put


tap = tap_tool


def key(app, k: int) -> None:
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=k, mod=0, unicode="",
                                         scancode=0))
    app.frame()


def feet(stage: Stage3D) -> np.ndarray:
    joints = stage.performer.frame.joints
    return (np.asarray(joints["ankle_l"]) + np.asarray(joints["ankle_r"])) / 2.0


def test_the_3d_button_toggles_the_mode(app):
    screen = app.draw_screen
    assert isinstance(screen.work, Stage) and not screen.is_3d
    tap(app, "3d")
    assert isinstance(screen.work, Stage3D) and screen.is_3d
    tap(app, "3d")
    assert isinstance(screen.work, Stage) and not screen.is_3d
    assert screen.work.session().mode == "2d"


def test_a_stroke_moves_the_character_in_3d(app):
    tap(app, "3d")
    stage = app.draw_screen.work
    before = feet(stage)
    draw_stroke(app, JUMP)
    settle(app)
    assert [m.kind for m in stage.drawing.motions()] == ["jump"]
    assert stage.performer.frame.joints["pelvis"][1] > 0.5          # standing, y up, metres
    end = stage.camera.ground_point(JUMP[-1][0], JUMP[-1][1])
    now = feet(stage)
    assert np.linalg.norm(now - before) > 1.0                       # it went somewhere
    assert math.hypot(now[0] - end[0], now[2] - end[2]) < 0.25       # onto the end ray's ground
    sx, sy, _ = stage.camera.project((now[0], 0.0, now[2]))
    assert math.hypot(sx - JUMP[-1][0], sy - JUMP[-1][1]) < 15      # on the screen too


def test_the_character_flies_in_the_air_mid_jump(app):
    tap(app, "3d")
    stage = app.draw_screen.work
    draw_stroke(app, JUMP)
    heights = []
    for _ in range(200):
        app.frame()
        heights.append(min(stage.performer.frame.joints["toe_l"][1],
                           stage.performer.frame.joints["toe_r"][1]))
    assert max(heights) > 0.1                     # both feet off the ground


def test_arrow_keys_and_the_orbit_button_turn_the_camera(app):
    tap(app, "3d")
    stage = app.draw_screen.work
    draw_stroke(app, STEPS)
    settle(app)
    first = stage.camera
    shot1 = pygame.surfarray.array3d(app.window).copy()
    key(app, pygame.K_LEFT)
    key(app, pygame.K_LEFT)
    moved = stage.camera
    assert moved.eye != first.eye
    dist = lambda c: float(np.linalg.norm(np.subtract(c.eye, c.target)))  # noqa: E731
    assert dist(moved) == pytest.approx(dist(first))
    # round the doodles: their middle stays where it was on the screen, seen from
    # another side, and orbiting back returns the same view
    middle = stage.orbit_pivot()
    assert moved.project(middle)[:2] == pytest.approx(first.project(middle)[:2], abs=1e-6)
    assert np.linalg.norm(np.subtract(moved.eye, middle)) == pytest.approx(
        np.linalg.norm(np.subtract(first.eye, middle)))
    settle(app)                                   # the character has moved on meanwhile
    key(app, pygame.K_RIGHT)
    key(app, pygame.K_RIGHT)
    assert stage.camera.eye == pytest.approx(first.eye, abs=1e-9)
    assert stage.camera.target == pytest.approx(first.target, abs=1e-9)
    key(app, pygame.K_LEFT)
    key(app, pygame.K_LEFT)
    assert stage.camera.eye == pytest.approx(moved.eye, abs=1e-9)
    key(app, pygame.K_UP)
    assert stage.camera.eye[1] > moved.eye[1]
    eye = stage.camera.eye
    tap(app, "orbit")
    assert stage.camera.eye != eye
    app.frame()
    shot2 = pygame.surfarray.array3d(app.window)
    assert (np.abs(shot2.astype(int) - shot1).sum(axis=2) > 30).mean() > 0.05


def test_the_orbit_button_is_hidden_in_2d_and_shown_in_3d(app):
    toolbar = app.draw_screen.toolbar
    orbit = next(b for b in toolbar.buttons if b.name == "orbit")
    tap(app, "more")
    assert toolbar.expanded and orbit not in toolbar.visible()   # hidden, not greyed
    assert toolbar.hit(*orbit.rect.center) is not orbit
    tap(app, "3d")
    app.frame()
    assert app.draw_screen.is_3d and orbit in toolbar.visible() and orbit.enabled()


def test_a_saved_3d_session_has_mode_3d_and_the_camera(app, tmp_path):
    tap(app, "3d")
    stage = app.draw_screen.work
    draw_stroke(app, STEPS)
    settle(app)
    drawn_under = stage.camera
    key(app, pygame.K_RIGHT)                       # orbit to look: the doodle stays as drawn
    assert stage.camera != drawn_under
    app.save_now(stage)
    app.saver.close()
    saved = [p for p in tmp_path.iterdir() if p.name != "autosave.json"]
    assert len(saved) == 1
    session = load_session(saved[0])
    assert session.mode == "3d"
    assert session.camera == drawn_under.to_json()
    assert session.strokes[0] == stage.drawing.strokes[0].points       # as drawn
    auto = load_session(tmp_path / "autosave.json")
    assert auto.mode == "3d" and auto.camera == drawn_under.to_json()
    # a stroke drawn after the orbit is saved as its path seen by the saved camera
    draw_stroke(app, JUMP)
    settle(app)
    session = stage.session()
    assert len(session.strokes) == 2
    camera = Camera.from_json(session.camera)
    end = camera.ground_point(*session.strokes[1][-1][:2])
    assert np.linalg.norm(end - stage.camera.ground_point(*JUMP[-1][:2])) < 0.05


def test_an_opened_3d_session_makes_the_same_moves_after_an_orbit(app, tmp_path):
    tap(app, "3d")
    stage = app.draw_screen.work
    draw_stroke(app, STEPS)
    draw_stroke(app, JUMP)
    settle(app)
    moves = [m.kind for m in stage.drawing.motions()]
    for _ in range(6):
        key(app, pygame.K_LEFT)
    key(app, pygame.K_UP)
    fresh = Stage3D(stage.config, app.size)
    fresh.load(stage.session())
    # (the arc is a stroke of its own: the character has recovered to standing, feet
    # together, so it is a jump, not a leap)
    assert [m.kind for m in fresh.drawing.motions()] == moves == ["walk", "walk", "jump"]


def test_opening_a_3d_session_shows_it_in_3d(app, tmp_path):
    tap(app, "3d")
    draw_stroke(app, STEPS)
    settle(app)
    app.save_now(app.draw_screen.work)
    app.saver.close()
    path = next(p for p in tmp_path.iterdir() if p.name != "autosave.json")
    tap(app, "3d")                                   # back to 2D
    assert not app.draw_screen.is_3d
    app.saver = type(app.saver)(app.saver.report)
    app.open_file(path)
    screen = app.draw_screen
    assert screen.is_3d and len(screen.work.drawing.strokes) == 1
    assert [m.kind for m in screen.work.drawing.motions()] == ["walk", "walk"]


def test_undo_and_redo_in_3d(app):
    tap(app, "3d")
    stage = app.draw_screen.work
    draw_stroke(app, STEPS)
    settle(app)
    tap(app, "undo")
    assert not stage.drawing.strokes and stage.drawing.can_redo
    tap(app, "redo")
    assert len(stage.drawing.strokes) == 1


def test_a_draw3d_frame_shows_the_grid():
    surface = pygame.Surface((1280, 720))
    camera = Camera()
    draw3d.draw_ground(surface, camera)
    # the x = 0 grid line, 3 m in front of the target, is drawn where project says
    sx, sy, _ = camera.project((0.0, 0.0, 3.0))
    assert tuple(surface.get_at((int(round(sx)), int(round(sy)))))[:3] == draw3d.GRID_AXIS
    pixels = pygame.surfarray.array3d(surface).reshape(-1, 3)
    grid = np.all(pixels == draw3d.GRID, axis=1).mean()
    assert 0.01 < grid < 0.5
    assert tuple(surface.get_at((640, 5)))[:3] == draw3d.SKY       # above the horizon
    assert tuple(surface.get_at((2, 715)))[:3] in (draw3d.GROUND, draw3d.GRID)


def test_draw3d_sorts_limbs_far_first_and_casts_a_shadow():
    from doodles.io.character import read_character as load
    from doodles.services.scene import scene_for
    from doodles.world.perform3d import simulate_3d

    character, scene, camera = load("default"), scene_for(), Camera()
    frame = simulate_3d([JUMP], character, scene, camera).frames[0]
    surface = pygame.Surface((1280, 720))
    draw3d.draw_ground(surface, camera)
    before = pygame.surfarray.array3d(surface).copy()
    draw3d.draw_character_3d(surface, camera, frame.joints, character)
    after = pygame.surfarray.array3d(surface)
    shadow = np.all(after.reshape(-1, 3) == draw3d.SHADOW, axis=1).sum()
    assert shadow > 20
    near = np.all(after.reshape(-1, 3) == tuple(character.drawing["colour"]), axis=1).sum()
    assert near > 50 and (after != before).any()


def test_a_replay_shows_the_frames_simulate_makes():
    """The app makes its poses as they are shown; they are the CLI's frames exactly, once
    the first motion is prepared (a slice a frame, the character standing meanwhile)."""
    from doodles.config import default_config
    from doodles.io.character import read_character as load
    from doodles.services.scene import scene_for
    from doodles.world.perform3d import simulate_3d

    character, scene, camera = load("default"), scene_for(), Camera()
    for strokes in ([STEPS], [JUMP], [STEPS, JUMP]):
        stage = Stage3D(default_config(), (1280, 720))
        for points in strokes:
            stage.pen_down(*points[0])
            for p in points[1:-1]:
                stage.pen_move(*p)
            stage.pen_up(*points[-1])
        stage.replay()
        expected = simulate_3d(strokes, character, scene, camera).frames
        waited = 0
        while stage.performer.frame.motion is None:      # its first motion being prepared
            assert stage.performer.frame.t == 0.0
            stage.update(1 / 60)
            waited += 1
        assert 1 <= waited <= 30                          # half a second at the very most
        shown = [stage.performer.frame]
        for _ in range(len(expected) - 1):
            stage.update(1 / 60)
            shown.append(stage.performer.frame)
        assert [f.to_json() for f in shown] == [f.to_json() for f in expected]
        stage.update(1.0)
        assert not stage.performer.busy


def test_the_export_button_makes_a_3d_gif_in_3d(app):
    from PIL import Image

    tap(app, "3d")
    draw_stroke(app, STEPS)
    settle(app)
    before = set(app.sessions_dir.rglob("*.gif"))
    tap(app, "export")
    made = sorted(set(app.sessions_dir.rglob("*.gif")) - before)
    assert len(made) == 1
    with Image.open(made[0]) as gif:
        assert gif.n_frames > 10
        # the 3D picture: the perspective ground's grid lines cross the frame
        frame = np.asarray(gif.convert("RGB"), dtype=int)
    assert len({tuple(c) for c in frame[frame.shape[0] * 3 // 4]}) > 2


def test_in_3d_the_stroke_is_coloured_and_the_character_moves_before_pen_up(app):
    """Issue 17: live in 3D as in 2D (each doodle coloured as it is read, each move
    started as soon as it is certain), and pen-up hands over only what is left."""
    from app_helpers import post_mouse

    from doodles.app import palette
    tap(app, "3d")
    stage = app.draw_screen.work
    started = []
    original = stage.performer.update

    def spy(dt):
        kinds = original(dt)
        if kinds and stage.drawing_now:
            started.append(kinds)
        return kinds

    stage.performer.update = spy
    steps = shapes.stroke(shapes.arc_path(300, 95, 32), shapes.arc_path(395, 95, 32),
                          shapes.arc_path(490, 95, 32), shapes.arc_path(585, 95, 32))
    t0 = app.clock.now() - steps[0][2]
    for i, (x, y, t) in enumerate(steps):
        while app.clock.now() + app.clock.period_s < t0 + t:
            app.frame()
        post_mouse("down" if i == 0 else "move", x, y)
    for _ in range(20):
        app.frame()
    assert stage.drawing_now and stage.live_gestures
    shot = pygame.surfarray.array3d(app.window)
    blue = int((shot == palette.BLUE).all(axis=2).sum())
    assert blue > 100                                  # an arc's colour, before pen-up
    assert started, "no motion started while the stroke was still being drawn"
    sent = stage._sent
    assert sent >= 2
    post_mouse("up", *steps[-1][:2])
    app.frame()
    settle(app)
    app.frame()
    shot = pygame.surfarray.array3d(app.window)
    assert int((shot == palette.BLUE).all(axis=2).sum()) > 100   # still coloured after
    plan = stage.drawing.strokes[-1].plan
    assert [m.kind for m in plan.motions] == ["walk"] * 4
    ends = stage.performer.ends
    assert len(ends) == 4                              # each move performed once
    feet = np.array(ends[-1].joints["ankle_l"]), np.array(ends[-1].joints["ankle_r"])
    end = plan.placements[-1].end
    assert min(np.hypot(f[0] - end[0], f[2] - end[2]) for f in feet) < 0.15


def test_the_camera_keeps_the_character_and_its_doodles_on_screen(app):
    """Issue 17: steps drawn to the right edge take the character there; the camera
    slides after it (never while the pen is down), so it ends wholly on the screen."""
    from doodles.app.stage3d import KEEP_IN
    from doodles.render import draw3d
    tap(app, "3d")
    stage = app.draw_screen.work
    start = stage.camera
    xs = [760, 880, 1000, 1120, 1240]
    steps = shapes.stroke(*[shapes.arc_path(x, 110, 40) for x in xs[:-1]])
    draw_stroke(app, steps)
    assert stage.camera == start or not stage.drawing_now
    settle(app)
    for _ in range(120):
        app.frame()
    cam = stage.camera
    assert cam != start and cam.fov_y_deg == start.fov_y_deg
    assert np.allclose(np.subtract(cam.eye, cam.target), np.subtract(start.eye, start.target))
    seen = draw3d.project_many(cam, np.array(list(stage.performer.frame.joints.values())))
    w, h = cam.width, cam.height
    assert (seen[:, 0] >= KEEP_IN[0] * w - 3).all() and (seen[:, 0] <= KEEP_IN[2] * w + 3).all()
    assert (seen[:, 1] >= KEEP_IN[1] * h - 3).all() and (seen[:, 1] <= KEEP_IN[3] * h + 3).all()
    path = draw3d.project_many(cam, stage.drawing.strokes[-1].path[-1:])
    assert 0 <= path[0, 0] <= w and 0 <= path[0, 1] <= h      # its last doodle too


def test_a_camera_looking_up_never_slides_out_of_the_world(capsys):
    """A session's camera tilted up at the sky (tests/data/bad/sessions/camera-looking-up
    .yaml): the character is 'out of the top' however far the camera slides back, so the
    follow slid on until eye and target were one point ('internal error' from `play`).
    It stays where it is instead, and the session plays."""
    from pathlib import Path

    from doodles.cli import main
    bad = Path(__file__).parent / "data" / "bad" / "sessions" / "camera-looking-up.yaml"
    assert main(["play", "--headless", "--uncapped", str(bad)]) == 0
    assert capsys.readouterr().err == ""


def test_a_usable_camera_is_in_range_and_not_looking_along_its_up():
    from doodles.world.camera import CAMERA_RANGE_M, camera_usable
    assert camera_usable(Camera())
    assert not camera_usable(Camera(eye=(0.0, 0.0, 0.0), target=(0.0, 5.0, 0.0)))
    far = (0.0, 1.0, 2 * CAMERA_RANGE_M)
    assert not camera_usable(Camera(eye=far, target=(0.0, 0.0, 2 * CAMERA_RANGE_M - 9)))
