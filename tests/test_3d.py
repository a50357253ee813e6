"""The 3D mode, first pass (issue 6; SPEC section 7): camera, mapping, 3D frames, CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from shapes import arc_chain, screen_arc

from bench.landing3d import FEET_TOGETHER, measure
from doodles.character.model import character_from_dict
from doodles.cli import main
from doodles.io.character import load_character
from doodles.io.session import Session, save_session
from doodles.services.scene import scene_for
from doodles.services.simulate import simulate_session
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, map_strokes
from doodles.world.perform3d import foot_site, simulate_3d

ROOT = Path(__file__).resolve().parent.parent


arc, chain = screen_arc, arc_chain


WALK = chain([(400, 560), (480, 555), (560, 560), (600, 600), (560, 640), (480, 650),
              (400, 640)], 30, 0.4)                    # steps with a sharp turn back
JUMPS = chain([(400, 600), (700, 560), (500, 520)], 160, 0.8)   # two jumps, a turn between
TURN = chain([(500, 600), (700, 600), (500, 600)], 150, 0.5)   # about-turn: 180 degrees


@pytest.fixture(scope="module")
def character():
    return character_from_dict(load_character("default"), "characters/default.yaml")


def test_camera_round_trip() -> None:
    cam = Camera(eye=(1.0, 3.0, 8.0), target=(-0.5, 0.2, 0.0), fov_y_deg=50.0)
    rng = np.random.default_rng(1)
    for _ in range(50):
        sx, sy = rng.uniform(0, 1280), rng.uniform(420, 720)
        hit = cam.ground_point(sx, sy)
        assert hit[1] == 0.0
        px, py, depth = cam.project(hit)
        assert depth > 0
        assert (px, py) == pytest.approx((sx, sy), abs=1e-6)
    for p in ([0, 0, 0], [2, 1.5, -3], [-1, 0.3, 4]):
        sx, sy, _ = cam.project(p)
        origin, direction = cam.ray(sx, sy)
        off = np.asarray(p) - origin
        assert np.linalg.norm(np.cross(off, direction)) < 1e-9   # p lies on the ray
    assert cam.project(cam.target)[:2] == pytest.approx((640, 360))
    far = cam.ground_point(640, 0)                                 # above the horizon
    assert np.isfinite(far).all() and far[1] == 0.0


def test_camera_json() -> None:
    cam = Camera.from_json({"eye": [0, 4, 6], "fov_y_deg": 30})
    assert cam.to_json() == {"eye": [0, 4, 6], "target": [0, 0.6, 0], "up": [0, 1, 0],
                             "fov_y_deg": 30}
    with pytest.raises(ValueError):
        Camera.from_json({"eye": [0, 0.6, 0]})                     # eye on the target


def test_gesture_points_lie_in_plane_q() -> None:
    cam = Camera()
    mapped = map_strokes([JUMPS], cam)
    assert len(mapped.gesture_ends) == 2
    for stroke in mapped.strokes:                  # all travel is forward, nothing below ground
        assert min(y for _, y, _ in stroke) < 620 - 0.5 * PX_PER_M
        assert max(y for _, y, _ in stroke) <= 620 + 1e-9
    end = mapped.strokes[0][-1]
    assert end[1] == pytest.approx(620, abs=1e-6)
    s, e = np.array(mapped.gesture_starts[0]), np.array(mapped.gesture_ends[0])
    assert (end[0] - 200) / PX_PER_M == pytest.approx(
        np.linalg.norm(e - s) + np.linalg.norm(np.array(mapped.gesture_ends[1]) - e), rel=1e-9)


@pytest.mark.parametrize("stroke", [WALK, JUMPS, TURN], ids=["walk", "jumps", "turn"])
def test_feet_land_on_gesture_end_rays(stroke, character) -> None:
    cam = Camera()
    result = simulate_3d([stroke], character, scene_for(), cam, 60)
    leg = character.skeleton.leg_length() / PX_PER_M
    assert result.motions and len(result.ends) == len(result.motions)
    got = measure(result, character, 60)["landing"]
    assert len(got) == len(result.motions)
    for (error, kind, i), motion in zip(got, result.motions, strict=True):
        assert error <= 0.02, (i, kind, error)
        target = cam.ground_point(*stroke[motion.gestures[-1].end][:2])   # the end ray
        end = result.ends[i]
        assert end.t == pytest.approx(max(f.t for f in result.frames if f.motion_index == i),
                                      abs=1 / 60 + 1e-9)
        if kind in FEET_TOGETHER:
            mid = (foot_site(end, "l", character) + foot_site(end, "r", character)) / 2
            assert np.linalg.norm(mid - target) <= 0.02 * leg


def test_feet_either_side_of_q(character) -> None:
    result = simulate_3d([JUMPS], character, scene_for(), Camera(), 60)
    frame = result.frames[0]
    hl, hr = np.array(frame.joints["hip_l"]), np.array(frame.joints["hip_r"])
    assert np.linalg.norm(hl - hr) == pytest.approx(
        2 * 0.4 * character.skeleton.length("pelvis") / PX_PER_M)
    assert set(frame.joints) >= {"ankle_l", "ankle_r", "shoulder_l", "head"}


def test_simulate_cli_3d_and_2d(tmp_path, capsys) -> None:
    strokes = (tuple(JUMPS),)
    path3, path2 = tmp_path / "s3.yaml", tmp_path / "s2.yaml"
    save_session(Session(mode="3d", strokes=strokes,
                         camera={"eye": [0, 3, 9], "target": [0, 0.5, 0]}), path3)
    save_session(Session(mode="2d", strokes=strokes), path2)
    assert main(["simulate", str(path3), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["camera"]["eye"] == [0, 3, 9]
    assert all(len(v) == 3 for v in data["frames"][0]["joints"].values())
    two = simulate_session(Session(mode="2d", strokes=strokes), 60)
    assert "camera" not in two and all(len(v) == 2 for v in two["frames"][0]["joints"].values())
    assert main(["simulate", str(path2), "--json"]) == 0
    out2 = capsys.readouterr()
    assert json.loads(out2.out) == json.loads(json.dumps(two))
