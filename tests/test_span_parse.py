"""The parse analyser (issue 14): candidates, scored spans, one best parse, fixed-lag commits.

Every test here runs the parse analyser whatever config.yaml's sketch.analyser says.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from shapes import arc_path, loop_path, mirror, polyline_path, stroke, whole_pixel_scribble

from bench.analysis import glitched
from doodles.config import default_config
from doodles.errors import DataError
from doodles.sketch.analyzer import ParsedStroke, analyze_stroke
from doodles.sketch.model import MODEL_PATH, SpanModel, load_model
from doodles.sketch.span_parse import MAX_SPAN, ParseAnalyzer, parse_stroke
from doodles.sketch.spans import Prefix

P = dataclasses.replace(default_config().sketch, analyser="parse")
MODEL = load_model(MODEL_PATH)
GROUND = 620


def read(points) -> list[tuple[str, str, int]]:
    return [(g.kind, g.direction, g.loops) for g in analyze_stroke(points, P).gestures]


def live(points):
    """Feed points one at a time; (gestures as committed, index of the point each came at)."""
    an = ParsedStroke(P, MODEL, P.parse_commit_margin)
    seen, at = [], []
    for k, (x, y, t) in enumerate(points):
        new = an.add(x, y, t)
        seen += new
        at += [k] * len(new)
    tail = an.finish()
    return seen + tail, at + [len(points)] * len(tail)


def test_prefix_sums_measure_a_circle():
    p = Prefix(0.18)
    th = [2 * math.pi * k / 200 for k in range(201)]
    xs = [50 * math.cos(a) for a in th]
    ys = [50 * math.sin(a) for a in th]
    ts = [k * 0.01 for k in range(201)]
    p.extend(xs[:70], ys[:70], ts[:70])          # in two goes, as the live track grows
    p.extend(xs, ys, ts)
    turn, _ = p.turning(0, 200)
    assert turn / (2 * math.pi) == pytest.approx(1.0, abs=0.03)      # one turn anticlockwise
    assert p.cum_len[200] == pytest.approx(2 * math.pi * 50, rel=1e-3)
    assert 0.5 * p.cum_cross[200] == pytest.approx(math.pi * 2500, rel=1e-2)   # its area


def _stray(xs, ys, u: int, v: int) -> float:
    """Farthest distance of samples u..v from their chord / the chord's length, plainly."""
    dx, dy = xs[v] - xs[u], ys[v] - ys[u]
    c = math.hypot(dx, dy)
    if v - u < 2 or c < 1.0:
        return 0.0
    return float(np.abs((xs[u:v + 1] - xs[u]) * dy - (ys[u:v + 1] - ys[u]) * dx).max()) / c / c


def test_spans_measured_together_read_as_each_measured_alone():
    """The live parse measures all the spans to one candidate at once (spans.spans_to);
    each row must be the very numbers span_features gives that span alone (the model was
    trained on them), whichever other spans share the window."""
    from doodles.sketch.span_parse import CandidateStream
    from doodles.sketch.spans import FEATURE_NAMES, span_features, spans_to
    pts = stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                 polyline_path([(400, GROUND), (470, GROUND - 120), (540, GROUND)]),
                 arc_path(540, 60, 30))
    s = CandidateStream(P)
    cands = []
    for x, y, t in pts:
        cands += s.add(x, y, t)
    cands += s.finish()
    assert len(cands) > 8
    rows = 0
    for j in range(1, len(cands)):
        first = list(range(max(0, j - MAX_SPAN), j))
        b = cands[j].index
        together = spans_to(s.pre, [cands[i].index for i in first], b, s.finder,
                            [i == 0 for i in first], j == len(cands) - 1)
        for r, i in enumerate(first):
            alone = span_features(s.pre, cands[i].index, b, s.finder, i == 0,
                                  j == len(cands) - 1)
            assert together[r].tolist() == alone.tolist(), (i, j)
            rows += 1
    assert rows > 30
    # and the scanned measures are what a plain scan of the span gives
    names = list(FEATURE_NAMES)
    pre, checked = s.pre, 0
    for j in range(1, len(cands)):
        for i in range(max(0, j - MAX_SPAN), j):
            a, b = cands[i].index, cands[j].index
            f = span_features(pre, a, b, s.finder, i == 0, False)
            xs, ys = np.array(pre.x[a:b + 1]), np.array(pre.y[a:b + 1])
            top = int(np.argmax(ys))
            sign = 1.0 if xs[-1] >= xs[0] else -1.0
            mx = xs * sign
            width, height = mx.max() - mx.min(), ys.max() - ys.min()
            scale = max(math.hypot(xs[-1] - xs[0], ys[-1] - ys[0]), height, width, 1.0)
            rise = (ys[top] - max(ys[0], ys[-1])) / scale
            assert f[names.index("rise")] == pytest.approx(rise)
            apex_pos = (mx[top] - mx.min()) / max(width, 1.0)
            assert f[names.index("apex_pos")] == pytest.approx(apex_pos)
            assert f[names.index("side_up")] == pytest.approx(_stray(xs, ys, 0, top))
            assert f[names.index("side_down")] == pytest.approx(_stray(xs, ys, top, len(xs) - 1))
            lid = np.count_nonzero(ys >= ys.max() - height / 6) / len(ys) if height > 0 else 0.0
            assert f[names.index("top_flat")] == pytest.approx(lid)
            checked += 1
    assert checked == rows


def test_a_span_measured_again_reads_as_measured_afresh():
    """spans.spans_to remembers each start's last scan (its top, box and lid count) and
    the stray up to its top, and extends the scan to a later end (issue 14, Deliver 6:
    the parse's looks measure the same starts to ends further on). Whatever order spans
    are asked in (ends further on, the same end again, an end before the last, long and
    short spans, whole-pixel wobbles with tied tops), each row must be the very numbers
    a fresh prefix, with nothing remembered, gives."""
    from doodles.sketch.span_parse import CandidateStream
    from doodles.sketch.spans import Prefix, spans_to
    pts = stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                 polyline_path([(400, GROUND), (470, GROUND - 120), (540, GROUND)]),
                 arc_path(540, 260, 150))
    rng = np.random.default_rng(14)
    pts += [[p[0] + 300, round(p[1] + rng.normal(0, 2)), p[2] + 4] for p in pts]
    s = CandidateStream(P)
    for x, y, t in pts:
        s.add(x, y, t)
    s.finish()
    pre, n = s.pre, s.pre.n
    assert n > 400
    remembered = 0
    for _ in range(600):
        a = int(rng.integers(0, n - 4))
        starts = sorted({a, *(int(v) for v in rng.integers(max(0, a - 80), a + 1, 2))})
        b = int(rng.integers(a + 3, min(n, a + 300)))
        remembered += sum(1 for i in starts if i in pre.scans and pre.scans[i][0] <= b)
        got = spans_to(pre, starts, b, s.finder, [False] * len(starts), False)
        fresh = Prefix(P.pause_s)
        fresh.extend(pre.x, pre.y, pre.t)
        want = spans_to(fresh, starts, b, s.finder, [False] * len(starts), False)
        assert got.tolist() == want.tolist(), (starts, b)
    assert remembered > 100           # the remembered scans were used, many times


def test_clean_doodles_read_as_drawn_both_ways():
    chains = {
        (("arc", 0),) * 3: stroke(arc_path(200, 90, 40), arc_path(290, 90, 40),
                                  arc_path(380, 90, 40)),
        (("spike", 0), ("spike", 0)): stroke(
            polyline_path([(200, GROUND), (250, GROUND - 90), (300, GROUND),
                           (350, GROUND - 90), (400, GROUND)])),
        (("down-loop", 2),): stroke(loop_path(300, 2, 40, 60, down=True)),
        (("up-loop", 1), ("arc", 0)): stroke(loop_path(300, 1, 40, 60, down=False),
                                             arc_path(360, 90, 40)),
    }
    for want, pts in chains.items():
        assert read(pts) == [(k, "right", n) for k, n in want]
        assert read(mirror(pts)) == [(k, "left", n) for k, n in want]


def test_committed_gestures_are_the_batch_reading_and_come_before_pen_up():
    pts = stroke(arc_path(200, 90, 40), arc_path(290, 90, 40), arc_path(380, 90, 40),
                 arc_path(470, 90, 40), polyline_path([(560, GROUND), (660, GROUND)]))
    seen, at = live(pts)
    assert [(g.kind, g.direction, g.loops) for g in seen] == read(pts)
    assert [g.kind for g in seen[:2]] == ["arc", "arc"]
    assert at[0] < len(pts) // 2            # the first step is handed over mid-stroke


scribbles = st.lists(st.tuples(st.floats(-25, 25), st.floats(-25, 25)), min_size=0, max_size=160)


@settings(max_examples=80, deadline=None)
@given(scribbles, st.floats(0.002, 0.05))
def test_any_scribble_gives_a_valid_reading_committed_in_order(steps, dt):
    x, y = 640.0, 500.0
    pts = [[x, y, 0.0]]
    for k, (dx, dy) in enumerate(steps):
        x, y = x + dx, y + dy
        pts.append([round(x), round(y), (k + 1) * dt])
    seen, at = live(pts)
    assert at == sorted(at)
    ends = [(g.start, g.end) for g in seen]
    assert ends == sorted(ends) and all(0 <= a <= b < len(pts) for a, b in ends)
    for g in seen:
        assert g.kind in ("arc", "spike", "hat", "line", "up-loop", "down-loop")
        assert (g.loops >= 1) == g.kind.endswith("loop")


@st.composite
def clean_chains(draw):
    x, paths = 200.0, []
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["arc", "jump", "spike", "line", "uploop", "downloop"]))
        if kind == "arc":
            paths.append(arc_path(x, draw(st.floats(60, 110)), draw(st.floats(25, 50))))
        elif kind == "jump":
            paths.append(arc_path(x, draw(st.floats(170, 300)), draw(st.floats(100, 200))))
        elif kind == "spike":
            w, h = draw(st.floats(60, 110)), draw(st.floats(60, 150))
            paths.append(polyline_path([(x, GROUND), (x + w / 2, GROUND - h), (x + w, GROUND)]))
        elif kind == "line":
            paths.append(polyline_path([(x, GROUND), (x + draw(st.floats(60, 110)), GROUND)]))
        else:
            paths.append(loop_path(x, draw(st.integers(1, 3)), draw(st.floats(30, 50)), 60,
                                   down=kind == "downloop"))
        x = paths[-1][-1][0]
    return stroke(*paths, speed_px_s=draw(st.floats(200, 900)),
                  hz=draw(st.sampled_from([60, 120, 200])))


# derandomized: the same 40 chains every run (a margin is a trade, not a proof: a rare
# chain may read otherwise, bench/latency.py counts how often on the corpus)
@pytest.mark.slow                     # 40 chains, 3 s: with the long checks
@settings(max_examples=40, deadline=None, derandomize=True)
@given(clean_chains())
def test_committing_early_reads_clean_doodles_as_the_exact_parse_does(points):
    """What the live reading hands over before pen-up is what the best parse of the whole
    stroke (no early commits) reads: the margin (sketch.parse_commit_margin) holds."""
    exact = parse_stroke(points, P, MODEL, None)
    seen, _ = live(points)
    assert [(g.kind, g.direction, g.loops) for g in seen] == \
        [(g.kind, g.direction, g.loops) for g in exact]


def test_the_scribble_the_rules_analyser_commits_early_on():
    """Issue 13's note: the rules analyser commits arc, arc, line, spike here and then reads
    the whole as one down-loop; the parse hands over only what it keeps."""
    steps = [(0, 1.5), (1, 2.5), (23, -10), (-4, -5), (-25, 0), (4, -6), (0, 8), (9, 0),
             (25, 0), (0, 25), (-20, 0), (0, -11), (0, 9)]
    x, y = 640.0, 500.0
    pts = [[x, y, 0.0]]
    for k, (dx, dy) in enumerate(steps):
        x, y = x + dx, y + dy
        pts.append([round(x), round(y), (k + 1) * 0.03125])
    seen, _ = live(pts)
    exact = parse_stroke(pts, P, MODEL, None)
    assert [(g.kind, g.loops) for g in seen] == [(g.kind, g.loops) for g in exact]


def arc_with_loop(x0: float, width: float, height: float, radius: float):
    """An arc with a little loop drawn at its top (forwards, up, back, down, on)."""
    quarter = [k * math.pi / 80 for k in range(41)]
    left = [(x0 + width / 2 * (1 - math.cos(a)), GROUND - height * math.sin(a)) for a in quarter]
    ax, ay = left[-1]
    loop = [(ax + radius * math.sin(a), ay - radius * (1 - math.cos(a)))
            for a in (k * math.pi / 20 for k in range(1, 41))]
    right = [(x0 + width / 2 * (1 + math.sin(a)), GROUND - height * math.cos(a))
             for a in quarter[1:]]
    return left + loop + right


@pytest.mark.parametrize("radius", [5.0, 8.0, 15.0])
def test_an_arc_with_a_loop_at_its_top_is_never_read_as_nothing(radius):
    """Issue 14: the rules read no gesture at all for a small loop at an arc's top. A
    10 px loop may read as the arc alone; a 30 px one is a flip."""
    for pts, way in ((stroke(arc_with_loop(300, 160, 90, radius)), "right"),
                     (mirror(stroke(arc_with_loop(300, 160, 90, radius))), "left")):
        got = read(pts)
        assert len(got) == 1 and got[0][1] == way, got
        assert got[0][0] == ("up-loop" if radius >= 15 else got[0][0])
        assert got[0][0] in ("arc", "up-loop")


def test_two_loops_drawn_almost_on_top_of_each_other():
    got = read(stroke(loop_path(300, 2, 40, 6, down=False)))
    assert got == [("up-loop", "right", 2)]


def test_double_flip_after_five_steps_in_whole_pixels():
    """Issue 14's regression case: read as one flip landing in mid-air by the rules, which
    makes the Park level's goal unreachable."""
    steps = [arc_path(150 + 80 * k, 80, 35) for k in range(5)]
    flip = loop_path(550, 2, 40, 60, down=False)
    pts = [[round(x), round(y), t] for x, y, t in stroke(*steps, flip)]
    got = read(pts)
    assert got[:5] == [("arc", "right", 0)] * 5
    assert got[5:] == [("up-loop", "right", 2)]


def test_taps_and_a_pen_held_still_read_as_nothing():
    assert read([[500, 600, 0.0]]) == []
    assert read([[500, 600, k * 0.01] for k in range(300)]) == []
    assert read([]) == []


def test_no_span_reaches_further_than_the_limit():
    pts = stroke(*(arc_path(150 + 60 * k, 60, 25) for k in range(12)))
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    for x, y, t in pts:
        an.add(x, y, t)
    an.finish()
    assert all(r.j - r.i <= MAX_SPAN for r in an.readings)
    assert len(an.parser.cands) > MAX_SPAN          # the limit mattered


def test_a_broken_model_file_is_one_line_naming_it(tmp_path):
    bad = tmp_path / "model.yaml"
    bad.write_text("format: motion-doodles-analyser-model\nversion: 1\nbins: 8\n")
    with pytest.raises(DataError) as err:
        SpanModel.from_data(__import__("yaml").safe_load(bad.read_text()), str(bad))
    assert str(bad) in str(err.value) and "\n" not in str(err.value)
    with pytest.raises(DataError, match="version"):
        SpanModel.from_data({"format": "motion-doodles-analyser-model", "version": 99}, "m")


def test_the_shipped_model_round_trips():
    again = SpanModel.from_data(MODEL.to_data(), "again")
    assert again.to_data() == MODEL.to_data()


def climb_then_fall():
    """A pen that climbs, then zigzags along just below its top for a long while, then
    comes down: every bend after the top waits behind the rough segmenter's running top
    (the pen has not come 7 px down from it yet), and the fall releases them at once."""
    pts, x, y, t = [], 300.0, float(GROUND), 0.0
    for _ in range(60):                                  # up 120 px
        x, y, t = x + 1.0, y - 2.0, t + 1 / 120
        pts.append([round(x), round(y), t])
    top = y
    for k in range(360):                                 # zigzag within 4 px of the top
        x += 3.0 if (k // 12) % 2 == 0 else -2.0
        y = top + 4.0 * ((k // 6) % 2)
        t += 1 / 120
        pts.append([round(x), round(y), t])
    for _ in range(60):                                  # and down
        x, y, t = x + 2.0, y + 3.0, t + 1 / 120
        pts.append([round(x), round(y), t])
    return pts


# the long scribbles (1200 and 2400 points, 3-10 s) run with the long checks (-m slow)
@pytest.mark.parametrize("shape", ["climb", pytest.param("scribble", marks=pytest.mark.slow)])
def test_every_point_does_bounded_work(shape):
    # issue 14, Deliver 6: a burst of candidates (or a scribble's every-sample bends) is
    # spread over the next points; one point measures at most the budget plus what one
    # queued event needs (a candidate's spans, or one look's)
    pts = climb_then_fall() if shape == "climb" else whole_pixel_scribble(1200)
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    most_work = most_new = 0
    for x, y, t in pts:
        work, cands = an.parser.work, len(an.queue) + len(an.parser.cands)
        an.add(x, y, t)
        most_work = max(most_work, an.parser.work - work)
        most_new = max(most_new, len(an.queue) + len(an.parser.cands) - cands)
    an.finish()
    assert most_work <= ParseAnalyzer.WORK_PER_POINT + 2 * MAX_SPAN
    if shape == "climb":
        assert most_new >= 10          # the burst this guards against did come
    assert not an.queue


@pytest.mark.slow
def test_a_long_scribble_keeps_its_caches_small():
    # the parse's caches hold spans of the last MAX_SPAN candidates only: a long stroke's
    # memory (and the garbage collector's work on it) does not grow with the stroke
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    sizes = []
    for k, (x, y, t) in enumerate(whole_pixel_scribble(2400)):
        an.add(x, y, t)
        if k % 200 == 199:
            sizes.append(len(an.parser._allowed) + len(an.parser.scores) + len(an.parser.dead))
    assert len(an.parser.cands) > 20 * MAX_SPAN                     # many candidates came
    assert max(sizes) <= 8 * MAX_SPAN * MAX_SPAN                    # ... their caches did not


def _rested(points, at: list[int], rest_s: float = 0.35):
    """The stroke with the pen held still for rest_s at each point index in `at`."""
    out, delay = [], 0.0
    for k, (x, y, t) in enumerate(points):
        out.append([x, y, round(t + delay, 3)])
        if k in at:
            delay += rest_s
            out.append([x, y, round(t + delay, 3)])
    return out


def test_steps_the_pen_rests_in_on_the_way_read_as_steps():
    """A hesitant hand rests in the air half way up and half way down a step (the stress
    corpus's slow, trembling pen). A rest inside a gesture is weighed by the span's learned
    `rests` feature; it used to be a hard grammar limit as well (at most one in an arc),
    which cut the step in two at the rests and read the stretch between as a loop or a
    spike."""
    steps = [arc_path(150 + 100 * k, 100, 45) for k in range(3)]
    pts = stroke(*steps)
    middle = [k for k, (x, _, _) in enumerate(pts) if 250 <= x <= 350]
    rests = [middle[len(middle) // 4], middle[3 * len(middle) // 4]]
    for drawn, way in ((_rested(pts, rests), "right"), (mirror(_rested(pts, rests)), "left")):
        assert read(drawn) == [("arc", way, 0)] * 3



def test_span_counter_counts_as_span_counts_does():
    """SpanParser keeps each start's pass over the candidates inside (span_parse.SpanCounter)
    where span_counts makes it anew for every span (issue 14, Deliver 6): asked in any order
    (ends further on, earlier ends again, growing or not, either way), every span's counts
    must be the very numbers span_counts gives, on a whole-pixel scribble (many loops, the
    grammar's limits reached) and on a chain of doodles (footfalls, rests, tops)."""
    from doodles.sketch.span_parse import LIMIT_NAMES, SpanCounter, span_counts
    pts = stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                 polyline_path([(400, GROUND), (470, GROUND - 120), (540, GROUND)]),
                 arc_path(540, 260, 150), loop_path(800, 3, 30, 50, down=True))
    rng = np.random.default_rng(22)
    checked = 0
    for points in (whole_pixel_scribble(900), _rested(pts, [60, 140, 200])):
        an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
        for x, y, t in points:
            an.add(x, y, t)
        an.finish()
        cands, pre = an.parser.cands, an.stream.pre
        assert len(cands) > 20
        for i in range(len(cands) - 1):
            for sign in (1, -1):
                counter = SpanCounter(cands, pre, i, sign)
                ends = [(j, growing) for j in range(i + 1, min(len(cands), i + MAX_SPAN + 1))
                        for growing in (False, True)]
                for k in rng.permutation(len(ends)):
                    j, growing = ends[k]
                    want = span_counts(cands, pre, i, j, sign, growing)
                    assert counter.counts(j, growing) == tuple(want[n] for n in LIMIT_NAMES), \
                        (i, j, sign, growing)
                    checked += 1
    assert checked > 5000


def test_prefix_extended_in_any_steps_is_appended_sample_by_sample():
    """Prefix.extend is Prefix._append written out over local names (every sample costs
    it): the same numbers, whether the track grows one sample at a time, in bursts or in
    one go."""
    from doodles.sketch.track import PenTrack
    rng = np.random.default_rng(7)
    track = PenTrack(P)
    grown = Prefix(P.pause_s)
    for x, y, t in whole_pixel_scribble(1500):
        if track.add(x, y, t) and rng.random() < 0.6:
            grown.extend(track.xs, track.ys, track.ts)
    track.finish()
    grown.extend(track.xs, track.ys, track.ts)
    one = Prefix(P.pause_s)
    for x, y, t in zip(track.xs, track.ys, track.ts):
        one._append(float(x), float(y), float(t))
    assert grown.n == one.n == len(track.xs) > 1000
    for name in Prefix.FIELDS:
        assert getattr(grown, name) == getattr(one, name), name
    assert grown.set_off == one.set_off
    assert grown.ax[:grown.n].tolist() == one.ax[:one.n].tolist()
    assert grown.ay[:grown.n].tolist() == one.ay[:one.n].tolist()


def test_class_score_rows_are_class_scores_many():
    """The parse's one-gather scorer gives the very numbers of span_bins_many and
    class_scores_many (the same weights summed in the same order), values on the bin
    edges included."""
    rng = np.random.default_rng(3)
    lo, hi = MODEL.edges.min(axis=1), MODEL.edges.max(axis=1)
    for rows in range(1, 30):
        values = rng.uniform(lo - 1, hi + 1, size=(rows, len(lo)))
        on_edges = MODEL.edges[np.arange(len(lo)), rng.integers(0, MODEL.edges.shape[1],
                                                                 size=(rows, len(lo)))]
        for v in (values, on_edges):
            want = MODEL.class_scores_many(MODEL.span_bins_many(v)).tolist()
            assert MODEL.class_score_rows(v) == want


def _stream_reading(points, monkeypatch, chunk: int, most: int | None = None):
    """What the candidate stream hands the parse, with the track's samples taken `chunk`
    at a time (and at most `most` worked in a point): the candidates (place, kind,
    features), where it looks, the corners."""
    from doodles.sketch import span_parse
    monkeypatch.setattr(span_parse, "STREAM_CHUNK", chunk)
    if most is not None:
        monkeypatch.setattr(span_parse, "STREAM_MOST", most)
    stream = span_parse.CandidateStream(P)
    cands = []
    for x, y, t in points:
        cands += [(c.index, c.flags, c.features) for c in stream.add(x, y, t)]
    cands += [(c.index, c.flags, c.features) for c in stream.finish()]
    f = stream.finder
    return cands, list(f.checkpoints), list(f.corners), f.lows, f.highs, f.bs, f.bw


def _hesitant_line(seed: int = 62):
    """A line drawn along the ground in a trembling hand, its pace changing every point
    (a fast flick, a steady pace, a hesitation): its first rough turn comes only once the
    tremor has added up to the hysteresis, far behind the pen."""
    rng = np.random.default_rng(seed)
    x, y, t, pts = 100.0, 500.0, 0.0, []
    for _ in range(300):
        x, y = x + 3.0, y + rng.normal(0, 0.3)
        t += rng.choice([0.002, 0.008, 0.03], p=[0.3, 0.6, 0.1])
        pts.append([x, y, round(t, 4)])
    return pts


@pytest.mark.parametrize("shape", ["chain", "scribble", "hesitant"])
def test_the_stream_batched_proposes_what_it_proposes_sample_by_sample(shape, monkeypatch):
    """Issue 14, Deliver 6: the stream takes the track's samples STREAM_CHUNK at a time.
    Batched any way (one sample, the default, an odd 29, a whole stroke's worth), it must
    propose the very candidates, features and places to look that it does sample by
    sample: a slow-down's test near the newest sample reads the samples there were when
    its point came, so that must hold across a batch too. The chain has rests (pen held
    still), tops, footfalls and loops; the scribble a candidate nearly every few samples;
    the hesitant line a first rough turn found far behind the pen (a candidate only if
    nothing past it had been handed over yet, as sample by sample)."""
    if shape == "chain":
        pts = _rested(stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                             polyline_path([(400, GROUND), (470, GROUND - 120),
                                            (540, GROUND)]),
                             arc_path(540, 260, 150), loop_path(800, 3, 30, 50, down=True)),
                      [60, 140, 200])
    elif shape == "scribble":
        pts = whole_pixel_scribble(900)
    else:
        pts = _hesitant_line()
    one = _stream_reading(pts, monkeypatch, 1)
    assert len(one[0]) > (20 if shape != "hesitant" else 1)
    for chunk in (8, 29, 10_000):
        assert _stream_reading(pts, monkeypatch, chunk) == one, chunk


def test_the_candidate_finder_keeps_no_memory_per_sample_beyond_its_features():
    """The finder's bookkeeping (turns still to hand over, candidates not yet final, the
    track's sizes still needed) stays a few entries however long the stroke: it kept a
    slowness per sample, never trimmed (the pcost22 note)."""
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    for x, y, t in whole_pixel_scribble(2400):
        an.add(x, y, t)
    finder = an.stream.finder
    assert finder.pushed > 5000
    kept = {name: len(v) for name, v in vars(finder).items() if isinstance(v, dict)}
    kept["sizes"] = len(getattr(finder, "_sizes", ()))
    kept["pending"] = len(finder.pending)
    assert max(kept.values()) <= 64, kept


@pytest.mark.parametrize("doodle", ["tools/fourthgen/out/138_shuffle.json",
                                    "tools/othergen/out/230_chain-R.json",
                                    "tests/corpus/tuning/136_walk-styles_left_1.json"])
def test_a_batched_stream_hands_gestures_over_when_the_pen_slows_not_when_it_moves_on(
        doodle, monkeypatch):
    """The stream's samples wait for a chunk (STREAM_CHUNK), but not past a point that
    makes no sample: a pen slowing down to rest (a shuffle's step, a tiptoe) makes none,
    and what it drew before must be looked at then, not once it moves on (these doodles
    were handed over 12-82 points, 0.3-0.58 s, late when the samples waited for 8). Each
    gesture is handed over within 3 points of when the stream sample by sample does."""
    import json
    from pathlib import Path

    from doodles.sketch import span_parse
    from doodles.sketch.clock import session_strokes
    strokes = json.loads((Path(__file__).resolve().parent.parent / doodle).read_text())
    for pts in session_strokes(strokes["strokes"], P):
        handed, default = {}, span_parse.STREAM_CHUNK
        for chunk in (1, default):
            monkeypatch.setattr(span_parse, "STREAM_CHUNK", chunk)
            seen, at = live([list(p) for p in pts])
            handed[chunk] = ([(g.kind, g.start, g.end) for g in seen], at)
        (one, at_one), (batched, at_batched) = handed[1], handed[default]
        assert batched == one
        assert len(at_one) >= 3
        assert all(b - a <= 3 for a, b in zip(at_one, at_batched, strict=True)), \
            (at_one, at_batched)


def _chain_points():
    return stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                  polyline_path([(400, GROUND), (470, GROUND - 120), (540, GROUND)]),
                  arc_path(540, 260, 150), loop_path(800, 3, 30, 50, down=True))


@pytest.mark.parametrize("shape", ["glitches", "scribble", "hesitant"])
def test_the_stream_bounded_per_point_proposes_what_it_proposes_unbounded(shape, monkeypatch):
    """pcost26 (issue 14, Deliver 6: bounded work per point): a point far from the last
    brings up to 200 samples, and the finder works at most STREAM_MOST of them in that
    point, the rest in the next ones. However small the bound, it proposes the very
    candidates, features and places to look it does with none (it only proposes them
    later): the samples past the bound are read ahead where a test near the newest
    reads them, and a first rough turn is judged against the point that brought it."""
    if shape == "glitches":
        pts = glitched(_chain_points())
    elif shape == "scribble":
        pts = whole_pixel_scribble(900)
    else:
        pts = _hesitant_line()
    free = _stream_reading(pts, monkeypatch, 8, 10**9)
    assert len(free[0]) > (20 if shape != "hesitant" else 1)
    for most in (1, 5, 17, 64):
        assert _stream_reading(pts, monkeypatch, 8, most) == free, most


def test_no_point_works_more_than_its_bound_of_samples():
    """pcost26: every 40th point of a glitched chain lies 400-700 px off, and the track
    covers the jump with about 150-200 samples; the candidate finder works at most
    STREAM_MOST of them in one point (on 0f846e8 it worked every one at once: 1.9 ms of
    a 7 ms point on the bench's glitches), and the rest in the next points."""
    from doodles.sketch import span_parse
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    finder, track = an.stream.finder, an.stream.track
    most = brought = 0
    for x, y, t in glitched(_chain_points()):
        pushed, size = finder.pushed, len(track.xs)
        an.add(x, y, t)
        most = max(most, finder.pushed - pushed)
        brought = max(brought, len(track.xs) - size)
    assert brought > 150                        # the far points did bring that many
    assert most <= 64                           # (0f846e8: 200)
    assert most <= span_parse.STREAM_MOST < brought
    an.finish()
    assert finder.pushed == len(track.xs)       # pen-up works what is left
