"""Rendering without a window: a frame has the character in it, the GIF has the frames."""

from __future__ import annotations

import pygame
import pytest

from doodles.io.session import Session
from doodles.render.draw import SKY, draw_character, draw_scene
from doodles.render.gif import contact_sheet, render_gif
from doodles.services.simulate import simulate_session
from tests.synth_helpers import CHARACTER, SCENE, chain, run

STROKE = ((200.0, 620.0, 0.0), (230.0, 590.0, 0.1), (260.0, 580.0, 0.2), (290.0, 590.0, 0.3),
          (320.0, 620.0, 0.4))


def test_character_is_drawn_where_its_joints_are():
    frame = run(chain(("walk", 200, 290, 30, 0.6)))[0]
    surface = pygame.Surface((SCENE.width, SCENE.height))
    draw_scene(surface, SCENE)
    assert tuple(surface.get_at((600, 300)))[:3] == SKY
    draw_character(surface, frame.joints, CHARACTER)
    x, y = frame.joints["neck"]
    (nx, ny), (tx, ty) = frame.joints["neck"], frame.joints["head"]
    hx, hy = (nx + tx) / 2, (ny + ty) / 2
    assert tuple(surface.get_at((int(hx), int(hy))))[:3] != SKY
    assert tuple(surface.get_at((int(x) + 200, int(y))))[:3] == SKY


def test_render_gif_writes_timed_frames(tmp_path):
    from PIL import Image
    out = tmp_path / "anim.gif"
    count = render_gif(Session(strokes=(STROKE,)), out, fps=25, size=(320, 180))
    with Image.open(out) as gif:
        # 0.4 s of walk and the 0.5 s recovery to standing after the stroke, at 25 fps
        assert gif.size == (320, 180) and gif.n_frames == count == 23
        assert gif.info["duration"] == 40                                  # 4 cs per frame
        gif.seek(count - 1)                     # ... and the last held a second before the loop
        assert gif.info["duration"] == 1000


def test_contact_sheet(tmp_path):
    frames = run(chain(("jump", 200, 400, 150, 1.2)))
    path = contact_sheet(frames, CHARACTER, SCENE, tmp_path / "sheet.png", count=4, size=(100, 200))
    assert pygame.image.load(str(path)).get_size() == (400, 200)


def test_simulate_session_json_shape_and_determinism():
    session = Session(strokes=(STROKE,))
    a, b = simulate_session(session, fps=30), simulate_session(session, fps=30)
    assert a == b and a["fps"] == 30
    assert [m["kind"] for m in a["motions"]] == ["walk"]
    assert len(a["frames"]) == 28 and a["frames"][0]["motion"] == "walk"   # (0.4 + 0.5) s
    assert a["frames"][-1]["motion"] is None and a["frames"][-1]["state"] == "SETTLE"
    need = ("head neck pelvis elbow_l elbow_r hand_l hand_r knee_l knee_r ankle_l ankle_r "
            "heel_l heel_r toe_l toe_r")
    assert set(need.split()) <= set(a["frames"][0]["joints"])
    assert a["frames"][-1]["joints"]["ankle_l"][1] == pytest.approx(620 - 11.6, abs=1) or \
        a["frames"][-1]["joints"]["ankle_r"][1] == pytest.approx(620 - 11.6, abs=1)
