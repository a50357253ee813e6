"""The README's table of motions is the controller files' (doodles/motion/table.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from doodles.motion.synth.registry import load_registry
from doodles.motion.table import BEGIN, END, motion_table, with_table

README = Path(__file__).resolve().parent.parent / "README.md"


def test_the_readme_table_of_motions_is_the_controller_files():
    text = README.read_text(encoding="utf-8")
    registry = load_registry()
    assert with_table(text, registry) == text, "run: python tools/motion_table.py --write"
    rows = text.split(BEGIN)[1].split(END)[0].strip().splitlines()[2:]
    assert [r.split("`")[1] for r in rows] == list(registry.kinds())
    assert len(rows) == len(list(Path(registry.specs[0].path).parent.glob("*.yaml"))) - 1


def test_the_table_says_what_a_controller_file_says(tmp_path):
    (tmp_path / "twirl.yaml").write_text(
        "motion: twirl\npriority: 5\ntags: [ground]\nsound: swish\n"
        "trigger: {pattern: [down-loop, line], when: [{short: [2]}, feet-together]}\n"
        "states:\n  - {name: A, keyframe: stand, fraction: 1, behaviours: [plant_feet]}\n")
    rows = motion_table(load_registry([tmp_path])).splitlines()
    assert rows[2] == ("| `twirl` | down-loop-line: short (2), feet-together | ground | swish |")


def test_a_readme_without_the_markers_is_refused():
    with pytest.raises(ValueError, match="markers"):
        with_table("# no table here\n", load_registry())
