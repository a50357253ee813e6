"""Golden poses: the bundled sessions perform exactly as recorded (issue 15).

Every session in doodles/data/sessions/ (and tests/data/new-motions.yaml, the two motions
that are data alone) is simulated as `main.py simulate` does, at 30 fps; its motions and
its poses (every joint of every frame, to 0.01 px) are hashed and compared with
tests/data/golden_poses.json. A change to the analyser, the motion table or the synthesis
that moves anything a child would see fails here, saying whether the motions changed or
only the poses. When the change is on purpose, look at it, then record the new poses:

    python tests/test_golden_poses.py --record

and commit tests/data/golden_poses.json with the change, saying why the poses moved.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import pytest  # noqa: E402

from doodles.io.session import load_session  # noqa: E402
from doodles.services.simulate import simulate_session  # noqa: E402

GOLDEN = ROOT / "tests" / "data" / "golden_poses.json"
FPS = 30.0
SESSIONS = sorted((ROOT / "doodles" / "data" / "sessions").glob("*.yaml")) + [
    ROOT / "tests" / "data" / "new-motions.yaml"]
RECORD = "python tests/test_golden_poses.py --record"


def _digest(value) -> str:
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def _rounded(value, places: int):
    if isinstance(value, float):
        return round(value, places) + 0.0          # no -0.0
    if isinstance(value, dict):
        return {k: _rounded(v, places) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_rounded(v, places) for v in value]
    return value


def fingerprint(path: Path) -> dict:
    """What is compared: the motions (kinds, loops, times, places) and a hash of every
    frame's state and joints (2D: to 0.01 px; 3D, in metres: to 0.1 mm)."""
    result = simulate_session(load_session(path), fps=FPS)
    places = 4 if str(result.get("units", "")).startswith("m") else 2
    motions = _rounded(result["motions"], places)
    poses = [[frame["state"], _rounded(frame["joints"], places)] for frame in result["frames"]]
    return {"motions": [f"{m['kind']}x{m['loops']}" for m in motions],
            "motions_sha256": _digest(motions), "frames": len(poses),
            "poses_sha256": _digest(poses)}


def name_of(path: Path) -> str:
    return str(path.relative_to(ROOT))


def recorded() -> dict:
    return json.loads(GOLDEN.read_text(encoding="utf-8")) if GOLDEN.exists() else {}


def test_every_bundled_session_is_recorded():
    assert sorted(recorded()) == sorted(name_of(p) for p in SESSIONS), (
        f"sessions were added or removed: {RECORD}")


@pytest.mark.parametrize("path", SESSIONS, ids=lambda p: p.name)
def test_the_session_performs_as_recorded(path):
    want = recorded().get(name_of(path))
    assert want is not None, f"{name_of(path)} has no golden poses: {RECORD}"
    got = fingerprint(path)
    if got["motions_sha256"] != want["motions_sha256"]:
        pytest.fail(f"{name_of(path)}: the motions changed ({want['motions']} -> "
                    f"{got['motions']}); if on purpose: {RECORD}")
    if got != want:
        pytest.fail(f"{name_of(path)}: same motions, other poses ({want['frames']} -> "
                    f"{got['frames']} frames); if on purpose: {RECORD}")


def test_the_new_motions_session_makes_them():
    """The session drawn into the app for the new motions (README, Motions)."""
    assert recorded()[name_of(SESSIONS[-1])]["motions"] == ["skipx0", "skipx0", "cartwheelx1"]


def record() -> None:
    from doodles.io.atomic import write_atomic
    table = {name_of(p): fingerprint(p) for p in SESSIONS}
    write_atomic(GOLDEN, json.dumps(table, indent=1, sort_keys=True) + "\n")
    print(f"recorded {len(table)} sessions' poses in {GOLDEN}")


if __name__ == "__main__":
    if sys.argv[1:] != ["--record"]:
        sys.exit(f"usage: {RECORD}")
    record()
