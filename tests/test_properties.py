"""Properties that hold for every stroke (hypothesis): no failure on any input, mirror
symmetry, and incremental analysis equal to batch analysis."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapes import arc_path, fed, loop_path, mirror, polyline_path, stroke

from doodles.config import default_config
from doodles.pipeline import analyze
from doodles.sketch.analyzer import Analyzer, analyze_stroke
from doodles.sketch.types import GESTURE_KINDS, TOKEN_KINDS
from doodles.world.scene import flat_scene

coord = st.floats(min_value=-5000, max_value=5000, allow_nan=False, allow_infinity=False)
clock = st.floats(min_value=-10, max_value=1000, allow_nan=False, allow_infinity=False)
raw_points = st.lists(st.tuples(coord, coord, clock), max_size=300)


def _walk(draw_steps: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """A random-walk scribble: a child's pen wandering, in whole pixels."""
    x, y = 640.0, 500.0
    out = [(x, y)]
    for dx, dy in draw_steps:
        x, y = x + dx, y + dy
        out.append((round(x), round(y)))
    return out


scribbles = st.lists(st.tuples(st.floats(-25, 25), st.floats(-25, 25)), min_size=0, max_size=200)


def _check_valid(points) -> None:
    found = analyze_stroke(points)
    n = len(points)
    assert set(found.token_string) <= set(TOKEN_KINDS)
    for g in found.gestures:
        assert g.kind in GESTURE_KINDS and g.direction in ("left", "right")
        assert 0 <= g.start <= g.end < max(n, 1)
        assert g.loops >= (1 if g.kind.endswith("loop") else 0)
    ends = [(g.start, g.end) for g in found.gestures]
    assert ends == sorted(ends)


@pytest.mark.slow          # 8-15 s: with the long checks (-m slow)
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(raw_points)
def test_any_points_give_a_valid_result(points):
    _check_valid([list(p) for p in points])
    analyze([[list(p) for p in points]], flat_scene())


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
@settings(max_examples=150, deadline=None)
@given(scribbles, st.floats(0.002, 0.05))
def test_any_scribble_gives_a_valid_result(steps, dt):
    pts = [[x, y, i * dt] for i, (x, y) in enumerate(_walk(steps))]
    _check_valid(pts)
    analyze([pts], flat_scene())


_incremental = fed


@pytest.mark.slow          # 5-8 s: with the long checks (-m slow)
@settings(max_examples=150, deadline=None)
@given(scribbles, st.floats(0.002, 0.05))
def test_incremental_equals_batch_on_scribbles(steps, dt):
    pts = [[x, y, i * dt] for i, (x, y) in enumerate(_walk(steps))]
    analyzer, seen = _incremental(pts)
    batch = analyze_stroke(pts)
    assert tuple(seen) == batch.gestures
    assert tuple(analyzer.tokens) == batch.tokens


# a random chain of clean doodles: the shapes every gesture comes in
@st.composite
def doodle_chains(draw):
    x = 300.0
    paths = []
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["arc", "jump", "hat", "spike", "line", "uploop", "downloop"]))
        w = draw(st.floats(60, 110))
        if kind == "arc":
            paths.append(arc_path(x, w, draw(st.floats(25, 50)), apex=draw(st.floats(0.4, 0.6))))
        elif kind == "jump":
            w = draw(st.floats(170, 300))
            paths.append(arc_path(x, w, draw(st.floats(100, 200))))
        elif kind == "hat":
            h = draw(st.floats(40, 120))
            paths.append(polyline_path([(x, 620), (x, 620 - h), (x + w, 620 - h), (x + w, 620)]))
        elif kind == "spike":
            h = draw(st.floats(40, 150))
            paths.append(polyline_path([(x, 620), (x + w / 2, 620 - h), (x + w, 620)]))
        elif kind == "line":
            paths.append(polyline_path([(x, 620), (x + w, 620)]))
        else:
            loops = draw(st.integers(1, 3))
            paths.append(loop_path(x, loops, draw(st.floats(30, 50)), 60, down=kind == "downloop"))
        x = paths[-1][-1][0]
    return stroke(*paths, speed_px_s=draw(st.floats(200, 900)),
                  hz=draw(st.sampled_from([60, 120, 200])))


SWAP = {"front-flip": "back-flip", "back-flip": "front-flip"}
OTHER = {"left": "right", "right": "left"}


@pytest.mark.slow          # 5-8 s: with the long checks (-m slow)
@settings(max_examples=60, deadline=None)
@given(doodle_chains())
def test_mirroring_mirrors_every_direction_and_swaps_flips(points):
    scene = flat_scene()
    plain = analyze([points], scene)
    flipped = analyze([mirror(points)], scene)
    assert [(g.kind, OTHER[g.direction], g.loops) for g in plain.gestures] == \
        [(g.kind, g.direction, g.loops) for g in flipped.gestures]
    assert [(SWAP.get(m.kind, m.kind), m.loops) for m in plain.motions] == \
        [(m.kind, m.loops) for m in flipped.motions]


@settings(max_examples=60, deadline=None)
@given(doodle_chains())
def test_incremental_equals_batch_on_doodles(points):
    _, seen = _incremental(points)
    assert tuple(seen) == analyze_stroke(points).gestures


def test_odd_but_valid_strokes_are_not_errors():
    still = [[500, 600, i * 0.01] for i in range(500)]
    backwards = [[500 + i, 600, 10 - i * 0.01] for i in range(100)]
    same_time = [[500 + 3 * i, 600 - 40 * math.sin(i / 10), 1.0] for i in range(100)]
    far = [[1e6 + i, -1e6, i * 0.01] for i in range(50)]
    for pts in ([], [[1, 2, 0]], still, backwards, same_time, far):
        _check_valid(pts)


def test_a_walk_step_is_reported_before_the_pen_is_lifted():
    pts = stroke(arc_path(200, 90, 40), arc_path(290, 90, 40), arc_path(380, 90, 40),
                 polyline_path([(470, 620), (520, 620)]))
    analyzer = Analyzer()
    early = []
    for x, y, t in pts:
        early += analyzer.add(x, y, t)
    assert [g.kind for g in early][:2] == ["arc", "arc"]
    assert early[0].end < len(pts) // 2


# steps with what may follow them: the moonwalk's line drawn back, a line forwards, a
# stiff step, a little hat, a loop (issue 14: a step is handed over early only once the
# next gesture can no longer be that line)
@st.composite
def step_chains(draw):
    x = 300.0
    paths = []
    for _ in range(draw(st.integers(2, 5))):
        kind = draw(st.sampled_from(["arc", "arc", "back", "moon", "line", "spike", "hat",
                                     "uploop"]))
        w = draw(st.floats(50, 100))
        if kind == "moon":          # a moonwalk: step, drag back, step
            back = draw(st.floats(30, 120))
            paths += [arc_path(x, w, 30), polyline_path([(x + w, 620), (x + w - back, 620)]),
                      arc_path(x + w - back, w, 30)]
        elif kind == "arc":
            paths.append(arc_path(x, w, draw(st.floats(20, 45)), apex=draw(st.floats(0.3, 0.7))))
        elif kind == "back":
            paths.append(polyline_path([(x, 620), (x - 1.5 * w, 620)]))
        elif kind == "line":
            paths.append(polyline_path([(x, 620), (x + w, 620)]))
        elif kind == "spike":
            h = draw(st.floats(20, 60))
            paths.append(polyline_path([(x, 620), (x + w / 2, 620 - h), (x + w, 620)]))
        elif kind == "hat":
            h = draw(st.floats(20, 60))
            paths.append(polyline_path([(x, 620), (x, 620 - h), (x + w / 2, 620 - h),
                                        (x + w / 2, 620)]))
        else:
            paths.append(loop_path(x, 1, draw(st.floats(20, 40)), 40, down=False))
        x = paths[-1][-1][0]
    return stroke(*paths, speed_px_s=draw(st.floats(200, 900)),
                  hz=draw(st.sampled_from([60, 120, 200])))


@settings(max_examples=25, deadline=None)
@given(step_chains(), st.booleans())
def test_motions_handed_over_live_equal_batch_on_step_chains(points, flip):
    from doodles.pipeline import commit_times

    points = mirror(points) if flip else points
    scene = flat_scene()
    config = default_config()
    timed = commit_times([points], scene, config)
    assert [m for m, _ in timed] == list(analyze([points], scene, config).motions)
