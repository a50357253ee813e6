"""How much the sketch analyser costs per point, and how that grows with the stroke.

    python bench/analysis.py [--repeat N] [--analyser rules|parse] [--sizes 1000,10000,100000]
                             [--shapes chain,scribble,glitches] [--scribble-points N]

Feeds a long stroke made of the human-like corpus doodles, chained end to end (walks,
jumps, loops, hats, spikes, lines; turning round, mirrored, before the pen would leave
the drawing range), point by point into the incremental Analyzer, for
10,000 and 100,000 points; prints microseconds per point, and the ratio of the two
(1.0 means the cost per point does not grow: linear time), and the worst single point
(the longest one add() call took, each point timed as the best of its runs: this machine
is shared, and a point another program interrupted once says nothing of the analyser),
and the most work one point made, in the analyser's own units (the parse analyser's span
measurements, bounded by span_parse.ParseAnalyzer.WORK_PER_POINT plus one event's; the
rules analyser's samples measured and measurements made). Each figure is given in wall
time and in CPU time (time.process_time: what the shared cores' other programs took
is not in it). A scribble (a
random walk in whole pixels, the kind of stroke that used to cost the rules 70-110 ms
for one point) is timed the same way, and so are glitches (the chain with a far-off point every 40th
point, a point with no time step every 97th and the clock stepping back every 151st:
what a lost touch or a stalled event queue sends). --sizes and --shapes choose what is
timed (the default: the chain at 10,000 and 100,000 points and the scribble at 10,000).
A figure, not a test: this machine is shared and noisy, so it is printed, never asserted.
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
from dataclasses import dataclass  # noqa: E402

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


def glitches(n: int, doodles: list[list[list[float]]]) -> list[list[float]]:
    """The chain of stroke_of with glitches (glitched)."""
    return glitched(stroke_of(n, doodles))


def glitched(points, seed: int = 21) -> list[list[float]]:
    """The points with what a lost touch or a stray one sends: every 40th point 400-700
    px off (a stray touch), every 97th at the time of the point before (no time step),
    every 151st 0.2 s back in time (a clock stepping back)."""
    rng = np.random.default_rng(seed)
    out: list[list[float]] = []
    for k, (x, y, t) in enumerate(points):
        if k % 40 == 39:
            x, y = x + rng.uniform(400, 700) * rng.choice([-1, 1]), y - rng.uniform(0, 300)
        if k % 97 == 96 and out:
            t = out[-1][2]
        if k % 151 == 150:
            t -= 0.2
        out.append([x, y, t])
    return out


@dataclass
class Timing:
    us: float            # best-of-repeat wall time per point (us)
    cpu_us: float        # ...and CPU time (time.process_time: what another program's
                         # turn on the shared cores does not add)
    worst_ms: float      # the worst single point, each timed as the best of its runs
    worst_cpu_ms: float  # ...in CPU time
    gestures: int
    work: str            # the most work one point made, in the analyser's own units


def time_per_point(points: list[list[float]], repeat: int, sketch) -> Timing:
    """Best-of-repeat microseconds per point, wall and CPU; the worst single point (ms),
    each point timed as the best of its repeat runs (a point another program's work
    interrupted once is not the analyser's worst; one that is slow every time is);
    gestures; the most work one point made (a count no other program can disturb: the
    parse analyser's span measurements, the rules analyser's samples measured and
    measurements made, PenTrack.work and .measures)."""
    best = best_cpu = float("inf")
    found = 0
    wall, cpu = time.perf_counter, time.process_time
    each = np.full(len(points) + 1, np.inf)
    each_cpu = np.full(len(points) + 1, np.inf)
    most_spans = most_samples = most_measures = 0
    for _ in range(repeat):
        analyzer = Analyzer(sketch)
        parser = getattr(analyzer, "parser", None)
        track = analyzer.track
        start, start_cpu = wall(), cpu()
        times = np.empty(len(points) + 1)
        times_cpu = np.empty(len(points) + 1)
        for k, (x, y, t) in enumerate(points):
            spans = parser.work if parser is not None else 0
            samples, measures = getattr(track, "work", 0), getattr(track, "measures", 0)
            before, before_cpu = wall(), cpu()
            found += len(analyzer.add(x, y, t))
            times_cpu[k] = cpu() - before_cpu
            times[k] = wall() - before
            if parser is not None:
                most_spans = max(most_spans, parser.work - spans)
            most_samples = max(most_samples, getattr(track, "work", 0) - samples)
            most_measures = max(most_measures, getattr(track, "measures", 0) - measures)
        before, before_cpu = wall(), cpu()
        found += len(analyzer.finish())
        times_cpu[-1] = cpu() - before_cpu
        times[-1] = wall() - before
        best = min(best, wall() - start)
        best_cpu = min(best_cpu, cpu() - start_cpu)
        each = np.minimum(each, times)
        each_cpu = np.minimum(each_cpu, times_cpu)
    if parser is not None:
        work = f"most span measurements in one point {most_spans}"
    elif most_samples:
        work = (f"most work in one point: {most_samples} samples measured, "
                f"{most_measures} measurements")
    else:
        work = ""
    return Timing(best / len(points) * 1e6, best_cpu / len(points) * 1e6,
                  float(each.max()) * 1e3, float(each_cpu.max()) * 1e3, found // repeat, work)


def timing_text(label: str, timing: Timing) -> str:
    work = f"; {timing.work}" if timing.work else ""
    return (f"{label}: {timing.us:6.1f} us per point (CPU {timing.cpu_us:6.1f}), worst point "
            f"{timing.worst_ms:6.2f} ms (CPU {timing.worst_cpu_ms:5.2f}) "
            f"({timing.gestures} gestures{work})")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="best of N runs")
    parser.add_argument("--analyser", choices=["rules", "parse"], default=None)
    parser.add_argument("--sizes", default="10000,100000",
                        help="chain (and glitches) lengths in points, comma-separated")
    parser.add_argument("--shapes", default="chain,scribble",
                        help="any of chain, scribble, glitches")
    parser.add_argument("--scribble-points", type=int, default=10_000)
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    shapes = args.shapes.split(",")
    sketch = default_config().sketch
    if args.analyser:
        sketch = dataclasses.replace(sketch, analyser=args.analyser)
    print(f"analyser: {sketch.analyser}")
    source = corpus_doodles()
    for shape, make in (("chain", stroke_of), ("glitches", glitches)):
        if shape not in shapes:
            continue
        results = {}
        for n in sizes:
            timing = time_per_point(make(n, source), args.repeat if n <= 10_000 else 2, sketch)
            results[n] = timing
            label = f"{n:>7,} points" if shape == "chain" else f"glitches {n:>7,} points"
            print(timing_text(label, timing))
        if len(sizes) > 1:
            lo, hi = results[sizes[0]], results[sizes[-1]]
            print(f"growth {sizes[0]:,} -> {sizes[-1]:,}: {hi.us / lo.us:.2f}x per point "
                  f"(CPU {hi.cpu_us / lo.cpu_us:.2f}x; 1.00 = linear)")
    if "scribble" in shapes:
        n = args.scribble_points
        print(timing_text(f"scribble {n:,} points", time_per_point(scribble(n), args.repeat,
                                                                    sketch)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
