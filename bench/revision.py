"""A bench script's figures for another revision's synthesis, on today's data, in the same
run: the old and the new side by side on one (shared, noisy) machine.

`figures_at(rev, script, args)` exports `rev`'s doodles/ and bench/ (`git archive`) into a
temporary folder, links today's tests/ (the corpus) into it, puts today's copy of the
script beside them, and runs it there with `--root <folder> --json ARGS`: the script's own
measure, the revision's code. Its JSON output comes back as a dict.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ("tests", "characters", "levels", "config.yaml")   # today's data, not the revision's


def figures_at(rev: str, script: Path, args: list[str]) -> dict:
    """`script`'s --json figures run against revision `rev`'s doodles/ and bench/."""
    with tempfile.TemporaryDirectory(prefix=f"{script.stem}-{rev}-") as tmp:
        folder = Path(tmp)
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "doodles", "bench"],
                                 check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        for name in SHARED:
            if (ROOT / name).exists() and not (folder / name).exists():
                (folder / name).symlink_to(ROOT / name)
        copy = folder / "bench" / script.name
        copy.write_text(script.read_text())
        cmd = [sys.executable, str(copy), "--root", tmp, "--json", *args]
        out = subprocess.run(cmd, check=True, capture_output=True, text=True,
                             env=dict(os.environ, PYTHONPATH=tmp), cwd=tmp).stdout
    return json.loads(out)
