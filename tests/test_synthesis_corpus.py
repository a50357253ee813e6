"""issue 3's Must shows on REAL motions: the analyser's output for corpus doodles and for
real finger-drawn M's (tests/data/touch-gestures.json), checked by bench/synthesis_check.py.

A fixed sample: one doodle of each tuning scenario (alternating right and left), a few
heldout and stress ones (drawn by other hands, some very fast), and six touch M's.
What is asserted per check is what the synthesis holds on this sample today. Joint speed
holds everywhere: a doodle drawn faster than a body can move is slowed down just enough
(doodles/motion/synth/runner.py), which the duration check checks is exactly as much as
the limit needed; the sample has such doodles, and ones played at their drawn time.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

# corpus-wide (a doodle of every scenario through the analyser and the synthesis, ~4 s):
# .ci/run's slow run; the default run's synthesis checks are test_synthesis_moves.py and
# the golden poses (test_golden_poses.py)
pytestmark = pytest.mark.slow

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

EXACT = ("sink", "bones", "finite", "speed", "duration", "clearance", "rest", "seams")
# known shortfalls on this sample (see the report of bench/synthesis_check.py): a leap's
# trailing foot landing out of the legs' reach behind (stress); a stomp's planted heel
# creeping 1.1 px in one frame.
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
    from doodles.io.character import default_character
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


def test_corpus_sample_timing_literal_or_slowed_just_enough(sample):
    """Most motions keep their drawn time; the fast ones are slowed, none beyond 8x."""
    stretched = [k for k in sample.stretches if k != 1.0]
    assert len(sample.stretches) == sample.tried["duration"]
    assert 5 <= len(stretched) <= 0.35 * len(sample.stretches)
    assert min(stretched) > 1.0 and max(stretched) <= 8.0


def test_corpus_sample_no_crash(sample):
    assert not sample.errors


@pytest.mark.parametrize("check", ("landing", "sink", "bones", "finite", "speed", "duration",
                                   "seams"))
def test_touch_ms_must_shows(touch, check):
    assert touch.tried[check] > 0
    assert not touch.failures[check], "\n".join(touch.failures[check][:10])


def test_touch_ms_apex_and_slowed_spikes(touch):
    """Real M's are tall, quick spikes: the feet clear the apex; most are slowed to be
    performable."""
    assert touch.tried["clearance"] > 0
    assert touch.rate("clearance") >= 0.9, touch.failures["clearance"]
    assert sum(k > 1.0 for k in touch.stretches) >= len(touch.stretches) // 2
