"""BVH export (issue 7), the native skeleton (`export --skeleton native`): read back by an
independent parser (the `bvh` package) and by our own reader, posed by forward kinematics,
it reproduces the simulated animation. The Mixamo-named default: tests/test_bvh_mixamo.py."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from bvh import Bvh
from conftest import REPO_ROOT

from doodles.character.skeleton import END, JOINT_NAMES, LINK_NAMES, PARENT, START
from doodles.io.session import load_session
from doodles.places import BUNDLED_SESSIONS
from doodles.render.bvh import LEG_CM, REST_DEG, mapping_for, write_bvh
from doodles.render.bvh_check import bvh_joint_positions, read_bvh
from doodles.render.export import export_session, session_frames

FPS = 30


@pytest.fixture(scope="module")
def flips(tmp_path_factory):
    """sessions/flips.yaml (walks and three flips, so angles pass 180 degrees) as BVH."""
    frames, character, scene = session_frames(load_session(BUNDLED_SESSIONS / "flips.yaml"), FPS)
    mapping = mapping_for(frames, character.skeleton, scene.ground_at)
    path = tmp_path_factory.mktemp("bvh") / "flips.bvh"
    count = write_bvh(frames, character.skeleton, path, FPS, mapping)
    return path, frames, character, mapping, count


def expected_local_z(frames) -> np.ndarray:
    """What each joint's Zrotation must be (mod 360), worked out here from the joints: the
    link's counter-clockwise turn from its rest direction, less its parent's."""
    out = np.zeros((len(frames), len(LINK_NAMES)))
    for k, frame in enumerate(frames):
        turn = []
        for i in range(len(LINK_NAMES)):
            sx, sy = frame.joints[JOINT_NAMES[START[i]]]
            ex, ey = frame.joints[JOINT_NAMES[END[i]]]
            ccw = math.degrees(math.atan2(sy - ey, ex - sx))      # screen y down
            rest_ccw = 90.0 - REST_DEG[i]
            turn.append(ccw - rest_ccw)
            out[k, i] = turn[i] - (turn[PARENT[i]] if PARENT[i] >= 0 else 0.0)
    return out


def angle_gap(a, b) -> np.ndarray:
    return np.abs((np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0)


def test_independent_parser_sees_frames_bones_and_channels(flips):
    path, frames, _, _, count = flips
    doc = Bvh(path.read_text())
    assert doc.nframes == count == len(frames) > 100
    assert doc.frame_time == pytest.approx(1.0 / FPS, abs=1e-8)
    assert sorted(doc.get_joints_names()) == sorted(LINK_NAMES) and len(LINK_NAMES) == 16
    assert doc.get_joints_names()[0] == "pelvis"                       # the ROOT
    assert doc.joint_channels("pelvis") == ["Xposition", "Yposition", "Zposition",
                                            "Zrotation", "Xrotation", "Yrotation"]
    for name in LINK_NAMES[1:]:
        assert doc.joint_channels(name) == ["Zrotation", "Xrotation", "Yrotation"]
        parent = LINK_NAMES[PARENT[LINK_NAMES.index(name)]]
        assert doc.joint_parent(name).name == parent


def test_independent_parser_reads_the_joint_angles(flips):
    path, frames, _, _, _ = flips
    doc = Bvh(path.read_text())
    want = expected_local_z(frames)
    for i, name in enumerate(LINK_NAMES):
        got = np.array(doc.frames_joint_channels(name, ["Zrotation", "Xrotation", "Yrotation"]))
        assert angle_gap(got[:, 0], want[:, i]).max() < 0.01, name
        assert np.all(got[:, 1:] == 0.0)                               # 2D: Z turns only
        assert np.abs(np.diff(got[:, 0])).max() < 180.0, name          # unwrapped over time


def test_root_position_is_the_hip_in_centimetres(flips):
    path, frames, character, mapping, _ = flips
    doc = Bvh(path.read_text())
    cm_per_px = LEG_CM / character.skeleton.leg_length()
    hip0 = frames[0].joints["pelvis"]
    for k in (0, len(frames) // 2, len(frames) - 1):
        x, y, z = doc.frame_joint_channels(k, "pelvis", ["Xposition", "Yposition", "Zposition"])
        hip = frames[k].joints["pelvis"]
        assert x == pytest.approx((hip[0] - hip0[0]) * cm_per_px, abs=1e-5)
        assert y == pytest.approx((mapping.origin_px[1] - hip[1]) * cm_per_px, abs=1e-5)
        assert z == 0.0
    assert doc.frame_joint_channel(0, "pelvis", "Yposition") > 0.9 * LEG_CM   # standing


def test_offsets_give_the_link_lengths(flips):
    path, _, character, mapping, _ = flips
    bvh = read_bvh(path)
    for i, joint in enumerate(bvh.joints[1:], 1):
        parent = bvh.joints[joint.parent]
        length = np.linalg.norm(joint.offset)
        if length > 0:            # a child at its parent's end: the parent's length
            assert length == pytest.approx(
                character.skeleton.length(parent.name) * mapping.cm_per_px, rel=1e-6), i
    ends = {j.name: np.linalg.norm(j.end_site) for j in bvh.joints if j.end_site is not None}
    assert set(ends) == {"head", "lower_arm_l", "lower_arm_r", "toe_l", "toe_r"}


def test_forward_kinematics_of_the_file_reproduces_the_animation(flips):
    path, frames, _, mapping, _ = flips
    bvh = read_bvh(path)
    worst = 0.0
    for k, frame in enumerate(frames):
        posed = bvh_joint_positions(bvh, k, mapping)
        assert set(posed) == set(JOINT_NAMES)
        for name, (x, y) in frame.joints.items():
            worst = max(worst, abs(posed[name][0] - x), abs(posed[name][1] - y))
    assert worst < 1e-3            # screen px; the file keeps 6 decimals


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
@pytest.mark.parametrize(("name", "skeleton", "extra"), [
    ("walk.yaml", "native", 0), ("walk.yaml", "mixamo", 1), ("demo3d.yaml", "mixamo", 1)])
def test_export_session_writes_bvh_without_pygame(tmp_path: Path, name, skeleton, extra):
    out = tmp_path / "out.bvh"
    code = ("import sys; from doodles.io.session import load_session; "
            "from doodles.render.export import export_session; "
            f"r = export_session(load_session({str(BUNDLED_SESSIONS / name)!r}), "
            f"{str(out)!r}, 60, skeleton={skeleton!r}); print(r.frames); "
            "assert 'pygame' not in sys.modules")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert Bvh(out.read_text()).nframes == int(result.stdout) + extra > 100


def test_progress_reaches_one(tmp_path: Path):
    seen: list[float] = []
    export_session(load_session(BUNDLED_SESSIONS / "example.yaml"), tmp_path / "a.bvh",
                   progress=seen.append)
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)
