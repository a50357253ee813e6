"""The sketch analyser: points in, one at a time; certain gestures out (thesis 4.2.1).

Each new point is filtered and resampled (PenTrack), checked for an up/down turn
(RoughSegmenter); a rough segment that closes is searched for corners, cut into pieces,
labelled as tokens (TokenStream) and handed to the gesture grammar, which commits every
gesture that is already certain. Work per point is bounded (amortised: a closing segment
costs time proportional to its own length, once).

analyze_stroke(points) is the batch form: all the tokens first, then the grammar over all
of them at once. The property tests check the two agree.

`sketch.analyser` in config.yaml chooses between these rules and the parse analyser of
issue 14 (span_parse.py); Analyzer() and analyze_stroke() give whichever is chosen.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import SketchParams, default_config
from doodles.sketch import gestures as _register_gestures  # noqa: F401 - fills the registry
from doodles.sketch.composite import split_composite
from doodles.sketch.corners import corner_cuts, footfall_at
from doodles.sketch.grammar import Context, Next, next_gestures, parse
from doodles.sketch.model import MODEL_PATH, load_model
from doodles.sketch.rough import RoughSegmenter
from doodles.sketch.span_parse import ParseAnalyzer
from doodles.sketch.tokens import HookFilter, TokenStream, merge_colinear_pieces
from doodles.sketch.track import PenTrack
from doodles.sketch.types import Gesture, Token


@dataclass(frozen=True)
class StrokeAnalysis:
    tokens: tuple[Token, ...]
    gestures: tuple[Gesture, ...]
    track: PenTrack

    @property
    def token_string(self) -> str:
        return "".join(t.kind for t in self.tokens)


JOINT_WINDOW = 64   # samples either side of a segment joint that footfall_at may look at


class TokenBuilder:
    """Points to final tokens: the part of the analysis below the grammar."""

    def __init__(self, params: SketchParams) -> None:
        self.p = params
        self.track = PenTrack(params)
        self.rough = RoughSegmenter(params.vertical_hysteresis_px)
        self.stream = TokenStream(self.track, params)
        self.hooks = HookFilter(params)
        self.seg_start = 0
        self.prev_start = 0     # the segment before seg_start's, to judge their joint
        self.prev_prev_start = 0  # ...and the one before that (a fall's climb)
        self.done = False
        self.closed = 0         # rough segments closed so far (what the tokens are made of)

    def add(self, x: float, y: float, t: float) -> list[Token]:
        before = len(self.track)
        made = self.track.add(x, y, t)
        out: list[Token] = []
        for i in range(before, before + made):
            boundary = self.rough.push(i, self.track.ys)
            if boundary is not None and boundary > self.seg_start:
                out += self._close(self.seg_start, boundary)
                self.prev_prev_start, self.prev_start, self.seg_start = \
                    self.prev_start, self.seg_start, boundary
        return out

    def finish(self) -> list[Token]:
        if self.done:
            return []
        self.done = True
        self.track.finish()
        out: list[Token] = []
        last = len(self.track) - 1
        if last > self.seg_start:
            out += self._close(self.seg_start, last)
        for token in self.stream.finish():
            out += self.hooks.push(token)
        return out + self.hooks.finish()

    def held(self, open_to: int | None = None) -> list[Token]:
        """Read-only: the tokens finish() would still let out of the pieces closed so far
        (a flat piece that may merge with the next, short ones waiting to be judged as
        hooks) and, with open_to (a sample), of the pen's open rough segment too, closed
        there (work: that segment's length, once); nothing here changes."""
        stream, hooks = self.stream, self.hooks
        closed = self.closed
        self.stream, self.hooks = copy.copy(stream), copy.copy(hooks)
        self.hooks.held = list(hooks.held)
        try:
            out: list[Token] = []
            if open_to is not None and open_to > self.seg_start:
                out += self._close(self.seg_start, open_to)
            for token in self.stream.finish():
                out += self.hooks.push(token)
            return out + self.hooks.finish()
        finally:
            self.stream, self.hooks, self.closed = stream, hooks, closed

    def open_length(self) -> int:
        """Samples in the pen's open rough segment (not yet cut into tokens)."""
        return len(self.track) - 1 - self.seg_start

    def _close(self, s: int, e: int) -> list[Token]:
        self.closed += 1
        tr = self.track
        tr.work += e - s + 1
        lo = max(s, e - 100_000)   # guard: corner search on one huge segment stays linear
        x = np.asarray(tr.xs[s:e + 1])
        y = np.asarray(tr.ys[s:e + 1])
        t = np.asarray(tr.ts[s:e + 1])
        cuts, feet = corner_cuts(x, y, t, lo - s, e - s, self.p, self._rise(self.prev_start, s))
        firm = {s + c for c in feet}
        corners = {s + c for c in cuts}
        if s > self.prev_start and self._footfall_joint(s, e):
            firm.add(s)
        out: list[Token] = []
        for a, b in merge_colinear_pieces(tr, [s, *(s + c for c in cuts), e], self.p, firm):
            for c, d in split_composite(tr, a, b, self.p):
                join = "never" if c in firm else "aligned" if c in corners else "any"
                for token in self.stream.push(c, d, join):
                    out += self.hooks.push(token)
        return out


    def _footfall_joint(self, s: int, e: int) -> bool:
        """Is the joint s of the last two rough segments a footfall (corners.footfall_at)?"""
        tr = self.track
        a, b = max(self.prev_start, s - JOINT_WINDOW), min(e, s + JOINT_WINDOW)
        x = np.asarray(tr.xs[a:b + 1])
        y = np.asarray(tr.ys[a:b + 1])
        t = np.asarray(tr.ts[a:b + 1])
        return footfall_at(x, y, t, s - a, 0, b - a, (tr.ys[self.prev_start], tr.ys[e]),
                           self._rise(self.prev_prev_start, self.prev_start), self.p)

    def _rise(self, a: int, b: int) -> float:
        """How far the pen climbed from sample a to sample b (0 when a is b, at the start)."""
        return self.track.ys[b] - self.track.ys[a] if b > a else 0.0


class RulesAnalyzer:
    """Incremental analyser: add() points as they come; it returns newly certain gestures."""

    def __init__(self, params: SketchParams | None = None) -> None:
        self.params = params or default_config().sketch
        self.builder = TokenBuilder(self.params)
        self.ctx = Context(self.builder.track, self.params)
        self.tokens: list[Token] = []
        self.gestures: list[Gesture] = []
        self._used = 0
        # what the next gesture can still be (grammar.next_gestures; None: anything): the
        # motion parser need not wait for a moonwalk's line once it cannot come
        self.next_gestures: Next | None = None
        self._likely: tuple[tuple, list[Gesture]] | None = None

    @property
    def track(self) -> PenTrack:
        return self.builder.track

    def likely(self, open_to: int | None = None) -> list[Gesture]:
        """Read-only (issue 14, the likely reading): the gestures still to come if the
        pen lifted where the last closed piece ends (open_to: at that sample of the open
        rough segment, see TokenBuilder.held): the
        tokens the grammar has not used yet, and those the token builder still holds,
        read as finish() would read them (grammar.parse with done=True). It is worked out
        once for each closed piece, committed gesture and open_to (the same list is
        returned until one changes); with open_to it costs the open segment's length.
        What the analyser commits is untouched."""
        key = (self.builder.closed, self._used, open_to)
        if self._likely is not None and self._likely[0] == key:
            return self._likely[1]
        found: list[Gesture] = []
        if not self.builder.done:
            rest = self.tokens[self._used:] + self.builder.held(open_to)
            found, _ = parse(rest, self.ctx, done=True, at_start=self._used == 0,
                             stroke_tokens=self._used + len(rest),
                             previous=self.gestures[-1] if self.gestures else None)
        self._likely = (key, found)
        return found

    def add(self, x: float, y: float, t: float) -> list[Gesture]:
        new = self.builder.add(x, y, t)
        return self._parse(new, done=False) if new else []

    def finish(self) -> list[Gesture]:
        found = self._parse(self.builder.finish(), done=True)
        self.track.geo_cache.clear()    # no more questions: a kept stroke keeps no answers
        return found

    def result(self) -> StrokeAnalysis:
        return StrokeAnalysis(tuple(self.tokens), tuple(self.gestures), self.track)

    def _parse(self, new: list[Token], done: bool) -> list[Gesture]:
        self.tokens += new
        found, used = parse(self.tokens[self._used:], self.ctx, done, at_start=self._used == 0,
                            stroke_tokens=len(self.tokens),
                            previous=self.gestures[-1] if self.gestures else None)
        self._used += used
        self.gestures += found
        self.next_gestures = None if done else next_gestures(self.tokens[self._used:],
                                                             self.ctx)
        return found


class ParsedStroke(ParseAnalyzer):
    """The parse analyser with the rules analyser's result(): it has no tokens."""

    def result(self) -> StrokeAnalysis:
        return StrokeAnalysis((), tuple(self.gestures), self.track)


def Analyzer(params: SketchParams | None = None) -> RulesAnalyzer | ParsedStroke:  # noqa: N802
    """The incremental analyser config.yaml's sketch.analyser names (a factory: callers
    treat it as the class it returns)."""
    params = params or default_config().sketch
    if params.analyser == "parse":
        return ParsedStroke(params, load_model(MODEL_PATH), params.parse_commit_margin)
    return RulesAnalyzer(params)


def analyze_stroke(points: Iterable[Sequence[float]],
                   params: SketchParams | None = None) -> StrokeAnalysis:
    """Batch analysis of one stroke of [x, y, t] points (screen px, y down; seconds)."""
    params = params or default_config().sketch
    if params.analyser == "parse":
        parsed = ParsedStroke(params, load_model(MODEL_PATH), params.parse_commit_margin)
        for p in points:
            parsed.add(float(p[0]), float(p[1]), float(p[2]))
        parsed.finish()
        return parsed.result()
    builder = TokenBuilder(params)
    tokens: list[Token] = []
    for p in points:
        tokens += builder.add(float(p[0]), float(p[1]), float(p[2]))
    tokens += builder.finish()
    found, _ = parse(tokens, Context(builder.track, params), done=True)
    builder.track.geo_cache.clear()
    return StrokeAnalysis(tuple(tokens), tuple(found), builder.track)
