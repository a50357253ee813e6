"""Dump what the parse analyser reads on every doodle of every corpus, to diff two versions.

    python bench/parse_readings.py OUT.jsonl [--sets tuning,stress,...] [--every K]
    python bench/parse_readings.py --diff OLD.jsonl NEW.jsonl

A change meant only to make the parse analyser cheaper (issue 14, Deliver 6) must not
change a single reading. Per doodle (tests/corpus tuning, stress and heldout; the outside
generators' tools/*/out; the real finger strokes of tests/data/touch-gestures.json) this
writes one JSON line with:

- "batch": pipeline.analyze(..., live=True).to_json(): the gestures (kind, direction,
  loops, first and last point) and the motions, each with its committed_at (the live
  StrokeReader's hand-over time);
- "live": per stroke, each gesture the incremental analyser returned with the index of
  the point whose add() returned it (len(stroke) for pen-up): what the live reading is
  made of (for the parse analyser the StrokeReader reads nothing else of it);
- "exact": per stroke, the exact best parse (margin None: nothing committed early).

Run it on two versions of the code (PYTHONPATH at each) and --diff the files: it prints
every doodle that reads otherwise and exits 1 if any does. A change that moves only when
gestures are handed over (the point of the live reading, a motion's committed_at) is a
difference too; the summary tells those apart: "timing only" doodles read the same
gestures and motions at other moments, with how far the hand-over moved (points and
seconds of pen time, later +), and "read otherwise" are those whose readings differ.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

SETS = ("tuning", "stress", "heldout", "othergen", "thirdgen", "fourthgen", "touch")


def doodles_of(name: str):
    """(doodle name, strokes) of one set, sorted by name."""
    if name == "touch":
        data = json.loads((ROOT / "tests" / "data" / "touch-gestures.json").read_text())
        for k, sample in enumerate(data["samples"]):
            yield f"{sample['subject']}/{k}", [sample["points"]]
        return
    outside = {"othergen", "thirdgen", "fourthgen"}
    folder = ROOT / "tools" / name / "out" if name in outside else ROOT / "tests" / "corpus" / name
    if not folder.is_dir():
        return
    for path in sorted(folder.glob("*.json")):
        if path.name == "labels.json":
            continue
        yield path.name, json.loads(path.read_text())["strokes"]


def readings(strokes, scene, config, model) -> dict:
    from doodles.pipeline import analyze
    from doodles.sketch.analyzer import ParsedStroke
    from doodles.sketch.clock import session_strokes
    from doodles.sketch.span_parse import parse_stroke

    out: dict = {"batch": analyze(strokes, scene, config, live=True).to_json()}
    live, exact = [], []
    sketch = config.sketch
    for stroke in session_strokes(strokes, sketch):
        an = ParsedStroke(sketch, model, sketch.parse_commit_margin)
        seen = []
        for k, (x, y, t) in enumerate(stroke):
            seen += [[k, g.to_json()] for g in an.add(float(x), float(y), float(t))]
        seen += [[len(stroke), g.to_json()] for g in an.finish()]
        live.append(seen)
        exact.append([g.to_json() for g in parse_stroke(stroke, sketch, model, None)])
    out["live"], out["exact"] = live, exact
    return out


def dump(path: Path, sets: list[str], every: int) -> None:
    from doodles.config import default_config
    from doodles.sketch.model import MODEL_PATH, load_model
    from doodles.world.scene import flat_scene

    config = default_config()
    config = dataclasses.replace(config, sketch=dataclasses.replace(config.sketch,
                                                                    analyser="parse"))
    model, scene = load_model(MODEL_PATH), flat_scene()
    with path.open("w") as fh:
        for name in sets:
            start, count = time.perf_counter(), 0
            for k, (doodle, strokes) in enumerate(doodles_of(name)):
                if k % every:
                    continue
                try:
                    row = readings(strokes, scene, config, model)
                except Exception as exc:          # an exception is a reading too
                    row = {"error": f"{type(exc).__name__}: {exc}"}
                fh.write(json.dumps({"set": name, "doodle": doodle, **row}) + "\n")
                count += 1
            print(f"{name}: {count} doodles, {time.perf_counter() - start:.1f} s", flush=True)


def _untimed(row: dict) -> dict:
    """The row without when anything was handed over (the live point, committed_at)."""
    out = json.loads(json.dumps(row))
    for motion in out.get("batch", {}).get("motions", []):
        motion.pop("committed_at", None)
    out["live"] = [[g for _, g in stroke] for stroke in out.get("live", [])]
    return out


def _shifts(a: dict, b: dict) -> tuple[list[int], list[float]]:
    """How far each hand-over moved from a to b: live points, and motions' committed_at."""
    points = [kb - ka for sa, sb in zip(a.get("live", []), b.get("live", []), strict=False)
              for (ka, _), (kb, _) in zip(sa, sb, strict=False)]
    ma, mb = a.get("batch", {}).get("motions", []), b.get("batch", {}).get("motions", [])
    seconds = [y["committed_at"] - x["committed_at"] for x, y in zip(ma, mb, strict=False)
               if x.get("committed_at") is not None and y.get("committed_at") is not None]
    return points, seconds


def diff(old: Path, new: Path) -> int:
    def rows(path: Path) -> dict:
        out = {}
        for line in path.read_text().splitlines():
            row = json.loads(line)
            out[(row.pop("set"), row.pop("doodle"))] = row
        return out
    a, b = rows(old), rows(new)
    both = sorted(set(a) & set(b))          # (a dump of every K-th doodle: those)
    bad = timing = 0
    points: list[int] = []
    seconds: list[float] = []
    for key in both:
        if a[key] == b[key]:
            continue
        if _untimed(a[key]) == _untimed(b[key]):
            timing += 1
            shift = _shifts(a[key], b[key])     # (the same readings: pairs in order)
            points += shift[0]
            seconds += shift[1]
            continue
        bad += 1
        if bad <= 20:
            print(f"DIFFERS {key[0]} {key[1]}:\n  old {a[key]}\n  new {b[key]}")
    per_set: dict = {}
    for key in both:
        per_set[key[0]] = per_set.get(key[0], 0) + 1
    print(f"{len(a)} doodles old, {len(b)} new, {len(both)} in both "
          f"({', '.join(f'{k} {v}' for k, v in per_set.items())}): {bad} read otherwise, "
          f"{timing} timing only")
    if points:
        moved = sorted(points)
        print(f"timing-only doodles' live hand-overs: {len(moved)}, moved "
              f"{sum(1 for p in moved if p)}; points later median {moved[len(moved) // 2]}, "
              f"earliest {moved[0]}, latest {moved[-1]}")
    if seconds:
        moved_s = sorted(seconds)
        print(f"motions: {len(moved_s)}, committed_at moved {sum(1 for s in moved_s if s)}; "
              f"s later median {moved_s[len(moved_s) // 2]:+.3f}, mean "
              f"{sum(moved_s) / len(moved_s):+.3f}, earliest {moved_s[0]:+.3f}, "
              f"latest {moved_s[-1]:+.3f}")
    return 1 if bad or timing else 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=Path)
    parser.add_argument("--sets", default=",".join(SETS))
    parser.add_argument("--every", type=int, default=1, help="only every K-th doodle")
    parser.add_argument("--diff", nargs=2, type=Path, metavar=("OLD", "NEW"))
    args = parser.parse_args(argv)
    if args.diff:
        return diff(*args.diff)
    if args.out is None:
        parser.error("give OUT.jsonl or --diff OLD NEW")
    dump(args.out, args.sets.split(","), args.every)
    return 0


if __name__ == "__main__":
    sys.exit(main())
