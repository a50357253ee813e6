"""Print the README's table of motions from the controller files, or write it into README.md.

    python tools/motion_table.py            # print the table
    python tools/motion_table.py --write    # put it into README.md between its markers
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from doodles.io.atomic import write_atomic  # noqa: E402
from doodles.motion.synth.registry import load_registry  # noqa: E402
from doodles.motion.table import motion_table, with_table  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="rewrite README.md's table")
    args = parser.parse_args()
    registry = load_registry()          # the project's motions only, not the user's own
    if not args.write:
        print(motion_table(registry))
        return 0
    readme = ROOT / "README.md"
    write_atomic(readme, with_table(readme.read_text(encoding="utf-8"), registry))
    print(f"wrote the table of {len(registry.specs)} motions into {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
