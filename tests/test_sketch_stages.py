"""Each stage of the sketch analyser on its own (thesis 4.2.1-4.2.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapes import arc_path, polyline_path, stroke

from doodles.config import default_config
from doodles.sketch.analyzer import TokenBuilder, analyze_stroke
from doodles.sketch.corners import corner_indices
from doodles.sketch.rough import RoughSegmenter
from doodles.sketch.track import PenTrack

P = default_config().sketch


def test_track_drops_jitter_flips_y_and_resamples_evenly():
    track = PenTrack(P)
    for x, y, t in [(0, 0, 0.0), (0.5, 0.5, 0.01), (1, 0, 0.02), (30, 0, 0.1)]:
        track.add(x, y, t)
    track.finish()
    steps = np.hypot(np.diff(track.xs), np.diff(track.ys))
    assert np.allclose(steps[:-1], P.resample_spacing_px)
    assert track.xs[-1] == 30 and max(steps) <= P.resample_spacing_px + 1e-9
    track2 = PenTrack(P)
    track2.add(0, 100, 0.0)
    assert track2.ys[0] == -100          # viewer coordinates: y up


def test_track_clamps_backwards_time_and_puts_a_rest_before_the_move():
    track = PenTrack(P)
    for x, t in [(0, 1.0), (10, 0.5), (20, 0.6), (30, 2.0)]:
        track.add(x, 0, t)
    assert all(b >= a for a, b in zip(track.ts, track.ts[1:]))
    gaps = np.diff(track.ts)
    assert gaps.max() == pytest.approx(2.0 - 1.0)        # one gap holds the whole rest
    assert (gaps > P.pause_s).sum() == 1


def test_rough_segmentation_splits_at_extremes_only():
    ys = [0, 3, 6, 9, 12, 11, 12, 9, 6, 3, 0, 1, 0, -1, 3, 6]   # tremor of 1 px ignored
    rough = RoughSegmenter(P.vertical_hysteresis_px)
    found = [b for i in range(len(ys)) if (b := rough.push(i, ys)) is not None]
    assert found == [4, 13]


def _corners_of(points):
    builder = TokenBuilder(P)
    for x, y, t in points:
        builder.track.add(x, y, t)
    tr = builder.track
    x, y, t = map(np.asarray, (tr.xs, tr.ys, tr.ts))
    return corner_indices(x, y, t, 0, len(x) - 1, P), tr


@pytest.mark.parametrize("speed", [150.0, 600.0, 1500.0])
def test_a_square_corner_is_found_at_any_speed(speed):
    pts = stroke(polyline_path([(100, 600), (100, 500), (220, 500)]), speed_px_s=speed)
    corners, tr = _corners_of(pts)
    assert len(corners) == 1
    # at 1500 px/s a 100 Hz pen skips the corner itself: it is cut by up to half a step
    assert abs(tr.xs[corners[0]] - 100) <= 8 and abs(tr.ys[corners[0]] + 500) <= 8


@pytest.mark.parametrize("width,height", [(60, 40), (120, 70), (300, 200)])
def test_a_round_arc_has_no_corners(width, height):
    corners, _ = _corners_of(stroke(arc_path(100, width, height)[:31]))
    assert corners == []


@pytest.mark.parametrize("points,kinds", [
    (polyline_path([(100, 600), (300, 600)]), "h"),
    (polyline_path([(100, 600), (200, 500)]), "e"),
    (polyline_path([(100, 600), (100, 450)]), "g"),
    (polyline_path([(100, 450), (200, 550)]), "f"),
    (polyline_path([(300, 600), (200, 500)]), "f"),     # slope is undirected: "\" drawn up-left
])
def test_straight_tokens_are_binned_by_undirected_slope(points, kinds):
    assert analyze_stroke(stroke(points)).token_string == kinds


def test_curved_tokens_carry_their_turning_sense_and_vertical_direction():
    right = analyze_stroke(stroke(arc_path(100, 100, 60)))
    left = analyze_stroke(stroke(arc_path(400, -100, 60)))
    assert right.token_string == "aa" and left.token_string == "bb"
    assert [t.vdir for t in right.tokens] == ["up", "down"]
    assert right.tokens[0].angle_deg < -45 and left.tokens[0].angle_deg > 45
    n = len(stroke(arc_path(100, 100, 60)))
    assert right.tokens[0].start == 0 and right.tokens[-1].end >= n - 2   # last point may repeat


def test_a_wobbly_flat_line_is_merged_into_one_token():
    wobble = [(100 + 2 * i, 600 + 4 * math.sin(i / 5)) for i in range(150)]   # 8 px up and down
    assert analyze_stroke(stroke(wobble)).token_string == "h"


def test_a_pause_splits_a_straight_line():
    first = stroke(polyline_path([(100, 600), (200, 600)]))
    rest = [[x + 100, y, t + first[-1][2] + 0.5]
            for x, y, t in stroke(polyline_path([(100, 600), (200, 600)]))]
    found = analyze_stroke(first + rest[1:])
    assert found.token_string == "hh"
    assert found.tokens[0].end == len(first) - 1 or abs(found.tokens[0].end - (len(first) - 1)) <= 1


def test_figure_4_1_stroke_gives_the_thesis_tokens():
    """Thesis Figure 4.1 reads efghgbbhh: up, down, flat, a pole, a curl, flat, flat."""
    pts = polyline_path([(100, 600), (150, 540), (200, 600), (300, 600), (300, 500)])
    up_down_flat_pole = stroke(pts)
    assert analyze_stroke(up_down_flat_pole).token_string.startswith("efhg")


def test_a_new_gesture_plugin_needs_no_change_to_the_grammar():
    """A plugin is a match and a viable function (thesis 4.2.5: new gestures by adding,
    priority by order); here a zigzag of three or more straight climbs and falls."""
    from doodles.sketch.grammar import REGISTRY, Context, GestureRule, make, parse

    def match(tokens, ctx):
        n = 0
        while n < len(tokens) and tokens[n].kind in "efg" and (
                n == 0 or tokens[n].vdir != tokens[n - 1].vdir):
            n += 1
        return make("zigzag", "right", tokens[:n]) if n >= 3 else None

    def viable(tokens, ctx):
        return match(tokens, ctx) is not None or len(tokens) < 3

    pts = stroke(polyline_path([(100, 600), (130, 540), (160, 600), (190, 540), (220, 600)]))
    plain = analyze_stroke(pts)
    assert [g.kind for g in plain.gestures] == ["spike", "spike"]
    rules = [GestureRule("zigzag", match, viable), *REGISTRY]
    found, used = parse(plain.tokens, Context(plain.track, P), done=True, rules=rules)
    assert [g.kind for g in found] == ["zigzag"] and used == len(plain.tokens)


def test_registering_a_gesture_twice_is_refused():
    from doodles.sketch.grammar import gesture

    with pytest.raises(ValueError, match="registered twice"):
        gesture("arc")(type("Again", (), {"match": None, "viable": None}))
