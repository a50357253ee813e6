"""The synthetic doodle generator does what it claims (tests/corpus/strokegen.py).

Whole pixels, strictly increasing millisecond stamps, device rates in range, mice silent
when still and fingers/pens repeating, pauses really still, loops really crossing, left
doodles the mirror of right ones, labels following SPEC 5, and the corpus on disk
consistent with its labels.
"""

from __future__ import annotations

import json
import sys
from itertools import islice
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tests.corpus import build  # noqa: E402
from tests.corpus import strokegen as sg  # noqa: E402

CORPUS = ROOT / "tests" / "corpus"


def _doodle(split: str, name: str, direction: str = "right", seed: int = 7) -> sg.Doodle:
    items = sg.SINGLES.get(name) or sg.CHAINS[name]
    return sg.make_doodle(np.random.default_rng(seed), sg.SPLITS[split], items, direction, name)


@pytest.fixture(scope="module")
def sample():
    """A spread of doodles from both splits (all scenarios, both directions)."""
    out = []
    for split in ("tuning", "heldout"):
        for k, name in enumerate(list(sg.SINGLES) + list(sg.CHAINS)):
            out.append(_doodle(split, name, ("right", "left")[k % 2], seed=100 + k))
    return out


@pytest.mark.slow     # builds a doodle of every scenario (~1-3 s): .ci/run's slow run
def test_whole_pixels_and_millisecond_stamps(sample):
    for d in sample:
        pts = d.points
        assert len(pts) >= 3
        assert all(isinstance(x, int) and isinstance(y, int) for x, y, _ in pts)
        t = np.array([p[2] for p in pts])
        assert t[0] == 0.0
        assert np.all(np.diff(t) > 0.0005), "timestamps must strictly increase"
        assert np.allclose(t * 1000, np.round(t * 1000), atol=1e-6), "stamps in whole ms"


@pytest.mark.slow     # builds a doodle of every scenario (~1-3 s): .ci/run's slow run
def test_device_rates_and_silence(sample):
    for d in sample:
        assert 60 <= d.hand.rate_hz <= 200
        xy = np.array([p[:2] for p in d.points])
        same = np.all(xy[1:] == xy[:-1], axis=1)
        dt = np.diff([p[2] for p in d.points])
        if d.hand.repeats_when_still:
            # touch and pen report at their rate, moving or not
            assert 1 / 200 * 0.6 <= np.median(dt) <= 1 / 60 * 1.4
        else:
            assert not same.any(), "a mouse sends nothing when it does not move"
            assert np.median(dt) >= 1 / 200 * 0.6


@pytest.mark.slow     # builds a doodle of every scenario (~1-3 s): .ci/run's slow run
def test_pauses_are_still(sample):
    """A paused line holds the pen still for 0.3-0.8 s: a gap (mouse) or repeats (pen)."""
    for d in sample:
        if "paused" not in d.labels["scenario"]:
            continue
        pts = d.points
        longest, start = 0.0, 0
        for i in range(1, len(pts)):
            if abs(pts[i][0] - pts[start][0]) > 2 or abs(pts[i][1] - pts[start][1]) > 2:
                longest = max(longest, pts[i][2] - pts[start][2])
                start = i
        assert longest >= 0.28, (d.labels["scenario"], longest)


@pytest.mark.slow     # builds a doodle of every scenario (~1-3 s): .ci/run's slow run
def test_loops_really_cross():
    for split in ("tuning", "heldout"):
        for name in ("up-loop-1", "up-loop-2", "up-loop-3", "down-loop-1", "down-loop-3"):
            for seed in range(3):
                d = _doodle(split, name, seed=seed)
                loops = d.labels["gestures"][0]["loops"]
                assert sg.crossings(d.canonical) == loops
                screen = np.array([p[:2] for p in d.points], float)
                screen += np.random.default_rng(0).normal(0, 1e-3, screen.shape)  # no ties
                assert sg.crossings(screen) >= loops


def test_left_is_the_mirror_of_right():
    for name in ("tiptoe", "up-loop-2", "fig6.18-step-leap-flip-shuffle-hop", "moonwalk"):
        right, left = _doodle("tuning", name, "right", 3), _doodle("tuning", name, "left", 3)
        assert len(right.points) == len(left.points)
        for (xr, yr, tr), (xl, yl, tl) in zip(right.points, left.points):
            assert xl == sg.SCENE["width"] - xr and yl == yr and tl == tr
        for gr, gl in zip(right.labels["gestures"], left.labels["gestures"]):
            assert gr["kind"] == gl["kind"] and gr["direction"] != gl["direction"]


def test_sizes_are_clear_of_the_thresholds():
    ground = sg.SCENE["ground_y"]
    for seed in range(4):
        step = _doodle("heldout", "walk", seed=seed).points
        xs, ys = [p[0] for p in step], [p[1] for p in step]
        assert ground - min(ys) <= sg.STEP_MAX_APEX + 4 and max(xs) - min(xs) <= 110
        jump = _doodle("heldout", "jump", seed=seed).points
        xs, ys = [p[0] for p in jump], [p[1] for p in jump]
        assert ground - min(ys) >= sg.JUMP_MIN_APEX - 4 or max(xs) - min(xs) >= 160


def test_labels_follow_the_motion_table():
    lab = sg.labels_for(sg.CHAINS["fig6.18-step-leap-flip-shuffle-hop"], "right")
    assert [m["kind"] for m in lab["motions"]] == ["walk", "leap", "front-flip", "shuffle", "hop"]
    lab = sg.labels_for(sg.CHAINS["fig6.19-steps-moonwalk-flip"], "left")
    assert [m["kind"] for m in lab["motions"]] == ["walk", "walk", "moonwalk", "front-flip"]
    assert [g["direction"] for g in lab["gestures"]] == ["left"] * 3 + ["right", "left", "left"]
    lab = sg.labels_for([sg.DOWN(2)], "left")
    assert lab["motions"] == [{"kind": "back-flip", "loops": 2}]
    lab = sg.labels_for([sg.A("jump"), sg.A("jump"), sg.L("slide", 2)], "right")
    assert [m["kind"] for m in lab["motions"]] == ["jump", "jump", "slide", "slide"]


def test_build_is_deterministic():
    first = [(stem, d.points) for stem, d in islice(build.doodles("heldout"), 6)]
    again = [(stem, d.points) for stem, d in islice(build.doodles("heldout"), 6)]
    assert first == again


@pytest.mark.parametrize("split", ["tuning", "heldout"])
def test_corpus_on_disk(split):
    folder = CORPUS / split
    labels = json.loads((folder / "labels.json").read_text())
    files = {p.name for p in folder.glob("*.json")} - {"labels.json"}
    assert files == set(labels) and 200 <= len(files) <= 320
    assert sum((folder / f).stat().st_size for f in files) < 4_000_000
    for name in sorted(files)[::9]:
        data = json.loads((folder / name).read_text())
        assert data["format"] == "motion-doodles-session" and data["version"] == 1
        assert len(data["strokes"]) == 1
        if not labels[name].get("unlabelled"):
            truth = labels[name]
            assert truth["gestures"] and truth["motions"] and truth["scenario"]
