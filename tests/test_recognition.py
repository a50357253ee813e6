"""Recognition on doodles the analyser was not tuned on, and on real finger strokes.

- tests/corpus/heldout: synthetic children's doodles (tests/corpus/strokegen.py) drawn with
  other seeds AND other hands/devices than tests/corpus/tuning; every gesture of a doodle
  must be right (kind, direction, loops) in >= 95 % of them (the bar), every motion in
  >= 90 %.
- tests/data/touch-gestures.json: real single-stroke finger gestures (Vatavu et al. 2017
  low-vision set, via Gester): an "M" is two spikes drawn to the right, a swipe is one line
  in its direction, in >= 95 % of the samples (a few real samples are malformed).
- odd strokes (scribbles, taps, a pen held still) must not crash the analyser.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.recognition import evaluate, gesture_text, print_report  # noqa: E402

# corpus-wide (every held-out doodle, every other hand, every real finger stroke; ~14 s):
# run by .ci/run with the slow checks
pytestmark = pytest.mark.slow

TOUCH = ROOT / "tests" / "data" / "touch-gestures.json"
# Issue 2's bar: 95 % of held-out doodles with every gesture right (today 95.9 %; tuning
# 99.6 %, stress 95.9 %), 90 % with every motion right (95.9 %).
GESTURES_MIN = 0.95
MOTIONS_MIN = 0.90
TOUCH_MIN = 0.95
EXPECTED_TOUCH = {"letter_M": [("spike", "right", 0), ("spike", "right", 0)],
                  "left": [("line", "left", 0)], "right": [("line", "right", 0)]}


@pytest.fixture(scope="module")
def heldout():
    return evaluate("heldout")


def test_heldout_gestures(heldout, capsys):
    if heldout.gestures_rate < GESTURES_MIN:
        with capsys.disabled():
            print_report(heldout, show_failures=15)
    assert heldout.gestures_rate >= GESTURES_MIN, (
        f"{100 * heldout.gestures_rate:.1f} % of heldout doodles have every gesture right "
        f"(need {100 * GESTURES_MIN:.0f} %); run bench/recognition.py --split heldout")


def test_heldout_motions(heldout):
    assert heldout.motions_rate >= MOTIONS_MIN, (
        f"{100 * heldout.motions_rate:.1f} % of heldout doodles have every motion right "
        f"(need {100 * MOTIONS_MIN:.0f} %); run bench/recognition.py --split heldout")


def test_odd_strokes_do_not_crash(heldout):
    assert heldout.odd_count > 0
    assert not heldout.odd_errors, heldout.odd_errors


def test_real_touch_gestures():
    from doodles.pipeline import analyze
    from doodles.world.scene import flat_scene

    scene = flat_scene()
    samples = json.loads(TOUCH.read_text())["samples"]
    wrong = []
    for index, sample in enumerate(samples):
        want = EXPECTED_TOUCH[sample["gesture"]]
        try:
            got = analyze([sample["points"]], scene).to_json()["gestures"]
            got = [(g["kind"], g["direction"], int(g["loops"])) for g in got]
        except Exception as exc:                  # a crash counts as wrong, and is shown
            got = [(f"CRASH {type(exc).__name__}: {exc}", "", 0)]
        if got != want:
            wrong.append((index, sample["gesture"], sample.get("subject"), got))
    rate = 1 - len(wrong) / len(samples)
    for index, kind, subject, got in wrong[:40]:
        print(f"touch sample {index} ({kind}, subject {subject}): got {gesture_text(got)}")
    assert rate >= TOUCH_MIN, (f"{100 * rate:.1f} % of {len(samples)} real touch gestures "
                               f"read right (need {100 * TOUCH_MIN:.0f} %)")


# Three more hands, each written from SPEC alone by someone who never saw the analyser:
# tools/othergen (jerk-limited strokes re-timed), tools/thirdgen (sigma-lognormal pen,
# four devices) and tools/fourthgen (a spring chasing a child's planned path, device event
# quirks taken from the real touch data). Their out/ folders are tuned on now, so these
# guard their figures (95.0, 95.7 and 96.3 % every gesture right) against regressions;
# fresh seeds, never tuned on, read 95.7-98.7 % (python tools/thirdgen/gen.py --seed N
# --out DIR, then score.py --dir DIR; the same for fourthgen).
OTHER_HANDS = {"tools/othergen/out": 0.92, "tools/thirdgen/out": 0.93,
               "tools/fourthgen/out": 0.94}


@pytest.mark.parametrize("folder", sorted(OTHER_HANDS))
def test_other_hands(folder):
    from doodles.pipeline import analyze
    from doodles.world.scene import flat_scene

    scene = flat_scene()
    labels = json.loads((ROOT / folder / "labels.json").read_text())
    right = 0
    for name, label in sorted(labels.items()):
        strokes = json.loads((ROOT / folder / name).read_text())["strokes"]
        got = analyze(strokes, scene).to_json()["gestures"]
        want = [(g["kind"], g["direction"], int(g["loops"])) for g in label["gestures"]]
        right += [(g["kind"], g["direction"], int(g["loops"])) for g in got] == want
    rate = right / len(labels)
    assert rate >= OTHER_HANDS[folder], f"{folder}: {100 * rate:.1f} % every gesture right"
