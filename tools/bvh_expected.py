"""Joint positions of an exported BVH at a few frames by our own forward kinematics, as
JSON for tools/blender_bvh_check.py: {"<blender frame>": {"<joint>": [x, y, z] cm, and
"<joint>.end" for End Sites}}. Blender numbers frames from 1.

    python tools/bvh_expected.py FILE.bvh [FRAME ...]     (0-based; default: first, middle)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from doodles.render.bvh_check import read_bvh, world_positions  # noqa: E402


def main(argv: list[str]) -> int:
    bvh = read_bvh(argv[0])
    count = len(bvh.frames)
    picks = [int(a) for a in argv[1:]] or [0, count // 2]
    out = {str(k + 1): {name: [round(float(v), 6) for v in xyz]
                        for name, xyz in world_positions(bvh, k).items()} for k in picks}
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
