"""Issue 6's Must shows for the 3D mode, measured over the corpus.

    python bench/landing3d.py [--split tuning stress heldout sessions] [--fps 60]
                              [--worst N] [--sample K]

Every session (tests/corpus/<split>/*.json, sessions/*.yaml) is performed as `mode: 3d`
through the default camera (doodles.world.perform3d.simulate_3d: one stroke after another,
as the app does). For each motion:

- landing: where its feet land against where its last gesture's END RAY meets the ground
  (thesis 5.1.1, 5.2.1), as a share of the leg length; it passes within 2 %.
  "The feet land" is read per motion kind, as the motion ends (Result3D.ends: the pose at
  its run's end, feet down; a sampled frame may fall up to 1/60 s short of it), each
  foot's flat-ankle site taken back onto the plane Q (the hip offset to its side removed):
    * feet together (jump, leap, jump-stomp, flips): the midpoint of the two feet;
    * one foot stepping (walk, tiptoe, stomp, stiff-walk: the swing foot; hop: the
      hopping foot): the foot that moved farthest since the motion's first frame (after
      a leap the feet are apart and the stepping foot may end behind the other);
    * feet sliding (shuffle, slide, moonwalk: each foot slides by the doodle's span):
      the foot farthest along the motion's travel, the one that arrived.
- heading: the largest turn of the heading between two consecutive frames, scaled to
  60 fps (the bar: 30 degrees).
- joint speed: the farthest any joint moves between two consecutive frames, scaled to
  60 fps, as a share of the leg (the bar: 2D's 40 px a 60 fps frame for the default's
  112 px leg, 0.357; issue 16, and the eighth outside review's N5: a 180-degree turn on
  the spot swept the hands 0.40 leg a frame).

Prints the pass rate (per kind and over all), the worst cases and the heading figure as
one JSON line at the end. tests/test_3d_landing.py asserts the same on a sample.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.synthesis_check import SPLITS, session_files  # noqa: E402  (the same corpus)
from doodles.character.model import Character, character_from_dict  # noqa: E402
from doodles.io.character import load_character  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402
from doodles.world.camera import Camera  # noqa: E402
from doodles.world.map3d import PX_PER_M  # noqa: E402
from doodles.world.perform3d import Result3D, foot_site, simulate_3d  # noqa: E402
from doodles.world.place3d import JOINT_BAR_LEG  # noqa: E402  (the turn's own bar)

FEET_TOGETHER = ("jump", "leap", "jump-stomp", "front-flip", "back-flip")
SLIDING = ("shuffle", "slide", "moonwalk")
LANDING_LEG_RATIO = 0.02
HEADING_BAR_DEG = 30.0


def landed_point(first, last, kind: str, character: Character) -> np.ndarray:
    """Where the feet landed on plane Q at a motion's last frame (module doc); first: its
    first frame."""
    sites = {s: foot_site(last, s, character) for s in ("l", "r")}
    if kind in FEET_TOGETHER:
        return (sites["l"] + sites["r"]) / 2.0
    if kind in SLIDING:
        h = math.radians(last.heading_deg)
        forward = np.array([math.cos(h), 0.0, math.sin(h)])
        return max(sites.values(), key=lambda p: float(p @ forward))
    moved = {s: float(np.linalg.norm(sites[s] - foot_site(first, s, character))) for s in sites}
    return sites[max(moved, key=moved.get)]


def end_targets(result: Result3D) -> list[np.ndarray]:
    """Per motion: where its last gesture's end ray meets the ground."""
    out = []
    for plan in result.plans:
        for m in plan.motions:
            g = m.gestures[-1]
            out.append(plan.mapped.ground_of(0, g.end))
    return out


def measure(result: Result3D, character: Character, fps: float) -> dict:
    """{"landing": [(error as share of the leg, kind, motion index)], "heading_deg": max,
    "joint_leg": the largest joint move in a 60 fps frame, share of the leg,
    "turn_joint_leg": the same over the frames in which the heading turns}."""
    leg = character.skeleton.leg_length() / PX_PER_M
    ends = {f.motion_index: f for f in result.ends}
    first = {}
    for f in result.frames:
        if f.motion_index is not None:
            first.setdefault(f.motion_index, f)
    landing = []
    for i, (m, target) in enumerate(zip(result.motions, end_targets(result), strict=True)):
        frame = ends[i]
        began = first.get(i, frame)           # the feet as the motion began (its first frame)
        got = landed_point(began, frame, m.kind, character)
        err = float(np.linalg.norm(got - target)) / leg
        landing.append((err, m.kind, i))
    headings = np.radians([f.heading_deg for f in result.frames])
    steps = np.abs((np.diff(headings) + math.pi) % (2 * math.pi) - math.pi)
    worst = math.degrees(float(steps.max())) * fps / 60.0 if len(steps) else 0.0
    names = sorted(result.frames[0].joints) if result.frames else []
    at = np.array([[f.joints[n] for n in names] for f in result.frames]).reshape(-1, len(names), 3)
    moves = np.linalg.norm(np.diff(at, axis=0), axis=2) if len(at) > 1 else np.zeros((0, 1))
    joint = float(moves.max()) * fps / 60.0 / leg if moves.size else 0.0
    turning = steps > 1e-9                    # the frames the heading turns in (the sweep)
    turn_joint = float(moves[turning].max()) * fps / 60.0 / leg if turning.any() else 0.0
    return {"landing": landing, "heading_deg": worst, "joint_leg": joint,
            "turn_joint_leg": turn_joint}


def measure_file(path: Path, character: Character, camera: Camera, fps: float) -> dict:
    session = load_session(path)
    strokes = [s for s in session.strokes if len(s) >= 2]
    result = simulate_3d(strokes, character, scene_for("default", "default"), camera, fps)
    return measure(result, character, fps)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", nargs="*", default=list(SPLITS))
    parser.add_argument("--fps", type=float, default=60.0)
    parser.add_argument("--worst", type=int, default=12, help="show this many worst landings")
    parser.add_argument("--sample", type=int, default=1, help="every K-th file only")
    args = parser.parse_args()
    character = character_from_dict(load_character("default"), "characters/default.yaml")
    camera = Camera()
    rows, headings, joints, errors = [], [], [], []
    for path in session_files(args.split)[::args.sample]:
        try:
            got = measure_file(path, character, camera, args.fps)
        except Exception as exc:               # a crash is a failure to report, not to hide
            errors.append(f"{path.name}: {type(exc).__name__}: {exc}")
            continue
        rows += [(e, k, f"{path.parent.name}/{path.name}#{i}") for e, k, i in got["landing"]]
        headings.append((got["heading_deg"], path.name))
        joints.append((got["joint_leg"], path.name))
    by_kind = defaultdict(list)
    for e, k, _ in rows:
        by_kind[k].append(e)
    for kind, errs in sorted(by_kind.items()):
        ok = sum(e <= LANDING_LEG_RATIO for e in errs)
        print(f"{kind:11s} {ok:4d}/{len(errs):4d} within 2 % of the leg, "
              f"worst {100 * max(errs):.2f} %")
    print("worst landings:")
    for e, k, where in sorted(rows, reverse=True)[:args.worst]:
        print(f"  {100 * e:8.2f} % of the leg  {k:11s} {where}")
    worst_heading = max(headings, default=(0.0, ""))
    worst_joint = max(joints, default=(0.0, ""))
    over = sum(j > JOINT_BAR_LEG for j, _ in joints)
    print(f"joint speed: {over} of {len(joints)} sessions have a joint moving more than "
          f"{JOINT_BAR_LEG:.3f} leg in a 60 fps frame; median "
          f"{float(np.median([j for j, _ in joints])) if joints else 0.0:.3f}, worst "
          f"{worst_joint[0]:.3f} ({worst_joint[1]})")
    for line in errors:
        print("ERROR", line)
    passed = sum(e <= LANDING_LEG_RATIO for e, _, _ in rows)
    worst = max((e for e, _, _ in rows), default=0.0)
    print(json.dumps({"motions": len(rows),
                      "landing_pass_rate": round(passed / max(len(rows), 1), 4),
                      "landing_worst_leg_pct": round(100 * worst, 3),
                      "heading_max_deg_per_frame_60fps": round(worst_heading[0], 3),
                      "heading_worst_file": worst_heading[1],
                      "joint_max_leg_per_frame_60fps": round(worst_joint[0], 4),
                      "joint_worst_file": worst_joint[1], "errors": len(errors)}))


if __name__ == "__main__":
    main()
