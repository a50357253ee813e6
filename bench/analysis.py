"""How much the sketch analyser costs per point, and how that grows with the stroke.

    python bench/analysis.py [--repeat N]

Feeds a long stroke made of the human-like corpus doodles, chained end to end (walks,
jumps, loops, hats, spikes, lines), point by point into the incremental Analyzer, for
10,000 and 100,000 points; prints microseconds per point, and the ratio of the two
(1.0 means the cost per point does not grow: linear time). A figure, not a test: this
machine is shared and noisy, so it is printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from doodles.sketch.analyzer import Analyzer  # noqa: E402


def corpus_points() -> list[list[float]]:
    """All tuning-corpus doodles drawn one after another as one long stroke."""
    folder = ROOT / "tests" / "corpus" / "tuning"
    out: list[list[float]] = []
    x_off = t_off = 0.0
    for path in sorted(folder.glob("*.json")):
        if path.name == "labels.json":
            continue
        for x, y, t in json.loads(path.read_text())["strokes"][0]:
            out.append([x + x_off, y, t + t_off])
        if out:                       # the next doodle starts where this one ended
            x_off, t_off = out[-1][0] - 200.0, out[-1][2] + 0.05
    return out


def stroke_of(n: int, source: list[list[float]]) -> list[list[float]]:
    """n points: the source repeated, each copy shifted on so the pen keeps going."""
    out: list[list[float]] = []
    dx = source[-1][0] - source[0][0] + 10.0
    dt = source[-1][2] - source[0][2] + 0.05
    k = 0
    while len(out) < n:
        for x, y, t in source:
            out.append([x + k * dx, y, t + k * dt])
            if len(out) == n:
                break
        k += 1
    return out


def time_per_point(points: list[list[float]], repeat: int) -> tuple[float, int]:
    best = float("inf")
    found = 0
    for _ in range(repeat):
        analyzer = Analyzer()
        start = time.perf_counter()
        for x, y, t in points:
            found += len(analyzer.add(x, y, t))
        found += len(analyzer.finish())
        best = min(best, time.perf_counter() - start)
    return best / len(points) * 1e6, found // repeat


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="best of N runs")
    args = parser.parse_args(argv)
    source = corpus_points()
    results = {}
    for n in (10_000, 100_000):
        us, gestures = time_per_point(stroke_of(n, source), args.repeat if n <= 10_000 else 1)
        results[n] = us
        print(f"{n:>7,} points: {us:6.1f} us per point ({gestures} gestures)")
    print(f"growth 10k -> 100k: {results[100_000] / results[10_000]:.2f}x per point "
          f"(1.00 = linear)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
