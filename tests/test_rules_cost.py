"""The rules analyser's cost per point (issue 14, Deliver 6): bounded work, counted, not timed.

The crossing test looks only at pairs of pieces that can cross, and must answer exactly
as the test of every pair did (the readings depend on it, rounding included); the work
one point costs (samples measured, measurements made: PenTrack.work and .measures) must
not grow with the stroke drawn so far, nor with the number of loops of a long doodle.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from bench.analysis import corpus_doodles, scribble
from doodles.config import default_config
from doodles.sketch.analyzer import RulesAnalyzer, analyze_stroke
from doodles.sketch.geometry import _candidates, self_intersects

RULES = dataclasses.replace(default_config().sketch, analyser="rules")


def every_pair(xs: np.ndarray, ys: np.ndarray, max_pairs: int = 4_000_000) -> bool:
    """The crossing test as it was: every pair of non-neighbouring pieces (an even
    sample of them beyond max_pairs)."""
    n = len(xs) - 1
    if n < 3:
        return False
    ax, ay, bx, by = xs[:-1], ys[:-1], xs[1:], ys[1:]
    i, j = np.triu_indices(n, k=2)
    if len(i) > max_pairs:
        pick = np.linspace(0, len(i) - 1, max_pairs).astype(np.int64)
        i, j = i[pick], j[pick]

    def orient(px, py, qx, qy, rx, ry):
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    d1 = orient(ax[i], ay[i], bx[i], by[i], ax[j], ay[j])
    d2 = orient(ax[i], ay[i], bx[i], by[i], bx[j], by[j])
    d3 = orient(ax[j], ay[j], bx[j], by[j], ax[i], ay[i])
    d4 = orient(ax[j], ay[j], bx[j], by[j], bx[i], by[i])
    return bool(np.any((d1 * d2 < 0) & (d3 * d4 < 0)))


def polylines(count: int, seed: int = 0):
    """Walks, spirals and curls, whole-pixel scribbles, and points on one line (the
    samples of one input step: their side tests are rounding noise)."""
    rng = np.random.default_rng(seed)
    for k in range(count):
        n = int(rng.integers(4, 260))
        kind = k % 5
        if kind == 0:
            xs, ys = np.cumsum(rng.normal(0, 5, n)), np.cumsum(rng.normal(0, 5, n))
        elif kind == 1:
            th = np.linspace(0, rng.uniform(1, 20), n)
            r = rng.uniform(10, 200)
            xs, ys = r * np.cos(th) + th * rng.uniform(0, 30), r * np.sin(th)
        elif kind == 2:
            xs = np.round(np.cumsum(rng.normal(0, 3, n)))
            ys = np.round(np.cumsum(rng.normal(0, 3, n)))
        elif kind == 3:
            f = np.sort(rng.uniform(0, 1, n))
            xs, ys = 5 + f * rng.uniform(-900, 900), 7 + f * rng.uniform(-500, 500)
        else:                         # back and forth along one line, then off it
            f = np.abs(np.sin(np.linspace(0, rng.uniform(2, 12), n)))
            ax, ay, bx, by = rng.uniform(0, 1000, 4)
            xs, ys = ax + f * (bx - ax), ay + f * (by - ay)
            xs[-n // 5:] += np.linspace(0, 40, len(xs[-n // 5:]))
        yield xs, ys


def test_crossing_test_answers_as_every_pair_did():
    yes = no = 0
    for xs, ys in polylines(300):
        for max_pairs in (4_000_000, 300, 2000):
            want = every_pair(xs, ys, max_pairs)
            assert self_intersects(xs, ys, max_pairs) == want
            yes, no = yes + want, no + (not want)
    assert yes > 150 and no > 150          # both answers were tried, many times


@pytest.mark.slow          # 4-5 s: .ci/run's slow run (the default run stays under 90 s)
def test_pieces_on_one_line_read_as_they_always_were():
    """Points interpolated along one line: the old test of every pair read a crossing in
    some of these (rounding), which boxes alone would not see; it still does."""
    rng = np.random.default_rng(5)
    said_yes = 0
    for _ in range(500):
        f = np.sort(rng.uniform(0, 1, int(rng.integers(70, 260))))
        xs = 5 + f * rng.uniform(-900, 900)
        ys = 7 + f * rng.uniform(-500, 500)
        want = every_pair(xs, ys)
        said_yes += want
        assert self_intersects(xs, ys) == want
    assert said_yes > 0


def test_crossing_test_pairs_grow_linearly_with_a_loop():
    """A long curl (600 points, 180,000 pairs of pieces): only pairs that can cross are
    tested, a few per piece."""
    for n in (150, 600, 2400):
        th = np.linspace(0, 9, n)
        xs, ys = 150 * np.cos(th) + 20 * th, 150 * np.sin(th)
        i, j = _candidates(xs, ys, n * n)
        assert len(i) <= 8 * n, (n, len(i))
        assert bool(np.all(j - i >= 2))
        assert self_intersects(xs, ys) == every_pair(xs, ys)


def test_a_ruler_line_and_a_loop_read_as_they_always_were():
    """A long ruler-straight line (its pieces all on one line: every pair of them is a
    candidate) then a loop: every pair is tested, as before."""
    f = np.linspace(0, 1, 400)
    a = np.linspace(0, 6.5, 40)
    xs = np.concatenate([200 + 3000 * f, 3200 + 80 * np.sin(a)])
    ys = np.concatenate([600 - 400 * f, 200 + 80 * (1 - np.cos(a))])
    assert _candidates(xs, ys, len(xs) ** 2 // 8) is None
    assert self_intersects(xs, ys) == every_pair(xs, ys)
    assert self_intersects(xs, ys, 5000) == every_pair(xs, ys, 5000)


def most_work(points) -> tuple[int, int, list]:
    """The most samples measured, and the most measurements made, in one add(); and the
    gestures read (live)."""
    analyzer = RulesAnalyzer(RULES)
    track = analyzer.track
    most_samples = most_measures = 0
    found = []
    for x, y, t in points:
        samples, measures = track.work, track.measures
        found += analyzer.add(x, y, t)
        most_samples = max(most_samples, track.work - samples)
        most_measures = max(most_measures, track.measures - measures)
    return most_samples, most_measures, found + analyzer.finish()


def loops(count: int, sign: int) -> list[list[float]]:
    """count loops in one doodle: sign 1 a down-loop's (curls under), -1 an up-loop's."""
    th = np.linspace(0, 2 * math.pi * count, 90 * count)
    x = 300 + 25 * th - sign * 60 * np.sin(th)
    y = 500 - 60 * (1 - np.cos(th))
    return [[float(a), float(b), k / 120] for k, (a, b) in enumerate(zip(x, y))]


def there_and_back(rounds: int, doodles: int = 12) -> list[list[float]]:
    """Corpus doodles (every 20th) drawn rightwards, each then mirrored back to where it
    began, `rounds` times over: one stroke whose doodles repeat in place."""
    chosen = corpus_doodles()[::20][:doodles]
    out: list[list[float]] = []
    x0, t = 1000.0, 0.0
    for _ in range(rounds):
        for doodle in chosen:
            for heading, start in ((1.0, x0), (-1.0, x0 + doodle[-1][0])):
                for dx, y, dt in doodle:
                    out.append([start + heading * dx, y, t + dt])
                t = out[-1][2] + 0.05
    return out


def test_work_per_point_does_not_grow_with_the_stroke():
    few_samples, few_measures, few = most_work(there_and_back(2))
    many_samples, many_measures, many = most_work(there_and_back(6))
    assert len(many) >= 3 * len(few) - 6 and len(few) >= 40
    # the longer stroke is the same doodles again: its worst point costs no more (the
    # pen's clock reads later, so a speed test may round otherwise: a few samples)
    assert many_samples <= 1.05 * few_samples and many_measures <= few_measures + 3
    assert many_measures <= 40 and many_samples <= 3000


@pytest.mark.parametrize("sign, kind", [(1, "down-loop"), (-1, "up-loop")])
def test_work_per_point_does_not_grow_with_the_loops(sign, kind):
    """A doodle of many loops keeps every token pending until it ends; the grammar
    asks about each of them again with each new token, and remembers the answers."""
    few = most_work(loops(8, sign))
    many = most_work(loops(40, sign))
    assert [(g.kind, g.loops) for g in many[2]][:1] == [(kind, 40 if sign < 0 else 39)]
    assert many[:2] == few[:2]
    assert many[1] <= 10


def test_scribble_reads_the_same_live_and_in_one_go():
    """The remembered answers change nothing: a scribble read point by point gives the
    batch reading."""
    points = scribble(2500)
    *_, live = most_work(points)
    batch = analyze_stroke(points, RULES).gestures
    assert [(g.kind, g.direction, g.loops, g.start, g.end) for g in live] == \
        [(g.kind, g.direction, g.loops, g.start, g.end) for g in batch]
    assert len(live) > 100
