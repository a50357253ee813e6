"""How much the sketch analyser costs per point, and how that grows with the stroke.

    python bench/analysis.py [--repeat N] [--analyser rules|parse]

Feeds a long stroke made of the human-like corpus doodles, chained end to end (walks,
jumps, loops, hats, spikes, lines; turning round, mirrored, before the pen would leave
the drawing range), point by point into the incremental Analyzer, for
10,000 and 100,000 points; prints microseconds per point, and the ratio of the two
(1.0 means the cost per point does not grow: linear time), and the worst single point
(the longest one add() call took, each point timed as the best of its runs: this machine
is shared, and a point another program interrupted once says nothing of the analyser),
and for the parse analyser the most span measurements one point made (its unit of work,
bounded by span_parse.ParseAnalyzer.WORK_PER_POINT plus one event's). A scribble (a
random walk in whole pixels, the kind of stroke that used to cost the rules 70-110 ms
for one point) is timed the same way. A figure, not a test: this machine is shared and
noisy, so it is printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import dataclasses  # noqa: E402

import numpy as np  # noqa: E402

from doodles.config import default_config  # noqa: E402
from doodles.sketch.analyzer import Analyzer  # noqa: E402

BAND_PX = (200.0, 15_000.0)   # the pen stays within the drawing range (sketch/clock.py)


def corpus_doodles() -> list[list[list[float]]]:
    """The tuning-corpus doodles, each as points relative to its own first point."""
    folder = ROOT / "tests" / "corpus" / "tuning"
    doodles = []
    for path in sorted(folder.glob("*.json")):
        if path.name == "labels.json":
            continue
        points = json.loads(path.read_text())["strokes"][0]
        if points:
            x0, y0, t0 = points[0]
            doodles.append([[x - x0, y, t - t0] for x, y, t in points])
    return doodles


def stroke_of(n: int, doodles: list[list[list[float]]]) -> list[list[float]]:
    """n points: the doodles drawn one after another as one stroke, over and over. The
    pen turns round (the next doodles drawn mirrored, leftwards) before it would leave
    BAND_PX, so the stroke stays a drawing however long it is (a point beyond the
    drawing range is ignored by the analyser, which would make the figure meaningless)."""
    out: list[list[float]] = []
    x, t, heading = BAND_PX[0], 0.0, 1.0
    while len(out) < n:
        for doodle in doodles:
            width = max(abs(p[0]) for p in doodle)
            if not BAND_PX[0] <= x + heading * width <= BAND_PX[1]:
                heading = -heading          # turn round: the next doodles go the other way
            for dx, y, dt in doodle:
                out.append([x + heading * dx, y, t + dt])
                if len(out) == n:
                    return out
            x, t = out[-1][0], out[-1][2] + 0.05
    return out


def scribble(n: int, seed: int = 14) -> list[list[float]]:
    """A child's pen wandering: a random walk of whole pixels at 120 Hz, kept on screen."""
    rng = np.random.default_rng(seed)
    x, y = 640.0, 400.0
    out = []
    for k in range(n):
        x = min(1200.0, max(80.0, x + rng.normal(0, 9)))
        y = min(680.0, max(80.0, y + rng.normal(0, 9)))
        out.append([round(x), round(y), k / 120])
    return out


def time_per_point(points: list[list[float]], repeat: int, sketch) -> tuple[float, float, int, int]:
    """Best-of-repeat microseconds per point; the worst single point (ms), each point
    timed as the best of its repeat runs (a point another program's work interrupted
    once is not the analyser's worst; one that is slow every time is); gestures; the most
    span measurements one point made (the parse analyser's unit of work, a count that no
    other program can disturb; 0 for the rules)."""
    best = float("inf")
    found = 0
    clock = time.perf_counter
    each = np.full(len(points) + 1, np.inf)
    most_work = 0
    for _ in range(repeat):
        analyzer = Analyzer(sketch)
        parser = getattr(analyzer, "parser", None)
        start = clock()
        times = np.empty(len(points) + 1)
        for k, (x, y, t) in enumerate(points):
            before = clock()
            work = parser.work if parser is not None else 0
            found += len(analyzer.add(x, y, t))
            times[k] = clock() - before
            if parser is not None:
                most_work = max(most_work, parser.work - work)
        before = clock()
        found += len(analyzer.finish())
        times[-1] = clock() - before
        best = min(best, clock() - start)
        each = np.minimum(each, times)
    return best / len(points) * 1e6, float(each.max()) * 1e3, found // repeat, most_work


def work_text(work: int) -> str:
    return f", most span measurements in one point {work}" if work else ""


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="best of N runs")
    parser.add_argument("--analyser", choices=["rules", "parse"], default=None)
    args = parser.parse_args(argv)
    sketch = default_config().sketch
    if args.analyser:
        sketch = dataclasses.replace(sketch, analyser=args.analyser)
    print(f"analyser: {sketch.analyser}")
    source = corpus_doodles()
    results = {}
    for n in (10_000, 100_000):
        us, worst, gestures, work = time_per_point(stroke_of(n, source),
                                                   args.repeat if n <= 10_000 else 2, sketch)
        results[n] = us
        print(f"{n:>7,} points: {us:6.1f} us per point, worst point {worst:6.2f} ms "
              f"({gestures} gestures{work_text(work)})")
    print(f"growth 10k -> 100k: {results[100_000] / results[10_000]:.2f}x per point "
          f"(1.00 = linear)")
    us, worst, gestures, work = time_per_point(scribble(10_000), args.repeat, sketch)
    print(f"scribble 10,000 points: {us:6.1f} us per point, worst point {worst:6.2f} ms "
          f"({gestures} gestures{work_text(work)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
