"""Recognition benchmark: run the analyser on the synthetic doodle corpus and score it.

    python bench/recognition.py [--split tuning|heldout|both|every] [--show-failures N]
                                [--analyser rules|parse] [--write-wrong DIR]

For each split (tests/corpus/<split>/, labels in labels.json; built by
tests/corpus/build.py) it prints the share of doodles with EVERY gesture right (kind,
direction and loops, as one sequence) and with EVERY motion right (kind and loops), a
per-scenario breakdown and the first N failures (expected vs got). Odd strokes marked
"unlabelled" are only run, to count crashes. A benchmark prints figures; it is not part of
the pass/fail suite (tests/test_recognition.py asserts on the same numbers).

--analyser picks the rules analyser or the parse analyser of issue 14 (default: the one
config.yaml names); "--split every" adds the three outside generators' committed sets
(tools/*/out) and the real finger strokes by participant group (train / test, as
tools/train_analyser.py splits them). Each report ends with a per-class confusion matrix
(gesture kinds, where the doodle got the right number of gestures). --write-wrong writes,
per set, the names of the doodles read wrong (sorted), so a change shows which doodles it
fixed and which it broke: bench/wrong/ holds the committed lists.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tests" / "corpus"
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def gesture_key(g: dict) -> tuple:
    return (g["kind"], g["direction"], int(g.get("loops", 0)))


def motion_key(m: dict) -> tuple:
    return (m["kind"], int(m.get("loops", 0)))


def gesture_text(keys) -> str:
    return " ".join(f"{k}{'>' if d == 'right' else '<'}{f'x{n:d}' if n else ''}"
                    for k, d, n in keys) or "-"


def motion_text(keys) -> str:
    return " ".join(f"{k}{f'x{n:d}' if n else ''}" for k, n in keys) or "-"


@dataclass
class Outcome:
    name: str
    scenario: str
    gestures_ok: bool
    motions_ok: bool
    expected: dict
    got: dict | None
    error: str | None = None


@dataclass
class Report:
    split: str
    outcomes: list = field(default_factory=list)
    odd_errors: list = field(default_factory=list)    # (file, error) for unlabelled strokes
    odd_count: int = 0
    seconds: float = 0.0

    @property
    def labelled(self) -> list:
        return self.outcomes

    def rate(self, attr: str) -> float:
        return sum(getattr(o, attr) for o in self.outcomes) / max(1, len(self.outcomes))

    @property
    def gestures_rate(self) -> float:
        return self.rate("gestures_ok")

    @property
    def motions_rate(self) -> float:
        return self.rate("motions_ok")

    @property
    def failures(self) -> list:
        return [o for o in self.outcomes if not (o.gestures_ok and o.motions_ok)]


def load_strokes(path: Path) -> list:
    return json.loads(path.read_text())["strokes"]


OUTSIDE = {"othergen": ROOT / "tools/othergen/out", "thirdgen": ROOT / "tools/thirdgen/out",
           "fourthgen": ROOT / "tools/fourthgen/out"}


def with_analyser(analyser: str | None):
    """The default config, with sketch.analyser set (None: as config.yaml says)."""
    import dataclasses

    from doodles.config import default_config
    config = default_config()
    if analyser is None:
        return config
    return dataclasses.replace(config, sketch=dataclasses.replace(config.sketch, analyser=analyser))


def evaluate(split: str, corpus: Path = CORPUS, analyser: str | None = None) -> Report:
    """Run the analyser on every doodle of a split (doodles.pipeline.analyze contract)."""
    from doodles.pipeline import analyze
    from doodles.world.scene import flat_scene

    scene = flat_scene()
    config = with_analyser(analyser)
    folder = OUTSIDE.get(split, corpus / split)
    labels = json.loads((folder / "labels.json").read_text())
    report = Report(split)
    start = time.perf_counter()
    for name in sorted(labels):
        truth = labels[name]
        strokes = load_strokes(folder / name)
        if truth.get("unlabelled"):
            report.odd_count += 1
            try:
                analyze(strokes, scene, config).to_json()
            except Exception as exc:               # robustness: odd strokes must not crash
                report.odd_errors.append((name, f"{type(exc).__name__}: {exc}"))
            continue
        want_g = [gesture_key(g) for g in truth["gestures"]]
        want_m = [motion_key(m) for m in truth["motions"]]
        try:
            got = analyze(strokes, scene, config).to_json()
        except Exception as exc:
            report.outcomes.append(Outcome(name, truth.get("scenario", "?"), False, False, truth,
                                           None,
                                           f"{type(exc).__name__}: {exc}"))
            continue
        got_g = [gesture_key(g) for g in got["gestures"]]
        got_m = [motion_key(m) for m in got["motions"]]
        report.outcomes.append(Outcome(name, truth.get("scenario", "?"), got_g == want_g,
                                       got_m == want_m, truth, got))
    report.seconds = time.perf_counter() - start
    return report


def evaluate_touch(group: str, analyser: str | None = None) -> Report:
    """The real finger strokes of one participant group ("train" or "test", split by
    tools/train_analyser.test_participant), scored as gestures (they have no motions)."""
    from doodles.pipeline import analyze
    from doodles.world.scene import flat_scene
    from tools.train_analyser import TOUCH, TOUCH_EXPECTED, test_participant

    scene, config = flat_scene(), with_analyser(analyser)
    report = Report(f"touch-{group}")
    start = time.perf_counter()
    for k, sample in enumerate(json.loads(TOUCH.read_text())["samples"]):
        if test_participant(sample["subject"]) != (group == "test"):
            continue
        want = [{"kind": k_, "direction": d, "loops": n} for k_, d, n in
                TOUCH_EXPECTED[sample["gesture"]]]
        truth = {"gestures": want, "motions": [], "scenario": sample["gesture"]}
        name = f"{sample['subject']}/{k}"
        try:
            got = analyze([sample["points"]], scene, config).to_json()
        except Exception as exc:
            report.outcomes.append(Outcome(name, sample["gesture"], False, False, truth, None,
                                           f"{type(exc).__name__}: {exc}"))
            continue
        ok = [gesture_key(g) for g in got["gestures"]] == [gesture_key(g) for g in want]
        got["motions"] = []
        report.outcomes.append(Outcome(name, sample["gesture"], ok, True, truth, got))
    report.seconds = time.perf_counter() - start
    return report


def confusion(report: Report) -> dict:
    """(wanted kind, read kind) -> count, over doodles read with the right number of gestures."""
    counts: dict = defaultdict(int)
    for o in report.outcomes:
        if o.got is None or len(o.got["gestures"]) != len(o.expected["gestures"]):
            continue
        for w, g in zip(o.expected["gestures"], o.got["gestures"]):
            counts[(w["kind"], g["kind"])] += 1
    return counts


def print_confusion(report: Report, out=sys.stdout) -> None:
    counts = confusion(report)
    kinds = sorted({k for pair in counts for k in pair})
    if not kinds:
        return
    miscounted = sum(1 for o in report.outcomes if o.got is None
                     or len(o.got["gestures"]) != len(o.expected["gestures"]))
    print(f"   confusion (rows wanted, columns read; {miscounted} doodles with a wrong number of "
          f"gestures left out):", file=out)
    print("   " + " " * 10 + "".join(f"{k[:9]:>10s}" for k in kinds), file=out)
    for w in kinds:
        print(f"   {w[:9]:>10s}" + "".join(f"{counts.get((w, g), 0):10d}" for g in kinds), file=out)


def print_report(report: Report, show_failures: int, out=sys.stdout) -> None:
    n = len(report.outcomes)
    print(f"== {report.split}: {n} labelled doodles, {report.seconds:.1f} s", file=out)
    print(f"   gestures all right: {100 * report.gestures_rate:5.1f} %", file=out)
    print(f"   motions all right:  {100 * report.motions_rate:5.1f} %", file=out)
    print(f"   odd strokes run: {report.odd_count}, crashed: {len(report.odd_errors)}", file=out)
    for name, err in report.odd_errors:
        print(f"     CRASH {name}: {err}", file=out)
    by = defaultdict(list)
    for o in report.outcomes:
        by[o.scenario].append(o)
    print(f"   {'scenario':40s} {'n':>3s} {'gest%':>6s} {'mot%':>6s}", file=out)
    for scenario in sorted(by):
        rows = by[scenario]
        g = 100 * sum(o.gestures_ok for o in rows) / len(rows)
        m = 100 * sum(o.motions_ok for o in rows) / len(rows)
        flag = "" if g == 100 and m == 100 else "  <"
        print(f"   {scenario:40s} {len(rows):3d} {g:6.1f} {m:6.1f}{flag}", file=out)
    failures = report.failures
    if failures and show_failures:
        print(f"   failures ({len(failures)}, showing {min(show_failures, len(failures))}):",
              file=out)
    for o in failures[:show_failures]:
        print(f"   - {o.name}  [{o.scenario}] {o.expected.get('hand', '')}", file=out)
        want_g = [gesture_key(g) for g in o.expected["gestures"]]
        want_m = [motion_key(m) for m in o.expected["motions"]]
        if o.error:
            print(f"       ERROR {o.error}", file=out)
            continue
        print(f"       tokens:   {o.got['tokens']}", file=out)
        mark = "  " if o.gestures_ok else "!!"
        print(f"     {mark}gestures: want {gesture_text(want_g)}", file=out)
        print(f"                 got  {gesture_text(gesture_key(g) for g in o.got['gestures'])}",
              file=out)
        mark = "  " if o.motions_ok else "!!"
        print(f"     {mark}motions:  want {motion_text(want_m)}", file=out)
        print(f"                 got  {motion_text(motion_key(m) for m in o.got['motions'])}",
              file=out)


SPLIT_SETS = {"both": ["tuning", "heldout"], "all": ["tuning", "stress", "heldout"],
              "every": ["tuning", "stress", "heldout", *OUTSIDE, "touch-train", "touch-test"]}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Score the analyser on the doodle corpus.")
    parser.add_argument("--split", choices=["tuning", "stress", "heldout", *OUTSIDE,
                                            "touch-train", "touch-test", "both", "all", "every"],
                        default="both")
    parser.add_argument("--show-failures", type=int, default=10, metavar="N")
    parser.add_argument("--analyser", choices=["rules", "parse"], default=None)
    parser.add_argument("--write-wrong", type=Path, default=None, metavar="DIR")
    args = parser.parse_args(argv)
    for split in SPLIT_SETS.get(args.split, [args.split]):
        if split.startswith("touch-"):
            report = evaluate_touch(split.split("-", 1)[1], args.analyser)
        else:
            report = evaluate(split, analyser=args.analyser)
        # the test participants' strokes are never shown one by one (issue 14)
        print_report(report, 0 if split == "touch-test" else args.show_failures)
        print_confusion(report)
        if args.write_wrong is not None:
            from doodles.io.atomic import write_atomic
            name = args.analyser or with_analyser(None).sketch.analyser
            wrong = sorted(o.name for o in report.outcomes if not o.gestures_ok)
            args.write_wrong.mkdir(parents=True, exist_ok=True)
            write_atomic(args.write_wrong / f"{name}-{split}.txt",
                         "".join(w + "\n" for w in wrong))
    return 0


if __name__ == "__main__":
    sys.exit(main())
