"""How long after the pen finishes a doodle its motion reaches the character (issue 14).

    python bench/latency.py [--analyser rules|parse] [--sets tuning,heldout,...]

Each doodle of the sets is read live, point by point, as the app reads it
(doodles.pipeline.commit_times). For each motion, the delay is the pen time at which it was
handed over minus the pen time at which its doodle ended (the motion's end_time: both on
the session's one clock). Prints the median, 95th percentile and worst delay per set and
over all, and the share of motions only handed over at pen-up. Each delay is split in two:
the analyser's (until it handed over the doodle's last gesture) and the motion parser's
(the rest: waiting for a longer pattern, e.g. a step for a moonwalk's line); "over 0.6 s"
counts the motions later than issue 14's p95 bar and says whose wait made them late.
It counts the doodles whose motions, handed over live, differ from the batch reading of
the whole session (pipeline.analyze): that must stay 0, and each one is named. For the
parse analyser it also prints how many doodles the live reading (committing early) reads
otherwise than the exact best parse of the whole stroke would (the price of committing
early).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.recognition import CORPUS, OUTSIDE, with_analyser  # noqa: E402

DEFAULT_SETS = ("tuning", "heldout", *OUTSIDE)


def delays(split: str, analyser: str | None
           ) -> tuple[list[tuple[float, float]], int, int, int, list[str]]:
    """(delay, the analyser's part of it) per motion (s), how many at pen-up, doodles,
    doodles the live parse reads otherwise than the exact parse, and the doodles whose
    live motions are not the batch ones."""
    from doodles.pipeline import analyze, commit_times
    from doodles.sketch.clock import session_strokes
    from doodles.sketch.model import MODEL_PATH, load_model
    from doodles.sketch.span_parse import parse_stroke
    from doodles.world.scene import flat_scene

    scene, config = flat_scene(), with_analyser(analyser)
    folder = OUTSIDE.get(split, CORPUS / split)
    labels = json.loads((folder / "labels.json").read_text())
    out: list[tuple[float, float]] = []
    at_pen_up = doodles = differ = 0
    not_batch: list[str] = []
    for name in sorted(labels):
        if labels[name].get("unlabelled"):
            continue
        strokes = json.loads((folder / name).read_text())["strokes"]
        handed: dict[tuple[int, int, int], float] = {}
        timed = commit_times(strokes, scene, config, handed)
        pen_up = max((p[2] for p in strokes[-1]), default=0.0) if strokes else 0.0
        for motion, t in timed:
            last = motion.gestures[-1]
            mine = handed.get((last.stroke, last.start, last.end), t)
            out.append((max(0.0, t - motion.end_time), max(0.0, min(t, mine) - motion.end_time)))
            at_pen_up += t >= pen_up
        doodles += 1
        if [m for m, _ in timed] != list(analyze(strokes, scene, config).motions):
            not_batch.append(name)
        if config.sketch.analyser == "parse":
            model = load_model(MODEL_PATH)
            for stroke in session_strokes(strokes, config.sketch):
                live = parse_stroke(stroke, config.sketch, model, config.sketch.parse_commit_margin)
                exact = parse_stroke(stroke, config.sketch, model, None)
                if [(g.kind, g.direction, g.loops) for g in live] != \
                        [(g.kind, g.direction, g.loops) for g in exact]:
                    differ += 1
                    break
    return out, at_pen_up, doodles, differ, not_batch


BAR_S = 0.6     # issue 14: p95 at most 0.6 s


def line(name: str, values: list[tuple[float, float]], at_pen_up: int, extra: str = "") -> str:
    if not values:
        return f"{name:12s} no motions"
    v = np.asarray([d for d, _ in values])
    own = np.asarray([a for _, a in values])
    late = v > BAR_S
    return (f"{name:12s} {len(v):5d} motions  median {np.median(v):.3f} s  "
            f"p95 {np.percentile(v, 95):.3f} s  worst {v.max():.3f} s  "
            f"at pen-up {100 * at_pen_up / len(v):4.1f} %{extra}\n"
            f"{'':12s} analyser's part: median {np.median(own):.3f} s  "
            f"p95 {np.percentile(own, 95):.3f} s; over {BAR_S} s: {int(late.sum())} "
            f"({int((late & (own > BAR_S)).sum())} the analyser's, "
            f"{int((late & (own <= BAR_S)).sum())} the motion parser's)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--analyser", choices=["rules", "parse"], default=None)
    ap.add_argument("--sets", default=",".join(DEFAULT_SETS))
    args = ap.parse_args(argv)
    name = args.analyser or with_analyser(None).sketch.analyser
    print(f"analyser: {name}")
    every: list[tuple[float, float]] = []
    every_up = every_n = every_differ = every_not_batch = 0
    for split in args.sets.split(","):
        values, up, n, differ, not_batch = delays(split, args.analyser)
        extra = f"  live != exact: {differ} of {n} doodles" if name == "parse" else ""
        print(line(split, values, up, f"  live != batch: {len(not_batch)}" + extra), flush=True)
        for doodle in not_batch:
            print(f"  live != batch: {split}/{doodle}")
        every_not_batch += len(not_batch)
        every += values
        every_up += up
        every_n += n
        every_differ += differ
    extra = f"  live != exact: {every_differ} of {every_n} doodles" if name == "parse" else ""
    print(line("all", every, every_up, f"  live != batch: {every_not_batch}" + extra))
    return 0


if __name__ == "__main__":
    sys.exit(main())
