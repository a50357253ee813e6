"""Retarget-ready BVH (issue 18): the Mixamo / HumanIK named skeleton of a 2D and of a 3D
session, read back by an independent parser (the `bvh` package) and posed by our own
general reader's forward kinematics, against what `simulate --json` prints for the same
session (so nothing here depends on today's poses). Blender's own importer runs the same
comparison in bench/blender_bvh.py (Blender is not installed for the default run)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from bvh import Bvh

from doodles import cli
from doodles.character.skeleton import LINK_NAMES
from doodles.io.session import load_session
from doodles.places import BUNDLED_SESSIONS
from doodles.render.bvh import LEG_CM, mapping_for
from doodles.render.bvh_check import mixamo_joint_positions, read_bvh, world_positions
from doodles.render.bvh_mixamo import (
    AXES,
    MIXAMO_NAMES,
    axis_rotation,
    continuous_euler,
    euler_of,
)
from doodles.render.export import export_session, session_frames
from doodles.services.scene import scene_for
from doodles.services.simulate import simulate_session

FPS = 30
CONVENTION = {   # Mixamo / HumanIK: joint -> parent
    "Hips": None, "Spine": "Hips", "Spine1": "Spine", "Spine2": "Spine1", "Neck": "Spine2",
    "Head": "Neck",
    **{f"{s}{j}": p for s in ("Left", "Right") for j, p in (
        ("Shoulder", "Spine2"), ("Arm", f"{s}Shoulder"), ("ForeArm", f"{s}Arm"),
        ("Hand", f"{s}ForeArm"), ("UpLeg", "Hips"), ("Leg", f"{s}UpLeg"),
        ("Foot", f"{s}Leg"), ("ToeBase", f"{s}Foot"))},
}


def exported(tmp_path_factory, name: str):
    session = load_session(BUNDLED_SESSIONS / name)
    path = tmp_path_factory.mktemp("mixamo") / name.replace(".yaml", ".bvh")
    result = export_session(session, path, FPS)          # --skeleton mixamo, the default
    return session, path, result, simulate_session(session, FPS)


@pytest.fixture(scope="module")
def flips(tmp_path_factory):
    """sessions/flips.yaml in 2D: walks and flips, the body turning past 180 degrees."""
    return exported(tmp_path_factory, "flips.yaml")


@pytest.fixture(scope="module")
def demo3d(tmp_path_factory):
    """sessions/demo3d.yaml: steps, a leap, flips and a jump on the 3D ground, turning."""
    return exported(tmp_path_factory, "demo3d.yaml")


@functools.cache
def performed_2d(session):
    """export's own 2D performance of the session (frames, character, scene), once for the
    file: two tests read it (the export and simulate --json perform it on their own)."""
    return session_frames(session, FPS)


def simulated_cm_2d(session, simulated: dict) -> list[dict[str, np.ndarray]]:
    """simulate --json's 2D frames (screen px, y down) in the file's documented space:
    forward +x is +Z, up is Y, the leg LEG_CM, the origin on the ground under the first
    frame's hip."""
    scene = scene_for(session.level, session.character)
    frames = simulated["frames"]
    hip_x = frames[0]["joints"]["pelvis"][0]
    ground = scene.ground_at(hip_x)
    _, character, _ = performed_2d(session)
    cm = LEG_CM / character.skeleton.leg_length("l")
    return [{k: np.array([0.0, (ground - y) * cm, (x - hip_x) * cm])
             for k, (x, y) in f["joints"].items()} for f in frames]


def simulated_cm_3d(simulated: dict) -> list[dict[str, np.ndarray]]:
    """simulate --json's 3D frames (world metres, y up) in centimetres."""
    return [{k: np.array(v) * 100.0 for k, v in f["joints"].items()}
            for f in simulated["frames"]]


def worst_gap(path, expected: list[dict[str, np.ndarray]]) -> float:
    bvh = read_bvh(path)
    worst = 0.0
    for k, want in enumerate(expected):
        posed = mixamo_joint_positions(bvh, k + 1)            # frame 0 is the T-pose
        assert set(want) <= set(posed)
        worst = max(worst, max(float(np.abs(posed[n] - p).max()) for n, p in want.items()))
    return worst


@pytest.mark.parametrize("which", [pytest.param("flips", marks=pytest.mark.slow), "demo3d"])
def test_joints_are_named_and_linked_as_mixamo_names_them(which, request):
    _, path, result, simulated = request.getfixturevalue(which)
    doc = Bvh(path.read_text())
    assert sorted(doc.get_joints_names()) == sorted(CONVENTION) and len(CONVENTION) == 22
    assert doc.get_joints_names()[0] == "Hips"
    for name, parent in CONVENTION.items():
        if parent is not None:
            assert doc.joint_parent(name).name == parent, name
    assert doc.joint_channels("Hips")[:3] == ["Xposition", "Yposition", "Zposition"]
    for name in CONVENTION:
        assert sorted(c for c in doc.joint_channels(name) if c.endswith("rotation")) == \
            ["Xrotation", "Yrotation", "Zrotation"], name
    # the motion's frames, one each of simulate's, after the T-pose
    assert doc.nframes == result.frames + 1 == len(simulated["frames"]) + 1 > 100
    assert doc.frame_time == pytest.approx(1.0 / FPS, abs=1e-8)
    assert not set(LINK_NAMES) & set(doc.get_joints_names())


@pytest.mark.parametrize("which", ["flips", "demo3d"])
def test_frame_zero_is_a_t_pose_standing_on_the_ground_y_up_facing_z(which, request):
    _, path, _, _ = request.getfixturevalue(which)
    bvh = read_bvh(path)
    rotations = [c for j in bvh.joints for c in range(j.first_column, j.first_column
                 + len(j.channels)) if j.channels[c - j.first_column].endswith("rotation")]
    assert np.all(bvh.frames[0, rotations] == 0.0)
    p = world_positions(bvh, 0)
    for side, sign in (("Left", 1.0), ("Right", -1.0)):
        arm = p[f"{side}Hand"] - p[f"{side}Arm"]             # straight out sideways
        assert arm[0] * sign > 40.0 and abs(arm[1]) < 1e-9 and abs(arm[2]) < 1e-9
        leg = p[f"{side}Foot"] - p[f"{side}UpLeg"]            # straight down
        assert leg[1] < -60.0 and abs(leg[0]) < 1e-9 and abs(leg[2]) < 1e-9
        toe = p[f"{side}ToeBase.end"] - p[f"{side}Foot"]      # the foot points +Z
        assert toe[2] > 5.0 and abs(toe[0]) < 1e-9
        assert min(p[f"{side}ToeBase"][1], p[f"{side}ToeBase.end"][1]) == \
            pytest.approx(0.0, abs=1e-5)                      # on the ground
    assert p["Head.end"][1] > p["Neck"][1] > p["Hips"][1] > 0.0      # Y up
    assert p["Hips"][1] == pytest.approx(read_bvh(path).frames[0, 1])


def test_2d_bones_are_where_simulate_puts_them(flips):
    session, path, _, simulated = flips
    assert worst_gap(path, simulated_cm_2d(session, simulated)) < 0.01      # cm; bar: 1 cm


def test_3d_bones_are_where_simulate_puts_them(demo3d):
    _, path, _, simulated = demo3d
    assert worst_gap(path, simulated_cm_3d(simulated)) < 0.01              # cm; bar: 1 cm


def test_3d_root_heading_is_simulates(demo3d):
    """The root's Yrotation is 90 - heading (0 faces +Z); and the hips' side axis of the
    file's own pose (LeftUpLeg - RightUpLeg) points to the character's left."""
    _, path, _, simulated = demo3d
    bvh = read_bvh(path)
    hips = bvh.joints[bvh.index("Hips")]
    yaw = bvh.frames[1:, hips.first_column + hips.channels.index("Yrotation")]
    heading = np.array([f["heading_deg"] for f in simulated["frames"]])
    assert np.ptp(heading) > 90.0                                  # the session turns
    gap = (90.0 - yaw - heading + 180.0) % 360.0 - 180.0
    assert np.abs(gap).max() < 1.0
    for k in range(len(heading)):
        w = world_positions(bvh, k + 1)
        left = w["LeftUpLeg"] - w["RightUpLeg"]
        posed = math.degrees(math.atan2(left[0], -left[2]))        # left = (sin h, 0, -cos h)
        assert abs((posed - heading[k] + 180.0) % 360.0 - 180.0) < 1.0, k


def test_3d_feet_stand_on_the_ground(demo3d):
    _, path, _, simulated = demo3d
    bvh = read_bvh(path)
    lowest = [min(min(w[f"{s}ToeBase"][1], w[f"{s}ToeBase.end"][1]) for s in ("Left", "Right"))
              for w in (world_positions(bvh, k) for k in range(len(bvh.frames)))]
    assert min(lowest) > -1.0                                      # never below (cm)
    assert lowest[1] == pytest.approx(0.0, abs=1.0)                # standing at the start
    assert lowest[-1] == pytest.approx(0.0, abs=1.0)               # and at the end


@pytest.mark.parametrize("which", ["flips", "demo3d"])
def test_one_angle_moves_per_joint_and_angles_never_jump(which, request):
    """The channel orders keep each joint's middle angle at 0 (no gimbal lock), so the
    curves are clean for a retargeter; unwrapped: a flip keeps turning past 180."""
    _, path, _, _ = request.getfixturevalue(which)
    bvh = read_bvh(path)
    for joint in bvh.joints:
        rot = [joint.first_column + i for i, c in enumerate(joint.channels)
               if c.endswith("rotation")]
        values = bvh.frames[1:, rot]
        assert np.abs(values[:, 1]).max() < 1e-6, joint.name
        assert np.abs(np.diff(values, axis=0)).max() < 90.0, joint.name
    hips = bvh.joints[0]
    pitch = bvh.frames[1:, hips.first_column + hips.channels.index("Xrotation")]
    assert np.ptp(pitch) > 300.0                                   # whole turns, unwrapped


@pytest.mark.parametrize("order", ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"])
def test_euler_angles_give_back_the_rotation(order):
    rng = np.random.default_rng(7)
    for _ in range(50):
        a, b, c = rng.uniform(-180, 180), rng.uniform(-89, 89), rng.uniform(-180, 180)
        matrix = axis_rotation(order[0], a) @ axis_rotation(order[1], b) \
            @ axis_rotation(order[2], c)
        got = euler_of(matrix, order)
        again = axis_rotation(order[0], got[0]) @ axis_rotation(order[1], got[1]) \
            @ axis_rotation(order[2], got[2])
        assert np.abs(again - matrix).max() < 1e-9
        assert got[1] == pytest.approx(b, abs=1e-7)
    assert set(order) == set(AXES)


def test_continuous_euler_turns_past_the_middle_angles_limit():
    previous = None
    for degrees in range(0, 721, 15):                  # two whole turns about the middle axis
        previous = continuous_euler(axis_rotation("Y", degrees), "ZYX", previous)
        assert previous == pytest.approx((0.0, float(degrees), 0.0), abs=1e-6)


def test_cli_writes_mixamo_by_default_and_native_on_request(tmp_path, capsys):
    walk = str(BUNDLED_SESSIONS / "walk.yaml")
    assert cli.main(["export", walk, "--out", str(tmp_path / "m.bvh")]) == 0
    assert "(a T-pose and " in capsys.readouterr().out
    assert cli.main(["export", walk, "--out", str(tmp_path / "n.bvh"),
                     "--skeleton", "native"]) == 0
    mixamo, native = Bvh((tmp_path / "m.bvh").read_text()), Bvh((tmp_path / "n.bvh").read_text())
    assert tuple(mixamo.get_joints_names()) == MIXAMO_NAMES
    assert sorted(native.get_joints_names()) == sorted(LINK_NAMES)
    assert mixamo.nframes == native.nframes + 1
    assert cli.main(["export", walk, "--out", str(tmp_path / "x.bvh"),
                     "--skeleton", "humanik"]) == 2
    err = capsys.readouterr().err
    assert "--skeleton: invalid choice: 'humanik'" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "x.bvh").exists()


def test_the_2d_mapping_is_the_one_simulated_cm_2d_assumes(flips):
    """The test's reading of the documented origin and scale is the export's."""
    session, _, _, simulated = flips
    frames, character, scene = performed_2d(session)
    mapping = mapping_for(frames, character.skeleton, scene.ground_at)
    assert mapping.origin_px[0] == pytest.approx(simulated["frames"][0]["joints"]["pelvis"][0],
                                                 abs=1e-3)
    assert mapping.cm_per_px == pytest.approx(LEG_CM / character.skeleton.leg_length("l"))


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_a_scene_of_two_characters_writes_one_bvh_each(tmp_path, capsys):
    """Session version 2 (issue 18): NAME-1.bvh and NAME-2.bvh, each character with the
    strokes that drive it (as its own one-character session exports), on its own
    skeleton; its GIF is one film with both."""
    from doodles.io.session import Session, character_session, save_session
    walk = load_session(BUNDLED_SESSIONS / "walk.yaml").strokes
    jump = load_session(BUNDLED_SESSIONS / "example.yaml").strokes
    scene = Session(strokes=walk + jump, characters=("default", "stilts"),
                    drives=(0,) * len(walk) + (1,) * len(jump))
    path = tmp_path / "two.yaml"
    save_session(scene, path)
    assert cli.main(["export", str(path), "--out", str(tmp_path / "two.bvh")]) == 0
    line = capsys.readouterr().out
    first, second = tmp_path / "two-1.bvh", tmp_path / "two-2.bvh"
    assert f"wrote {first}, {second} (a T-pose and up to " in line
    assert not (tmp_path / "two.bvh").exists()
    for i, made in enumerate((first, second)):
        alone = tmp_path / f"alone-{i}.bvh"
        export_session(character_session(load_session(path), i), alone, FPS)
        assert made.read_text() == alone.read_text()
    from doodles.io.character import read_character as load
    for made, name in ((first, "default"), (second, "stilts")):     # each its own skeleton
        bones, bvh = load(name).skeleton, read_bvh(made)
        spine = np.linalg.norm(bvh.joints[bvh.index("Spine")].offset)
        assert spine == pytest.approx(bones.length("pelvis") * LEG_CM / bones.leg_length(),
                                      abs=1e-5)
    # its GIF is one film with both (tests/test_export_cast.py checks what it shows)
    assert cli.main(["export", str(path), "--out", str(tmp_path / "two.gif")]) == 0
    assert (tmp_path / "two.gif").exists() and not (tmp_path / "two-1.gif").exists()
