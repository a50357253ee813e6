"""The parse analyser's looks (issue 14, Deliver 6): what a look may skip, and that skipping
finds what the full look finds.

A look (SpanParser.certain_at) scores every reading still open at a sample past the newest
candidate and commits what all those within the margin, and every loop gesture still
looping (_looping) whatever its score, agree on. When the loop gestures kept whatever
their score already disagree, nothing can be committed, and the look measures no span.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from shapes import GROUND, arc_path, loop_path, polyline_path, stroke, whole_pixel_scribble

from doodles.config import default_config
from doodles.sketch.model import LOOP_CLASSES, MODEL_PATH, load_model
from doodles.sketch.span_parse import ParseAnalyzer, SpanParser

P = dataclasses.replace(default_config().sketch, analyser="parse")
MODEL = load_model(MODEL_PATH)


def loops_chain() -> list[list[float]]:
    """Steps, loops both ways and a spike: loop gestures stay open (and looping) while the
    pen draws their next turn, which is when the kept readings disagree."""
    return stroke(arc_path(200, 90, 40), loop_path(290, 2, 40, 60, down=False),
                  polyline_path([(470, GROUND), (540, GROUND - 120), (610, GROUND)]),
                  loop_path(610, 3, 30, 50, down=True), arc_path(800, 260, 150),
                  loop_path(1060, 1, 35, 60, down=False), arc_path(1130, 90, 40))


def kept_paths_disagree(parser: SpanParser, j: int) -> bool:
    """Worked out here from the parser's state, not by its own code: the best paths of the
    loop readings the look keeps whatever their score (each start still looping at j that
    has a reading so far and a class that may grow past j) share no first reading."""
    firsts = []
    for i in sorted(parser._looping(j)):
        if not parser.alive(i, j) or not any(parser._grow_mask(i, j)):
            continue
        for base, state_n in ((parser.best_g[i], False), (parser.best_n[i], True)):
            if base > -math.inf:
                path = parser.path_to(i, state_n)
                firsts.append(path[0] if path else None)
    return bool(firsts) and (None in firsts or len(set(firsts)) > 1)


@pytest.mark.parametrize("shape", ["loops", "scribble"])
def test_a_look_that_cannot_commit_measures_no_span(shape):
    """A look whose kept loop readings already disagree commits nothing whatever the
    spans score: it measures none (on main each such look measured 2-24 spans; on the
    corpus chain they were some 72 % of all the spans the parse measured)."""
    pts = loops_chain() if shape == "loops" else whole_pixel_scribble(900)
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    parser = an.parser
    looks = {"skippable": 0, "measured there": 0, "other": 0}
    certain_at = parser.certain_at

    def watched(v: int) -> None:
        j = len(parser.cands) - 1
        due = parser.margin is not None and j > parser.floor and v > parser.cands[j].index
        skippable = due and kept_paths_disagree(parser, j)
        work, committed = parser.work, len(parser.committed)
        certain_at(v)
        if skippable:
            looks["skippable"] += 1
            looks["measured there"] += parser.work - work
            assert len(parser.committed) == committed
        elif due:
            looks["other"] += 1

    parser.certain_at = watched                                     # type: ignore[method-assign]
    for x, y, t in pts:
        an.add(x, y, t)
    an.finish()
    assert looks["skippable"] >= 10, looks          # such looks do come
    assert looks["other"] >= 3, looks               # ... and others are still measured
    assert looks["measured there"] == 0, looks


class _Twin:
    """A second parser fed exactly what the analyser's parser is fed, that never skips a
    look (every look measured in full, as before the skip): after every call both must
    have committed the same readings."""

    def __init__(self, an: ParseAnalyzer) -> None:
        self.parser = an.parser
        self.twin = SpanParser(MODEL, an.stream.finder, an.stream.pre, P.parse_commit_margin)
        self.twin._kept_disagree = lambda keep, j: False        # type: ignore[method-assign]
        self.calls = 0
        for name in ("add", "certain_at", "certain", "finish"):
            setattr(self.parser, name, self._both(name))

    def _both(self, name: str):
        mine, theirs = getattr(self.parser, name), getattr(self.twin, name)

        def call(*args, **kw):
            out, out_twin = mine(*args, **kw), theirs(*args, **kw)
            self.calls += 1
            assert self.parser.committed == self.twin.committed, (name, self.calls)
            assert out == out_twin, (name, self.calls)       # (finish: the whole reading)
            return out
        return call


@pytest.mark.parametrize("shape", ["loops", "scribble"])
def test_skipping_a_look_commits_what_measuring_it_would(shape):
    """The skip is exact: the same readings committed at every step as a parser that
    measures every look in full, and the same final reading."""
    pts = loops_chain() if shape == "loops" else whole_pixel_scribble(700)
    an = ParseAnalyzer(P, MODEL, P.parse_commit_margin)
    both = _Twin(an)
    for x, y, t in pts:
        an.add(x, y, t)
    an.finish()
    assert both.calls > 50
    assert len(both.parser.committed) >= 4          # committed before pen-up
    assert both.twin.work > both.parser.work        # the twin did measure what was skipped


def test_both_loop_classes_terms_at_once_are_each_one_s_term():
    """SpanModel.loop_scores (both loop classes' terms, each residual's bin found once) gives
    loop_score's numbers exactly, at the bins' edges too."""
    rng = np.random.default_rng(3)
    edges = [float(e) for e in MODEL.loop_edges.ravel()]
    values = list(rng.uniform(-4, 4, size=400)) + edges + [0.0, -0.0, 1e9, -1e9]
    for u, w in zip(values, reversed(values)):
        residuals = (float(u), float(w))
        assert MODEL.loop_scores(residuals) == \
            [MODEL.loop_score(k, residuals) for k in range(len(LOOP_CLASSES))]
