"""Blender 3.4 imports our Mixamo-named BVH as `simulate --json` has it (issue 18's Must show).

    python bench/blender_bvh.py [SESSION ...]     (default: flips.yaml in 2D, demo3d.yaml in 3D)

For each bundled session: `export` it (--skeleton mixamo, the default) to a BVH, let
Blender's own importer read it headless (tools/blender_bvh_check.py --measure), and hold
what Blender poses against `simulate --json` of the same session at the same rate:

- the frame count (simulate's frames, and the T-pose before them) and the 22 joint names;
- every bone's head (and the head's and toes' End Sites) at every frame, in centimetres
  (2D: simulate's px by the documented mapping, bvh.py; 3D: simulate's metres x 100),
  bar 1 cm;
- a 3D session's heading: the root bone's side axis as Blender turns it against
  simulate's heading_deg, bar 1 degree.

Prints the figures and exits 1 when a bar is missed, 2 when Blender is not installed
(`apt-get install -y blender`). Not in the test run (Blender is not installed for it);
tests/test_bvh_mixamo.py checks the same against the file's own forward kinematics.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from doodles.io.character import read_character as load  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402
from doodles.render.bvh import LEG_CM, BvhMapping  # noqa: E402
from doodles.render.bvh_mixamo import MIXAMO_JOINTS, MIXAMO_NAMES, pose_2d, pose_3d  # noqa: E402
from doodles.render.export import export_session  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402
from doodles.services.simulate import simulate_session  # noqa: E402

FPS = 30
CM_BAR = 1.0
DEG_BAR = 1.0


def expected_poses(session, simulated: dict):
    """simulate --json's frames in the BVH's space (doodles/render/bvh_mixamo.py)."""
    frames = simulated["frames"]
    if simulated.get("mode") == "3d":
        return [pose_3d(f["joints"], f["heading_deg"]) for f in frames]
    scene = scene_for(session.level, session.character)
    hip_x = frames[0]["joints"]["pelvis"][0]
    mapping = BvhMapping((hip_x, scene.ground_at(hip_x)),
                         LEG_CM / load(session.character).skeleton.leg_length("l"))
    return [pose_2d(f["joints"], mapping) for f in frames]


def check(name: str, blender: str, folder: Path) -> bool:
    session = load_session(BUNDLED_SESSIONS / name)
    bvh = folder / (Path(name).stem + ".bvh")
    export_session(session, bvh, FPS)
    measured_path = folder / (Path(name).stem + ".json")
    run = subprocess.run([blender, "--background", "--python",
                          str(ROOT / "tools" / "blender_bvh_check.py"), "--", str(bvh),
                          "--measure", str(measured_path)],
                         capture_output=True, text=True, timeout=600)
    if run.returncode != 0 or not measured_path.exists():
        print(f"{name}: Blender failed: {run.stderr.strip().splitlines()[-1:]}")
        return False
    got = json.loads(measured_path.read_text())
    simulated = simulate_session(session, FPS)
    want = expected_poses(session, simulated)
    ok_frames = got["frames"] == len(want) + 1
    ok_bones = sorted(got["bones"]) == sorted(MIXAMO_NAMES) and got["root"] == "Hips"
    worst = 0.0
    for k, pose in enumerate(want):
        frame = str(got["first"] + k + 1)                # Blender frame 1 is the T-pose
        for joint in MIXAMO_JOINTS:
            if joint.head not in pose.joints:
                continue
            pairs = [(got["heads"][frame][joint.name], pose.joints[joint.head])]
            if joint.end is not None and joint.end != joint.head:
                pairs.append((got["tails"][frame][joint.name], pose.joints[joint.end]))
            for a, b in pairs:
                worst = max(worst, max(abs(x - y) for x, y in zip(a, b, strict=True)))
    ok = ok_frames and ok_bones and worst < CM_BAR
    mode = simulated.get("mode", "2d")
    print(f"{name} ({mode}): Blender frames {got['frames']} (simulate {len(want)} + T-pose) "
          f"{'ok' if ok_frames else 'WRONG'}; bones {len(got['bones'])} "
          f"{'Mixamo-named' if ok_bones else 'WRONG'}; largest bone position difference "
          f"{worst:.4f} cm (bar {CM_BAR} cm)")
    if mode == "3d":
        gaps = [abs((got["side_heading_deg"][str(got["first"] + k + 1)] - f["heading_deg"]
                     + 180.0) % 360.0 - 180.0) for k, f in enumerate(simulated["frames"])]
        spread = max(f["heading_deg"] for f in simulated["frames"]) - \
            min(f["heading_deg"] for f in simulated["frames"])
        print(f"  root heading: largest difference {max(gaps):.4f} degrees over "
              f"{len(gaps)} frames (bar {DEG_BAR}; the heading spans {spread:.0f} degrees)")
        ok = ok and max(gaps) < DEG_BAR
    return ok


def main(argv: list[str]) -> int:
    blender = shutil.which("blender")
    if blender is None:
        print("blender is not installed (apt-get install -y blender)")
        return 2
    version = subprocess.run([blender, "--version"], capture_output=True, text=True).stdout
    print(version.splitlines()[0] if version else "blender (version unknown)")
    with tempfile.TemporaryDirectory() as tmp:
        results = [check(name, blender, Path(tmp)) for name in argv or ["flips.yaml",
                                                                         "demo3d.yaml"]]
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
