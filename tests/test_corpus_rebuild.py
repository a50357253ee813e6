"""The committed corpora are exactly what their generators build (issue 15, Deliver 5):
a change to a generator shows as a failing test here, to be rebuilt and committed on
purpose, and nobody tunes on a set that no longer matches its generator.

Slow (each set is built again, 10-30 s each): .ci/run runs it with the long checks.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.corpus import build

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow

# the outside generators' committed sets and the seed each was built with (their READMEs)
OUTSIDE = {"othergen": [], "thirdgen": [], "fourthgen": ["--seed", "5"]}


def same_files(built: Path, committed: Path) -> list[str]:
    """The names of the files that differ, or exist on one side only."""
    names = {p.name for p in built.iterdir()} | {p.name for p in committed.iterdir()}
    return sorted(n for n in names if not (built / n).is_file() or not (committed / n).is_file()
                  or (built / n).read_bytes() != (committed / n).read_bytes())


@pytest.mark.parametrize("split", ["tuning", "stress", "heldout"])
def test_strokegen_corpus_is_its_rebuild(split, tmp_path):
    build.build(split, tmp_path)
    assert same_files(tmp_path / split, ROOT / "tests" / "corpus" / split) == []


@pytest.mark.parametrize("generator", sorted(OUTSIDE))
def test_outside_generator_set_is_its_rebuild(generator, tmp_path):
    subprocess.run([sys.executable, str(ROOT / "tools" / generator / "gen.py"),
                    "--out", str(tmp_path), *OUTSIDE[generator]],
                   check=True, capture_output=True, cwd=ROOT)
    assert same_files(tmp_path, ROOT / "tools" / generator / "out") == []
