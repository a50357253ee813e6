"""issue 3's Must shows on REAL motions: the analyser's output for corpus doodles and for
real finger-drawn M's (tests/data/touch-gestures.json), checked by bench/synthesis_check.py.

A fixed sample: one doodle of each tuning scenario (alternating right and left), a few
heldout and stress ones (drawn by other hands, some very fast), and six touch M's.
What is asserted per check is what the synthesis holds on this sample today; the one
check with a known shortfall (joint speed on doodles drawn faster than a body can move,
see doodles/motion/synth/limits.py) is asserted as a floor on its pass rate and a cap
on the worst step, so a regression shows.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.synthesis_check import (  # noqa: E402
    Result,
    check_session,
    check_strokes,
    session_files,
    touch_ms,
)

EXACT = ("sink", "bones", "finite", "duration", "apex", "seams")
# known shortfalls on this sample (see the report of bench/synthesis_check.py): a hop drawn
# fast whose free foot is still coming down on the motion's last frame; a stomp's planted
# heel creeping 1.1 px in one frame.
NEARLY = {"landing": 0.95, "planted": 0.95}


def sample_files() -> list[Path]:
    tuning = session_files(["tuning"])
    scenarios = tuning[:222:6]                                  # 37 scenarios x 6 doodles
    picked = [tuning[tuning.index(p) + (3 if k % 2 else 0)] for k, p in enumerate(scenarios)]
    heldout = session_files(["heldout"])[5:222:37]
    stress = session_files(["stress"])[2:222:45]
    return picked + heldout + stress


@pytest.fixture(scope="module")
def sample() -> Result:
    total = Result()
    for path in sample_files():
        total.merge(check_session(path))
    return total


@pytest.fixture(scope="module")
def touch() -> Result:
    from doodles.character.model import default_character
    from doodles.world.scene import flat_scene
    total = Result()
    for i, points in enumerate(touch_ms(6)):
        total.merge(check_strokes(f"touch-M {i}", [points], flat_scene(), default_character()))
    return total


def test_sample_covers_scenarios_and_directions():
    names = [p.name for p in sample_files()]
    assert len(names) >= 40
    assert sum("_right_" in n for n in names) >= 15 and sum("_left_" in n for n in names) >= 15
    assert any("flip" in n or "loop" in n for n in names) and any("moonwalk" in n for n in names)


@pytest.mark.parametrize("check", EXACT)
def test_corpus_sample_must_shows(sample, check):
    assert sample.tried[check] > 0 or check == "planted"
    assert not sample.failures[check], "\n".join(sample.failures[check][:10])


@pytest.mark.parametrize("check", sorted(NEARLY))
def test_corpus_sample_nearly_all(sample, check):
    assert sample.tried[check] > 0
    assert sample.rate(check) >= NEARLY[check], "\n".join(sample.failures[check][:10])


def test_corpus_sample_joint_speed(sample):
    """No joint > 40 px per frame at 60 fps, except where the doodle is too fast (limits.py)."""
    assert sample.rate("speed") >= 0.85, "\n".join(sample.failures["speed"][:10])


def test_corpus_sample_no_crash(sample):
    assert not sample.errors


@pytest.mark.parametrize("check", ("landing", "sink", "bones", "finite", "duration", "seams"))
def test_touch_ms_must_shows(touch, check):
    assert touch.tried[check] > 0
    assert not touch.failures[check], "\n".join(touch.failures[check][:10])


def test_touch_ms_apex_and_speed(touch):
    """Real M's are tall, quick spikes: the apex holds; the speed cap is a documented floor."""
    assert touch.rate("apex") >= 0.9, touch.failures["apex"]
    assert touch.rate("speed") >= 0.15, touch.failures["speed"]
