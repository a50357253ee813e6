"""Incremental analysis equals batch analysis on human-like strokes, and it reports
gestures while the pen is still down (SPEC section 2: nothing waits for pen-up except
what must)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from shapes import fed

from doodles.sketch.analyzer import Analyzer, analyze_stroke

CORPUS = Path(__file__).resolve().parent / "corpus"
FILES = sorted(p for split in ("tuning", "stress") for p in (CORPUS / split).glob("*.json")
               if p.name != "labels.json")[::4]


@pytest.mark.slow   # corpus-wide (~3 s): .ci/run; test_properties.py checks it in the default run
@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_incremental_equals_batch_on_corpus(path):
    points = json.loads(path.read_text())["strokes"][0]
    _, seen = fed(points)
    assert tuple(seen) == analyze_stroke(points).gestures


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_chains_are_reported_while_drawing():
    """In a chain of doodles every gesture but the last few is out before pen-up."""
    early = total = 0
    for path in FILES:
        points = json.loads(path.read_text())["strokes"][0]
        analyzer = Analyzer()
        before_up = sum(len(analyzer.add(x, y, t)) for x, y, t in points)
        after = len(analyzer.finish())
        if before_up + after >= 3:
            early += before_up
            total += before_up + after
    assert total > 0 and early / total > 0.5


# chains where a step waits for a moonwalk that may follow (issue 14): walks, a moonwalk
# among steps and a flip, a shuffle between steps, a stiff step, a random chain
MOTION_FILES = [CORPUS / "tuning" / name for name in (
    "114_walks_right_0.json", "207_fig6.19-steps-moonwalk-flip_left_0.json",
    "186_fig6.16-step-shuffle_right_0.json", "193_fig6.17-stiff-step_right_1.json",
    "223_random-chain_left_01.json")]


def _live_motions_equal_batch(path):
    from doodles.config import default_config
    from doodles.pipeline import analyze, commit_times
    from doodles.world.scene import flat_scene

    strokes = json.loads(path.read_text())["strokes"]
    scene, config = flat_scene(), default_config()
    timed = commit_times(strokes, scene, config)
    batch = analyze(strokes, scene, config).motions
    assert [m for m, _ in timed] == list(batch)
    return timed


@pytest.mark.parametrize("path", MOTION_FILES, ids=lambda p: p.stem)
def test_motions_handed_over_live_equal_batch(path):
    timed = _live_motions_equal_batch(path)
    assert timed


@pytest.mark.slow   # corpus-wide: bench/latency.py counts it over every set
@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_motions_handed_over_live_equal_batch_on_corpus(path):
    _live_motions_equal_batch(path)
