"""The parse analyser (issue 14): cut candidates, scored spans, a semi-Markov parse.

Thesis 7.1 names the way forward: segmentation and recognition as one optimisation rather
than a pile of rules. Here:

1. The front end (PenTrack, RoughSegmenter) is the rules analyser's. `CandidateFinder`
   proposes where a gesture may begin or end: vertical turns (4.2.2), bends at 9 and 30 px
   (4.2.3), pen rests and sharp slow-downs (4.2.3's speed cue), each with its features.
2. Every span between two candidates is measured (spans.span_features) and scored for each
   class by the learned model (model.py): arc, spike, hat, line, up-loop and down-loop with
   1..n loops, and "none" (a lead-in, a hook, the pen running out) at the stroke's ends.
3. A semi-Markov Viterbi finds the best reading of the whole stroke: the sum of its spans'
   scores and of a score for each boundary between them (learned too: cheap where the pen
   came down to the ground and stopped, dear in the air).
4. Live, it is a fixed-lag decoder: a span may reach back at most MAX_SPAN candidates, so
   the final reading passes through one of the last MAX_SPAN candidates, and a gesture on
   the best path to every one of them is certain. Those are committed at once; what is
   committed is never taken back, and the batch reading (the same decoder run to the end)
   is the same by construction.
5. While it waits (the margin keeps a reading open until no other could win), the live
   reader (pipeline.StrokeReader) hands the character the likely reading (thesis 4.2.6:
   start the likely move, switch if it turns out otherwise): the best reading that
   closes at the newest boundary on the ground, read as if the stroke ended there
   (SpanParser.likely). A boundary is final only LAG samples (48 px of pen) later, and
   not while the rough segmenter's turn is open (a line along the ground), so the
   boundaries not final yet count too: a footfall the rough segmenter has seen, a tested
   candidate held back, a pen rest (ParseAnalyzer.likely). Read-only: what is committed
   is untouched, so live equals batch still.

Work per point: a new candidate scores at most MAX_SPAN spans (the prefix sums for most
measures, one scan of the span's samples for the rest, its top and box remembered per
start and extended to the next end: spans.spans_to).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import SketchParams
from doodles.sketch.model import CLASSES, LOOP_CLASSES, SpanModel
from doodles.sketch.rough import RoughSegmenter
from doodles.sketch.spans import (
    BEND_SCALES,
    CANDIDATE_BEND_DEG,
    CHORD,
    FEATURE_NAMES,
    Prefix,
    span_rows,
)
from doodles.sketch.track import PenTrack
from doodles.sketch.types import Gesture

MAX_SPAN = 24          # a span reaches over at most this many candidates (3 loops need ~18)
LAG = 16               # samples after a point before its bend test is complete (30 px arms
                       # and a local maximum over 5 samples either side)
UNREADABLE = -1e4      # the score of a stretch no gesture of the grammar can read
NEVER_SILENT_RISE_PX = 20.0   # a stroke this tall is some move (the smallest step is ~20 px)
END_SLACK = 5          # samples (15 px)
CORNER_DEG = 60.0      # a bend this sharp at 30 px is a corner (a hat's, a spike's tip)
SLOW_RATIO = 2.5       # a sample this much slower than its neighbourhood is a candidate
LOG_SLOW_RATIO = math.log(SLOW_RATIO)
NEAR_SLOW = 2.4        # (_test: a sample at most this much slower is surely not SLOW)
NONE = CLASSES.index("none")
assert NONE == 0, "SpanParser._relax reads the gesture classes as scores[1:]"
LOOP_INDEX = {CLASSES.index(c): k for k, c in enumerate(LOOP_CLASSES)}
LOW, HIGH, BEND, REST, SLOW, END = 1, 2, 4, 8, 16, 32
PRIORITY = (LOW, REST, BEND, SLOW)
MERGE = 3              # samples (9 px): candidates this close are one
CHECK_EVERY = 8        # samples (24 px) between two looks for what can be committed
STREAM_CHUNK = 8       # samples the stream batches (CandidateStream): a look is due
                       # about this often anyway
STREAM_WAIT_S = 0.05   # ...or fewer, once the oldest has waited this long (pen time): a
                       # pen that rests or crawls makes no samples, and what came before
                       # must not wait for it to move on (a shuffle's steps)
STREAM_MOST = 64       # samples the finder works in one point at most: a point far from
                       # the last (a stray touch, a lost one) brings up to
                       # track.MAX_SAMPLES_PER_POINT (200); the rest wait for the next
                       # points (pcost26: the worst single point, issue 14 Deliver 6). No
                       # point of the corpora brings more than 51
READ_AHEAD = 2         # samples past the finder's last a test reads (a slow-down's window)


@dataclass(frozen=True)
class Candidate:
    index: int                    # resampled sample
    flags: int
    features: tuple[float, ...]   # model.BOUNDARY_FEATURES


@dataclass(frozen=True)
class Reading:
    """One span of the best path: the class it was read as, over candidates i..j."""
    i: int
    j: int
    cls: int
    loops: int


@dataclass(frozen=True)
class Provisional:
    """A span of the likely reading past the final candidates (SpanParser.likely): from
    sample a to sample b, read as class cls with loops."""
    a: int
    b: int
    cls: int
    loops: int


class CandidateFinder:
    """Proposes cut candidates over a growing track; each is final once nothing to come can
    change it (LAG samples later, and not at the rough segmenter's pending extreme)."""

    def __init__(self, params: SketchParams) -> None:
        self.p = params
        self.rough = RoughSegmenter(params.vertical_hysteresis_px)
        self.turns: dict[int, int] = {}       # sample -> LOW / HIGH, from the rough segmenter
        self.lows: list[int] = []
        self.highs: list[int] = []
        self.corners: list[int] = []          # samples bent at least CORNER_DEG (30 px arms)
        self.pushed = 0
        self.scanned = 0                      # samples whose candidate test is done
        self.bs: list[float] = []             # bend at the small and the wide scale
        self.bw: list[float] = []
        self.ymin: list[float] = []
        self.ymax: list[float] = []
        self.pending: list[tuple[int, int]] = []   # (sample, flags) found, not yet final
        self.held: Candidate | None = None   # final, but the next may still merge with it
        self.checkpoints: list[int] = []      # samples where the parse looks again
        self.next_check = CHECK_EVERY
        self.emitted = 0
        self._sizes: list[int] = []           # the track's length after each point, from
                                              # the first still to be tested (_test)
        self._given: list[int] = []           # ...and from the last at or before `pushed`
                                              # (_handed_over_before)

    def update(self, pre: Prefix, finished: bool, sizes: Sequence[int] = (),
               upto: int | None = None) -> list[Candidate]:
        """The final candidates the samples since the last call make, a batch at a time
        (issue 14, Deliver 6: the stream is worked in array operations, CandidateStream
        calls this every STREAM_CHUNK samples). sizes: the track's length after each point
        since the last call; a sample's slowness test reads its neighbours' slowness,
        which near the newest sample is measured over the samples there were when the
        test was made, so each sample is tested as it was when the point that completed
        its LAG came (the same candidates, with the same features, however the samples
        are batched: tests/test_span_parse.py).
        upto: work only the first upto samples (the stream's bound on a point's work,
        STREAM_MOST; the READ_AHEAD samples after them are only read, as sample by sample
        a test near the newest reads the samples of the point that completed it): the
        rest wait for the next call, and what is found is what the whole batch finds."""
        n = pre.n if upto is None else upto
        ymin, ymax, ys = self.ymin, self.ymax, pre.y
        given = self._given
        given += sizes
        if self.pushed < n:             # (local names: every sample costs this)
            push, rough = self.rough.push, self.rough
            unknown = rough.direction == 0
            for i in range(self.pushed, n):
                y = ys[i]
                if ymin:
                    low, high = ymin[-1], ymax[-1]
                    ymin.append(low if low < y else y)           # min(y, low)
                    ymax.append(high if high > y else y)         # max(y, high)
                else:
                    ymin.append(y)
                    ymax.append(y)
                b = push(i, ys)
                if b is not None:
                    kind = HIGH if rough.direction < 0 else LOW
                    if not unknown or b >= self._handed_over_before(i, given):
                        self.turns[b] = kind
                    (self.highs if kind == HIGH else self.lows).append(b)
                if unknown and rough.direction != 0:
                    unknown = False
            self.pushed = n
        at = bisect_right(given, n)
        if at > 1:
            del given[:at - 1]           # (kept: the last point's at or before pushed on)
        self._sizes += sizes
        # bends: sample k needs k + BEND_SCALES[1]; its local-maximum test 5 more
        ready = n if finished else max(0, n - BEND_SCALES[1])
        if len(self.bs) < ready:
            _bends(pre, len(self.bs), ready, n, self.bs, self.bw)
        test_to = n if finished else max(0, n - LAG)
        if self.scanned < test_to:
            self._test(pre, self.scanned, test_to, n)
            self.scanned = test_to
        # final: below the horizon, and not where the rough segmenter may still put a turn
        horizon = n if finished else min(test_to, self._rough_pending())
        out = []
        if self.pending:
            keep = []
            for k, flags in sorted(self.pending):
                if k < horizon:
                    out.append(self._candidate(pre, k, flags | self.turns.get(k, 0)))
                else:
                    keep.append((k, flags))
            self.pending = keep
        # rough turns that were not bend/slow/rest candidates themselves
        if self.turns:
            for b, kind in sorted(self.turns.items()):
                if self.emitted <= b < horizon and not any(c.index == b for c in out):
                    out.append(self._candidate(pre, b, kind))
        # no gesture begins or ends at a top the pen turned at (of 1,750 such candidates in
        # the training parses one was a boundary): they stay features of the spans
        # where the parse looks again for what it can commit: at tops, and every
        # CHECK_EVERY samples (a long line or a pause has no candidates to look at)
        tops = [c.index for c in out if c.flags & HIGH]
        if self.next_check < horizon:
            regular = list(range(self.next_check, horizon, CHECK_EVERY))
            self.next_check = regular[-1] + CHECK_EVERY
            self.checkpoints += sorted(tops + regular)
        elif tops:
            self.checkpoints += sorted(tops)
        if out:
            out = sorted((c for c in out if not c.flags & HIGH), key=lambda c: c.index)
        # turns already handled: forget the ones below the horizon
        if self.turns and min(self.turns) < horizon:
            self.turns = {b: k for b, k in self.turns.items() if b >= horizon}
        self.emitted = max(self.emitted, horizon)
        if not out and self.held is None:
            return []                 # (what _merged makes of nothing held and nothing new)
        return self._merged(pre, out, horizon, finished)

    def _merged(self, pre: Prefix, out: list[Candidate], horizon: int,
                finished: bool) -> list[Candidate]:
        """Candidates within MERGE samples of each other are one: two readings that differ
        only by which of them a gesture ends at are the same reading (and would never agree
        to be committed). The one kept is the likeliest boundary (PRIORITY)."""
        merged = []
        for c in out:
            held = self.held
            if held is not None and c.index - held.index <= MERGE:
                keep = min((held, c), key=lambda k: (_rank(k.flags), k.index))
                self.held = self._candidate(pre, keep.index, held.flags | c.flags)
            else:
                if held is not None:
                    merged.append(held)
                self.held = c
        if self.held is not None and (finished or horizon - self.held.index > MERGE):
            merged.append(self.held)
            self.held = None
        return merged

    def provisional(self, pre: Prefix, after: int, more: Iterable[tuple[int, int]] = ()
                    ) -> list[Candidate]:
        """The boundaries past sample `after` that are not final yet, as they would be
        if they were (for the likely reading, SpanParser.likely): the candidate held for
        merging, the tested ones the rough segmenter's open turn holds back, its low
        turns (footfalls) not yet tested, and `more` (sample, flags); merged as final
        candidates are (_merged), with the features known so far. Read-only."""
        found: dict[int, int] = {}
        if self.held is not None:
            found[self.held.index] = self.held.flags
        for k, flags in self.pending:
            found[k] = found.get(k, 0) | flags | self.turns.get(k, 0)
        for k, kind in self.turns.items():
            if kind == LOW:
                found[k] = found.get(k, 0) | LOW
        for k, flags in more:
            found[k] = found.get(k, 0) | flags
        merged: list[tuple[int, int]] = []
        for k, flags in sorted(found.items()):
            if not after < k < pre.n:
                continue
            if merged and k - merged[-1][0] <= MERGE:
                held_k, held_flags = merged[-1]
                keep = min((held_k, held_flags), (k, flags), key=lambda c: (_rank(c[1]), c[0]))
                merged[-1] = (keep[0], held_flags | flags)
            else:
                merged.append((k, flags))
        return [self._candidate(pre, k, flags) for k, flags in merged]

    def _handed_over_before(self, i: int, sizes: Sequence[int]) -> int:
        """The first turn the rough segmenter finds (at sample i, when the pen first went
        hysteresis px up or down) may lie anywhere back to the start, behind candidates
        already handed over: it is a candidate only if it lies at or past what had been
        handed over when the point that brought sample i came (before that point, the
        horizon was that point's predecessor's size less LAG: nothing held candidates
        back), as sample by sample; else it is only a feature of the spans (lows).
        sizes: the track's length after each point, from the last point at or before the
        first sample not yet pushed on (the stream may leave samples for the next call)."""
        at = bisect_right(sizes, i)
        before = sizes[at - 1] if at > 0 else self.pushed
        return max(self.emitted, before - LAG)

    def _rough_pending(self) -> int:
        """Where the rough segmenter's next turn may still fall: at its running extreme.
        Before the pen has gone 7 px up or down it might fall anywhere back to the start
        (a line drawn flat): then it does not hold candidates back, and if it comes it is
        a feature of the spans (lows), not a candidate."""
        r = self.rough
        return r.extreme if r.direction != 0 else self.pushed

    def _test(self, pre: Prefix, lo: int, hi: int, n: int) -> None:
        """The candidate test of samples lo..hi-1: a bend that is a local maximum (at 9 px
        over 3 samples either side, at 30 px over 5) and sharp enough, a pen rest, a sharp
        slow-down (slower than SLOW_RATIO against its neighbourhood, and the slowest within
        3 samples). Each sample is tested with the samples there were when its LAG was
        complete (nk: the first of the sizes past it; at pen-up, all of them): a slow-down's
        neighbours near the newest sample are measured over what had come then."""
        sizes = self._sizes
        count = len(sizes)
        at = bisect_right(sizes, lo + LAG)
        bs, bw, t, pending, corners = self.bs, self.bw, pre.t, self.pending, self.corners
        pause_s, slowness = self.p.pause_s, self._slowness
        log = math.log
        for k in range(lo, hi):
            while at < count and sizes[at] <= k + LAG:
                at += 1
            nk = sizes[at] if at < count else n
            flags = 0
            b = bs[k]
            if b >= CANDIDATE_BEND_DEG and b >= max(bs[k - 3 if k > 3 else 0:k + 4]):
                flags |= BEND
            b = bw[k]
            if b >= CANDIDATE_BEND_DEG and b >= max(bw[k - 5 if k > 5 else 0:k + 6]):
                flags |= BEND
                if b >= CORNER_DEG:
                    corners.append(k)
            if k + 2 < nk and t[k + 2] - t[k] > pause_s:
                flags |= REST
            # the slowness at k (_slowness written out: every sample costs it)
            if 1 <= k < nk - 1:
                here = (t[k + 1] - t[k - 1]) / 2
                here = 1e-4 if 1e-4 > here else here
                low = k - 15 if k > 15 else 0
                high = k + 15 if k + 15 < nk - 1 else nk - 1
                local = (t[high] - t[low]) / (high - low if high - low > 1 else 1)
                local = 1e-4 if 1e-4 > local else local
                # (a ratio under NEAR_SLOW is surely under SLOW_RATIO: no log of it)
                if here > NEAR_SLOW * local and \
                        (slow := log(here / local)) >= LOG_SLOW_RATIO and all(
                        slow >= slowness(pre, j, nk)
                        for j in range(max(1, k - 3), min(nk - 1, k + 4))):
                    flags |= SLOW
            if flags:
                pending.append((k, flags))
        self._sizes = sizes[at:]      # (later samples need none before these)

    def _slowness(self, pre: Prefix, k: int, n: int) -> float:
        """log(local mean time per sample / time per sample at k): samples are evenly spaced
        along the path, so time per sample is 1 / speed."""
        if k < 1 or k + 1 >= n:
            return 0.0
        t = pre.t                             # (max(u, c) written `c if c > u else u`)
        here = float(t[k + 1] - t[k - 1]) / 2
        here = 1e-4 if 1e-4 > here else here
        lo = k - 15 if k > 15 else 0
        hi = k + 15 if k + 15 < n - 1 else n - 1
        local = float(t[hi] - t[lo]) / (hi - lo if hi - lo > 1 else 1)
        local = 1e-4 if 1e-4 > local else local
        return math.log(here / local)

    def _candidate(self, pre: Prefix, k: int, flags: int) -> Candidate:
        n = pre.n
        rest = float(pre.t[min(k + 2, n - 1)] - pre.t[k]) if k + 1 < n else 0.0
        height = (self.ymin[k] if k < len(self.ymin) else 0.0)
        span = max(self.ymax[k] - self.ymin[k], 20.0)
        bs = self.bs[k] if k < len(self.bs) else 0.0
        bw = self.bw[k] if k < len(self.bw) else 0.0
        feats = (1.0 if flags & LOW else 0.0, 1.0 if flags & HIGH else 0.0,
                 bs / 180.0, bw / 180.0, min(rest, 1.0), self._slowness(pre, k, n),
                 (float(pre.y[k]) - height) / span)
        return Candidate(k, flags, feats)


def _bends(p: Prefix, first: int, last: int, n: int, small: list[float],
           wide: list[float]) -> None:
    """bend_at(p, i, 0, n - 1, arm) at both BEND_SCALES for samples first..last-1,
    appended to small and wide (bend_at written out over local names, both scales
    sharing the sample's place: every sample costs this)."""
    X, Y = p.x, p.y
    hypot, acos, degrees = math.hypot, math.acos, math.degrees
    end = n - 1
    for out, arm in ((small, BEND_SCALES[0]), (wide, BEND_SCALES[1])):
        for i in range(first, last):
            lo = i - arm if i - arm > 0 else 0
            hi = i + arm if i + arm < end else end
            if lo == i or hi == i:
                out.append(0.0)
                continue
            xi, yi = X[i], Y[i]
            ux, uy = xi - X[lo], yi - Y[lo]
            vx, vy = X[hi] - xi, Y[hi] - yi
            nu, nv = hypot(ux, uy), hypot(vx, vy)
            if nu < 1e-9 or nv < 1e-9:
                out.append(0.0)
                continue
            c = (ux * vx + uy * vy) / (nu * nv)
            out.append(degrees(acos(1.0 if c > 1.0 else -1.0 if c < -1.0 else c)))


BACK_RUNS = FEATURE_NAMES.index("back_runs")


def loop_measures(f: np.ndarray) -> np.ndarray:
    """What a span's loop count is judged by (model.LOOP_RESIDUALS): winding, back runs."""
    return np.array([abs(f[1]), f[BACK_RUNS] * 4.0])


def loop_count(measured: np.ndarray) -> int:
    """How many loops a span read as a loop gesture has: one per run backwards (each loop
    goes back over itself once, thesis 4.2.5), at least one. How well its winding agrees
    is the loop residual's part of the score."""
    return max(1, int(round(measured[1])))


def _rank(flags: int) -> int:
    """Which of two merging candidates is kept: a footfall, else a rest, else a bend."""
    for rank, flag in enumerate(PRIORITY):
        if flags & flag:
            return rank
    return len(PRIORITY)


LIMIT_NAMES = ("candidates", "gap", "lows_in_a_row", "rests", "back_runs")


def span_counts(cands: Sequence[Candidate], pre: Prefix, i: int, j: int, sign: int,
                growing: bool = False) -> dict[str, int]:
    """What a class's place in the grammar limits, for the span from candidate i to j
    (growing: to a candidate still to come, j inside): candidates inside; most of them in
    a row with no run backwards between; footfalls likewise; pen rests inside; runs
    backwards (a loop each). Footfalls and rests count only more than END_SLACK samples
    from the span's ends (a footfall's turn and the corner a gesture starts at may be a
    few samples apart); a span still growing ends at least MERGE + 1 samples past j, so
    what it counts now it counts at any later end too."""
    end = j + 1 if growing else j
    inside = end - i - 1
    set_off, after = pre.set_off[-sign], cands[i].index + CHORD
    last = cands[j].index
    back = bisect_right(set_off, last) - bisect_right(set_off, after) if last > after else 0
    if not inside:
        return {"candidates": 0, "gap": 0, "lows_in_a_row": 0, "rests": 0, "back_runs": back}
    lo = cands[i].index + END_SLACK
    hi = last + (MERGE + 1 if growing else 0) - END_SLACK
    # one pass over the candidates inside: which stretch between two runs backwards
    # setting off (only those after `after` count) each lies in, and whether it is a
    # footfall or a rest away from the span's ends. The candidates come in stroke order,
    # so each stretch's are consecutive: a running count per stretch, and a pointer
    # through set_off where a bisection per candidate would find the same place
    first = bisect_right(set_off, after)
    at = bisect_right(set_off, cands[i + 1].index)
    size = len(set_off)
    stretch, run, lows, gap, most_lows, rests = -1, 0, 0, 0, 0, 0
    for k in range(i + 1, end):
        c = cands[k]
        index = c.index
        while at < size and set_off[at] <= index:
            at += 1
        if at - first != stretch:
            stretch, run, lows = at - first, 0, 0
        run += 1
        if run > gap:
            gap = run
        if lo < index < hi:
            if c.flags & LOW:
                lows += 1
                if lows > most_lows:
                    most_lows = lows
            if c.flags & REST:
                rests += 1
    return {"candidates": inside,
            "gap": gap,
            "lows_in_a_row": most_lows,
            "rests": rests,
            "back_runs": back}


class SpanCounter:
    """span_counts for the spans from one candidate i drawn one way, kept as the parse
    asks for them: the grammar's limits are looked at for every span from i to each later
    candidate (and for it growing past each), and the one pass of span_counts over the
    candidates inside is the same pass each time, one candidate longer. So the pass's
    state after each candidate is kept (`states[m]`: candidates i+1..i+m counted), and a
    span's counts are its state at the last candidate it counts footfalls and rests at,
    carried over the few it does not (those within END_SLACK of its end): O(1) per span
    where span_counts is O(candidates inside), the same numbers (the same steps in the
    same order; tests/test_span_parse.py compares them). Issue 14, Deliver 6."""

    __slots__ = ("cands", "set_off", "i", "lo", "after", "first", "states")

    def __init__(self, cands: Sequence[Candidate], pre: Prefix, i: int, sign: int) -> None:
        self.cands = cands
        self.set_off = pre.set_off[-sign]
        self.i = i
        self.lo = cands[i].index + END_SLACK
        self.after = cands[i].index + CHORD
        # (samples up to after are final once candidate i is: its LAG has passed)
        self.first = bisect_right(self.set_off, self.after)
        # (at, stretch, run, lows, gap, most_lows, rests) after 0, 1, ... candidates
        self.states = [(bisect_right(self.set_off, cands[i].index), -1, 0, 0, 0, 0, 0)]

    def counts(self, j: int, growing: bool) -> tuple[int, int, int, int, int]:
        """span_counts(cands, pre, i, j, sign, growing) in LIMIT_NAMES order."""
        cands, i = self.cands, self.i
        end = j + 1 if growing else j
        inside = end - i - 1
        last = cands[j].index
        set_off, after = self.set_off, self.after
        back = bisect_right(set_off, last) - self.first if last > after else 0
        if not inside:
            return (0, 0, 0, 0, back)
        hi = last + (MERGE + 1 if growing else 0) - END_SLACK
        m = end - 1                    # the last candidate counting footfalls and rests
        while m > i and cands[m].index >= hi:
            m -= 1
        states = self.states
        while len(states) <= m - i:    # the pass extended to candidate m
            states.append(self._step(states[-1], cands[i + len(states)], True))
        state = states[m - i]
        for k in range(m + 1, end):    # the rest: in the span's run, not counted
            state = self._step(state, cands[k], False)
        return (inside, state[4], state[5], state[6], back)

    def _step(self, state: tuple[int, int, int, int, int, int, int], c: Candidate,
              counted: bool) -> tuple[int, int, int, int, int, int, int]:
        """span_counts' loop body for one candidate (counted: it is below hi)."""
        at, stretch, run, lows, gap, most_lows, rests = state
        set_off, index = self.set_off, c.index
        size = len(set_off)
        while at < size and set_off[at] <= index:
            at += 1
        if at - self.first != stretch:
            stretch, run, lows = at - self.first, 0, 0
        run += 1
        if run > gap:
            gap = run
        if counted and self.lo < index:
            if c.flags & LOW:
                lows += 1
                if lows > most_lows:
                    most_lows = lows
            if c.flags & REST:
                rests += 1
        return (at, stretch, run, lows, gap, most_lows, rests)


class SpanParser:
    """The semi-Markov parse over candidates, fed one final candidate at a time.

    best_g[j]: the best score of a reading of the stroke up to candidate j that ends with
    a gesture there; best_n[j]: of a reading that is one lead-in of no move up to j. What is
    committed is fixed: readings start at `floor`, the candidate the committed ones end at.
    """

    def __init__(self, model: SpanModel, finder: CandidateFinder, pre: Prefix,
                 margin: float | None) -> None:
        self.m = model
        limits = model.limits or {}
        self.limits = [limits.get(c, {}) for c in CLASSES]
        # per class, its limits in LIMIT_NAMES order
        self.most = [[most.get(k, MAX_SPAN) for k in LIMIT_NAMES] for most in self.limits]
        self.margin = margin                  # None: exact, commit nothing before the end
        self.finder = finder
        self.pre = pre
        self.cands: list[Candidate] = []
        self.bound: list[float] = []          # boundary score of each candidate
        self.best_g: list[float] = []
        self.best_n: list[float] = []
        self.back_g: list[Reading | None] = []
        self.from_n: list[bool] = []          # best_g[j]'s span starts after a lead-in
        # at the newest candidate j: the score of the best reading up to i plus i's boundary,
        # per (i, whether the reading before i is the lead-in alone), for spans i..j
        self.close: dict[tuple[int, bool], float] = {}
        # caches, per span's first candidate i (so forgetting is per candidate, not per span)
        self.scores: dict[int, dict[int, tuple[list[float], list[int]]]] = {}
        self.committed: list[Reading] = []
        self.floor = 0
        # candidates no span can grow from past a candidate (the grammar's limits only
        # tighten as a span grows): i -> the last candidate a span from i may end at;
        # skipped beyond it, which changes no reading, only the work
        self.dead: dict[int, int] = {}
        self._allowed: dict[int, dict[tuple[int, int, bool], list[bool]]] = {}
        self._counters: dict[int, dict[int, SpanCounter]] = {}   # i -> sign -> its counter
        self._masks: dict[tuple[int, ...], list[bool]] = {}     # counts -> classes allowed
        self._looping_at: tuple[tuple[int, int], set[int]] = ((-1, -1), set())
        # the likely reading's spans to boundaries not final yet (_sample_scores)
        self._likely_spans: dict[tuple[int, int, bool], tuple[list[float], list[int]]] = {}
        self.work = 0                         # span measurements so far (the unit of cost)

    def add(self, c: Candidate, at_end: bool = False) -> None:
        j = len(self.cands)
        self.cands.append(c)
        self.bound.append(self.m.boundary_score(self.m.boundary_bins(np.array(c.features))))
        self.best_g.append(-math.inf)
        self.best_n.append(0.0 if j == 0 else -math.inf)   # j = 0: the empty reading
        self.back_g.append(None)
        self.from_n.append(False)
        if j > 0:
            self._relax(j, at_end)
        if j % MAX_SPAN == 0:
            self._forget(j - MAX_SPAN)

    def _forget(self, low: int) -> None:
        """Drop what is known of spans from candidates before `low` (the floor's kept):
        no reading reaches back that far again. These are caches (what they hold is worked
        out again alike when asked), so this only bounds the memory: a long stroke's
        caches no longer grow, nor does the time the garbage collector spends on them."""
        low = min(low, self.floor)
        for cache in (self.scores, self._allowed, self.dead, self._counters):
            for i in [i for i in cache if i < low]:
                del cache[i]

    def _relax(self, j: int, at_end: bool, keep_close: bool = True) -> None:
        best, back, from_n = -math.inf, None, False
        close: dict[tuple[int, bool], float] = {}
        starts = [i for i in range(max(self.floor, j - MAX_SPAN), j)
                  if j <= self.dead.get(i, j)]
        self._measure_to(starts, j, at_end)
        for i in starts:
            scores, loops = self.scores[i][j]
            if i == 0 and self.floor == 0 and j <= MAX_SPAN:
                self.best_n[j] = scores[NONE]               # a lead-in from the start
            enter = self.bound[i] if i > 0 else 0.0
            # the best gesture class (NONE is class 0): the first of the highest, as a
            # loop keeping a strictly higher one finds (where all are -inf no reading
            # comes of it, so which one is moot); pcost26: one C loop for a Python one
            top = max(scores[1:])
            top_cls = scores.index(top, 1)
            for base, n_src in ((self.best_g[i], False), (self.best_n[i], True)):
                s = base + enter + top
                close[(i, n_src)] = base + enter
                if s > best:
                    best, back, from_n = s, Reading(i, j, top_cls, loops[top_cls]), n_src
        if best == -math.inf:
            # no gesture of the grammar reads the stroke up to j (a scribble no limit lets
            # through): the stretch since the last readable candidate is no move, at a
            # price no reading pays otherwise, so the parse always goes on (issue 14: never
            # silent for the rest of a stroke)
            for i in range(j - 1, max(self.floor, j - MAX_SPAN) - 1, -1):
                base = max(self.best_g[i], self.best_n[i])
                if base > -math.inf:
                    best = base + UNREADABLE
                    back, from_n = Reading(i, j, NONE, 0), self.best_g[i] < self.best_n[i]
                    break
        self.best_g[j], self.back_g[j], self.from_n[j] = best, back, from_n
        if keep_close:                 # (alive asked once per start, not per state)
            alive = {i: self.alive(i, j) for i in starts}
            self.close = {k: v for k, v in close.items() if alive[k[0]]}

    def _measure_to(self, starts: list[int], j: int, at_end: bool) -> None:
        """Score the spans from `starts` to candidate j that are not known yet (at the
        stroke's end, all of them again: a span's at_end feature is set), together."""
        todo = [i for i in starts if at_end or j not in self.scores.get(i, ())]
        if not todo:
            return
        b = self.cands[j].index
        measure, oks = [], {}
        for i in todo:
            a = self.cands[i].index
            ok = self.allowed(i, j, 1 if self.pre.x[b] >= self.pre.x[a] else -1)
            if any(ok):                    # no class may be it: nothing to measure
                measure.append(i)
                oks[i] = ok
            else:
                self.scores.setdefault(i, {})[j] = ([-math.inf] * len(CLASSES),
                                                    [0] * len(CLASSES))
        for i, scored in zip(measure, self.spans_scores(measure, b, at_end, oks)):
            self.scores.setdefault(i, {})[j] = scored

    def _scores(self, i: int, j: int, at_end: bool) -> tuple[list[float], list[int]]:
        self._measure_to([i], j, at_end)
        return self.scores[i][j]

    def allowed(self, i: int, j: int, sign: int, growing: bool = False) -> list[bool]:
        """Which classes a span i..j drawn this way may be (growing: a span from i to a
        candidate still to come, with j inside it): its counts within each class's
        limits (model.SpanModel.limits)."""
        known = self._allowed.setdefault(i, {})
        key = (j, sign, growing)
        if key not in known:
            counters = self._counters.setdefault(i, {})
            counter = counters.get(sign)
            if counter is None:
                counter = counters[sign] = SpanCounter(self.cands, self.pre, i, sign)
            c = counter.counts(j, growing)         # span_counts(...), LIMIT_NAMES order
            # (a stroke's spans have few distinct counts: each one's classes worked out
            # once; the lists are shared, and read only)
            mask = self._masks.get(c)
            if mask is None:
                mask = self._masks[c] = [
                    c[0] <= most[0] and c[1] <= most[1] and c[2] <= most[2]
                    and c[3] <= most[3] and c[4] <= most[4] for most in self.most]
            known[key] = mask
        return known[key]

    def alive(self, i: int, j: int) -> bool:
        """Could a span from candidate i still reach past candidate j? (If not, it never
        can: i is dead.)"""
        if j >= self.dead.get(i, j + 1):
            return False
        if True in self.allowed(i, j, 1, True) or True in self.allowed(i, j, -1, True):
            return True
        self.dead[i] = j
        return False

    def span_scores(self, i: int, j: int, at_end: bool,
                    end_sample: int | None = None) -> tuple[list[float], list[int]]:
        """Class scores of the span from candidate i to candidate j (or to end_sample, a
        sample past j: then the grammar is the caller's to apply)."""
        if end_sample is None:
            return self._scores(i, j, at_end)
        return self.spans_scores([i], end_sample, at_end)[0]

    def spans_scores(self, starts: list[int], b: int, at_end: bool,
                     oks: dict[int, list[bool]] | None = None
                     ) -> list[tuple[list[float], list[int]]]:
        """Class scores and loop counts of the spans from candidates `starts` to sample b,
        measured together (spans.spans_to); oks: the classes the grammar lets each be
        (others score -inf)."""
        if not starts:
            return []
        self.work += len(starts)
        rows = span_rows(self.pre, [self.cands[i].index for i in starts], b, self.finder,
                         [i == 0 for i in starts], at_end)        # (spans_to's, as lists)
        out = self._scored(rows)
        if oks is not None:          # -inf where the grammar forbids the class (the loop
            inf = -math.inf          # term added before or after: IEEE gives -inf either way)
            for (scores, _), i in zip(out, starts):
                for cls, ok in enumerate(oks.get(i, ())):
                    if not ok:
                        scores[cls] = inf
        return out

    def _scored(self, rows: list) -> list[tuple[list[float], list[int]]]:
        """Span rows' class scores, each loop class's term added, and their loop counts:
        plain lists (a list's item costs a fraction of a numpy scalar's, and the parse
        reads every score one at a time)."""
        every = self.m.class_score_rows(np.array(rows, dtype=float))
        loop_scores = self.m.loop_scores
        out = []
        for scores, row in zip(every, rows):
            winding, runs = abs(row[1]), row[BACK_RUNS] * 4.0     # loop_measures(row)
            n = max(1, int(round(runs)))                        # loop_count(loop_measures(f))
            terms = loop_scores((winding - n, runs - n))      # (both loop classes at once)
            for cls, k in LOOP_INDEX.items():
                scores[cls] += terms[k]
            out.append((scores, [n if cls in LOOP_INDEX else 0 for cls in range(len(CLASSES))]))
        return out

    def _left_the_ground(self) -> bool:
        """Did the pen rise off the line it was drawn along? Only a stroke that never did
        (a tap, a pen held still, a flat flick) may be read as no move at all (issue 14)."""
        n = self.pre.n
        if n < 2:
            return False
        return float(self.finder.ymax[-1] - self.finder.ymin[-1]) >= NEVER_SILENT_RISE_PX

    def path_to(self, j: int, state_n: bool) -> list[Reading]:
        """The best readings from the floor to candidate j (state n: the lead-in alone)."""
        out: list[Reading] = []
        while j > self.floor:
            if state_n:
                out.append(Reading(0, j, NONE, 0))
                break
            r = self.back_g[j]
            if r is None:
                break
            out.append(r)
            state_n = self.from_n[j]
            j = r.i
        out.reverse()
        return out

    def certain(self) -> list[Reading]:
        """Commit what every surviving reading agrees on; return all committed so far.

        The readings alive at the newest candidate j are: a gesture span still open from
        an earlier boundary i (scored as if it closed at j, among the classes the grammar's
        limits let grow past j), or a new span starting at j (scored with j's boundary,
        which is dear in the air). Those within `margin` of the best survive (thesis 4.2.6:
        a gesture is reported once no other reading could still win); the readings they
        extend, up to their boundary, must agree for a gesture to be committed."""
        j = len(self.cands) - 1
        if self.margin is None or j <= self.floor:
            return self.committed
        self._agree(self._hypotheses(j), j, self._looping(j))
        return self.committed

    def _hypotheses(self, j: int) -> list[tuple[float, int, bool]]:
        """The readings alive at the newest candidate j (certain()): (score, the boundary
        its open part starts at, whether the reading before it is the lead-in alone).
        Every span they read is measured already (_relax scored each span to j)."""
        hyps: list[tuple[float, int, bool]] = []
        for state_n in (False, True):
            base = self.best_n[j] if state_n else self.best_g[j]
            if base > -math.inf:
                hyps.append((base + self.bound[j], j, state_n))
        for (i, state_n), base in self.close.items():
            if base > -math.inf:
                scores, _ = self._scores(i, j, at_end=False)
                grow = self._growing(i, j, scores)
                if grow > -math.inf:
                    hyps.append((base + grow, i, state_n))
        return hyps

    def likely(self, ends: Sequence[Candidate] = (), close: int | None = None
               ) -> tuple[list[Reading], list[Provisional]]:
        """The parse's likely reading (issue 14 item 4; thesis 4.2.6: the character may
        start the likely move and switch when it turns out otherwise): the best reading
        past the committed ones that closes at the newest boundary known, as the stroke
        would read if it ended there. `ends`: boundaries past the newest candidate that
        are not final yet (ParseAnalyzer._provisional, ascending): the reading then
        closes at the last of them, its spans from a candidate or an earlier one of them
        (a small Viterbi over these few, the grammar's limits counted with them among
        the candidates). Returns the readings up to the candidate where the provisional
        part starts, and that part (close: with no `ends`, the candidate to close at,
        else the newest). Read-only: what is committed, the scores kept and the parse's
        state are untouched (its measurements are a look's: about MAX_SPAN spans for each
        of `ends`)."""
        j = len(self.cands) - 1
        if not ends:
            k = j if close is None else close
            if k <= self.floor or not self.best_g[k] > -math.inf:
                return [], []
            return self.path_to(k, False), []
        if j < self.floor:
            return [], []
        lo = max(self.floor, j + 1 - MAX_SPAN)
        window = self.cands[lo:] + list(ends)      # (span_counts over these alone)
        finals = [i for i in range(lo, j + 1)
                  if (self.best_g[i] > -math.inf or self.best_n[i] > -math.inf)
                  and self.alive(i, j)]
        enter_at = [self.m.boundary_score(self.m.boundary_bins(np.array(c.features)))
                    for c in ends]
        # per end: the best score of a reading closing there, and where its last span
        # starts: ("cand", candidate, lead-in before it?) or ("end", an earlier end)
        best: list[float] = []
        back: list[tuple[tuple[str, int, bool], int, int, int] | None] = []
        pre = self.pre
        first = j + 1 - lo                         # the first end's place in `window`
        for q, c in enumerate(ends):
            b = c.index
            froms: list[tuple[int | None, int, int]] = \
                [(i, self.cands[i].index, i - lo) for i in finals]
            froms += [(None, ends[r].index, first + r) for r in range(q) if best[r] > -math.inf]
            rows = self._sample_scores([a for _, a, _ in froms],
                                       [i == 0 for i, _, _ in froms], b)
            top, how = -math.inf, None
            for (i, a, at), (scores, loops) in zip(froms, rows):
                sign = 1 if pre.x[b] >= pre.x[a] else -1
                mask = self._mask_of(span_counts(window, pre, at, first + q, sign))
                if i is None:
                    r = at - first
                    bases = [(best[r] + enter_at[r], ("end", r, False))]
                else:
                    enter = self.bound[i] if i > 0 else 0.0
                    bases = [(base + enter, ("cand", i, state_n)) for base, state_n in
                             ((self.best_g[i], False), (self.best_n[i], True))
                             if base > -math.inf]
                for cls, ok in enumerate(mask):
                    if ok and cls != NONE:
                        for base, src in bases:
                            if base + scores[cls] > top:
                                top, how = base + scores[cls], (src, a, cls, loops[cls])
            best.append(top)
            back.append(how)
        # back from the last: the provisional spans, then the candidates' readings
        part: list[Provisional] = []
        q = len(ends) - 1
        while True:
            step = back[q]
            if step is None:
                return [], []
            (kind, at, state_n), a, cls, n_loops = step
            part.append(Provisional(a, ends[q].index, cls, n_loops))
            if kind == "cand":
                part.reverse()
                return self.path_to(at, state_n), part
            q = at

    def _sample_scores(self, starts: list[int], at_start: list[bool], b: int
                       ) -> list[tuple[list[float], list[int]]]:
        """Class scores and loop counts of the spans from samples `starts` to sample b
        (spans_scores' numbers, for spans that need not start at a candidate).
        Remembered per span while its end is past the newest candidate: a boundary not
        final yet is an end of the likely reading again and again as the ones around it
        come and go (held, tested, queued), and its spans are measured once (a span's
        turns and corners inside may still be added to as the finder goes on: only the
        likely reading reads these)."""
        if not starts:
            return []
        known = self._likely_spans
        newest = self.cands[-1].index if self.cands else -1
        if known and min(k[1] for k in known) <= newest:
            for key in [key for key in known if key[1] <= newest]:
                del known[key]
        todo = [(a, first) for a, first in zip(starts, at_start) if (a, b, first) not in known]
        if todo:
            self.work += len(todo)
            rows = span_rows(self.pre, [a for a, _ in todo], b, self.finder,
                             [first for _, first in todo], False)
            for (a, first), scored in zip(todo, self._scored(rows)):
                known[(a, b, first)] = scored
        return [known[(a, b, first)] for a, first in zip(starts, at_start)]

    def _mask_of(self, counts: dict[str, int]) -> list[bool]:
        """The classes whose grammar limits these span counts are within (allowed's)."""
        c = tuple(counts[k] for k in LIMIT_NAMES)
        mask = self._masks.get(c)
        if mask is None:
            mask = self._masks[c] = [all(v <= m for v, m in zip(c, most)) for most in self.most]
        return mask

    def _looping(self, j: int) -> set[int]:
        """Boundaries whose span has looped and may loop again: a loop gesture in progress,
        whose reading so far (one loop fewer than will be drawn) no score can judge yet.
        They survive whatever their score."""
        if self._looping_at[0] == (j, self.floor):
            return self._looping_at[1]
        out = set()
        for i in range(max(self.floor, j + 1 - MAX_SPAN), j):
            if not self.alive(i, j):
                continue
            a, b = self.cands[i].index, self.cands[j].index
            sign = 1 if self.pre.x[b] >= self.pre.x[a] else -1     # the way it runs so far
            set_off = self.pre.set_off[-sign]
            if bisect_right(set_off, b) - bisect_right(set_off, a + CHORD) <= 0:
                continue                                            # no loop yet
            grow = self.allowed(i, j, sign, growing=True)
            if any(grow[c] for c in LOOP_INDEX):
                out.add(i)
        self._looping_at = ((j, self.floor), out)
        return out

    def certain_at(self, v: int) -> None:
        """The same, at sample v past the newest candidate (a top the pen turned at): every
        reading is a span open from its boundary, scored as if it ended at v."""
        j = len(self.cands) - 1
        if self.margin is None or j <= self.floor or v <= self.cands[j].index:
            return              # (at the floor itself every reading is the committed one)
        keep = self._looping(j)
        if self._kept_disagree(keep, j):
            return
        # the newest boundary's reading and the floor's first: while the floor's (nothing
        # committed beyond it) stays within the margin of the newest's, no look can commit
        # anything, and the rest are not scored (this only ever waits, never misreads)
        hyps = self._open_at([j, self.floor], j, v)
        if any(h[1] == self.floor for h in hyps) and \
                max(h[0] for h in hyps if h[1] == self.floor) >= \
                max(h[0] for h in hyps) - self.margin:
            return
        rest = [i for i in range(j - 1, max(self.floor, j + 1 - MAX_SPAN) - 1, -1)
                if i != self.floor]
        hyps += self._open_at(rest, j, v)
        self._agree(hyps, j, keep)

    def _kept_disagree(self, keep: set[int], j: int) -> bool:
        """Do the readings that survive a look whatever their score (a loop gesture still
        open from a boundary in `keep`, _looping) already disagree on the first reading
        past the floor? Then the look can commit nothing (_agree commits the common start
        of every survivor's path, and these are among them), and its spans need not be
        measured: on the corpus chain about 7 in 10 looks, whose spans were some 72 % of
        all the parse measured (issue 14, Deliver 6; thesis 4.2.6: a gesture is reported
        once no other reading could still win, and here one still can). Which readings
        exist is known without measuring: a start with a reading so far, still alive past
        j, with some class that may grow past j (_open_at's test; an open span's scores are
        all finite, so it is then a reading)."""
        first: Reading | None = None
        for i in keep:
            if not self.alive(i, j) or not any(self._grow_mask(i, j)):
                continue
            for base, state_n in ((self.best_g[i], False), (self.best_n[i], True)):
                if not base > -math.inf:
                    continue
                path = self.path_to(i, state_n)
                if not path:
                    return True           # the floor's own reading: nothing past it
                if first is None:
                    first = path[0]
                elif path[0] != first:
                    return True
        return False

    def _open_at(self, starts: list[int], j: int, v: int) -> list[tuple[float, int, bool]]:
        """The readings with a span open from one of candidates `starts`, scored as if it
        ended at v (the spans measured together)."""
        open_from = []
        for i in starts:
            bases = [(b, st) for b, st in ((self.best_g[i], False), (self.best_n[i], True))
                     if b > -math.inf]
            if bases and self.alive(i, j) and any(self._grow_mask(i, j)):
                open_from.append((i, bases))
        out = []
        measured = self.spans_scores([i for i, _ in open_from], v, at_end=False)
        for (i, bases), (scores, _) in zip(open_from, measured):
            grow = self._growing(i, j, scores)
            enter = self.bound[i] if i > 0 else 0.0
            out += [(b + enter + grow, i, st) for b, st in bases if grow > -math.inf]
        return out

    def _agree(self, hyps: list[tuple[float, int, bool]], j: int, keep: set[int]) -> None:
        if not hyps or self.margin is None:
            return
        best = max(h[0] for h in hyps)
        paths = [self.path_to(i, state_n) for score, i, state_n in hyps
                 if score >= best - self.margin or i in keep]
        common: list[Reading] = []
        for readings in zip(*paths):
            if any(r != readings[0] for r in readings):
                break
            common.append(readings[0])
        if common:
            self._commit(common, j)

    def _grow_mask(self, i: int, j: int) -> list[bool]:
        """The classes a span from i may still be once it grows past j (either way);
        remembered with allowed's answers (key sign 0: either way)."""
        known = self._allowed.setdefault(i, {})
        key = (j, 0, True)
        mask = known.get(key)
        if mask is None:
            mask = [a or b for a, b in zip(self.allowed(i, j, 1, growing=True),
                                           self.allowed(i, j, -1, growing=True))]
            known[key] = mask
        return mask

    def _growing(self, i: int, j: int, scores: list[float]) -> float:
        """The best of a span's class scores among the classes that may still grow past j."""
        best = None                   # (max over plain floats: what max() of them gives)
        for v, ok in zip(scores, self._grow_mask(i, j)):
            if ok and (best is None or v > best):
                best = v
        return -math.inf if best is None else best

    def _commit(self, readings: list[Reading], newest: int) -> None:
        """Fix readings: from now on every reading starts where they end."""
        self.committed += readings
        last = readings[-1]
        self.floor = last.j
        lead_only = last.cls == NONE
        if lead_only:
            self.best_g[self.floor] = -math.inf
        else:
            self.best_n[self.floor] = -math.inf
        for i in [i for i in self.scores if i < self.floor]:
            del self.scores[i]
        for k in range(self.floor + 1, newest + 1):   # again, through the floor only
            self.best_g[k], self.best_n[k] = -math.inf, -math.inf
            self._relax(k, at_end=False, keep_close=k == newest)   # (close: newest's only)

    def finish(self) -> list[Reading]:
        """The best reading of the whole stroke (the last candidate is the pen-up)."""
        j = len(self.cands) - 1
        if j <= self.floor:
            return self.committed
        options = []
        if self.best_g[j] > -math.inf:
            options.append((self.best_g[j], self.path_to(j, False)))
        if self.best_n[j] > -math.inf and (self.floor > 0 or not self._left_the_ground()):
            options.append((self.best_n[j], self.path_to(j, True)))
        for i in range(max(1, self.floor, j - MAX_SPAN), j):         # a tail of no move
            if self.best_g[i] > -math.inf:
                scores, _ = self._scores(i, j, True)
                options.append((self.best_g[i] + self.bound[i] + scores[NONE],
                                self.path_to(i, False) + [Reading(i, j, NONE, 0)]))
        rest = max(options, key=lambda o: o[0])[1] if options else []
        return self.committed + rest


NO_FEATURES = (0.0,) * 7     # the stroke's start and end are boundaries of no kind


class CandidateStream:
    """Points in, final candidates out: the track, its prefix sums and the finder, with the
    stroke's first sample and (at pen-up) its last as candidates.

    The track takes each point as it comes; its new samples wait until STREAM_CHUNK of
    them have come, and the prefix sums and the finder then take them in one batch of
    array operations (issue 14, Deliver 6: a sample's own Python work was about a third
    of a point's cost, and numpy's per-call cost is only paid back over a few samples).
    The candidates and places to look are the same as sample by sample (CandidateFinder.
    update); they come up to STREAM_CHUNK - 1 samples (21 px of pen) or STREAM_WAIT_S of
    pen time later, whichever is first, and at once at a point that makes no sample (a
    pen slowing down to rest, a rest's still points).
    A point that brings more than STREAM_MOST samples (one far from the last: a stray or
    lost touch) has the finder work STREAM_MOST of them, and the next points the rest
    (the same candidates, later; no point of the corpora brings that many).
    So the candidates and looks depend on the points alone, as before."""

    def __init__(self, params: SketchParams) -> None:
        self.track = PenTrack(params)
        self.pre = Prefix(params.pause_s)
        self.finder = CandidateFinder(params)
        self.started = False
        self.finished = False
        self._sizes: list[int] = []     # the track's length after each point since the last
                                        # batch (the finder tests samples as of then)

    def add(self, x: float, y: float, t: float) -> list[Candidate]:
        if self.finished:
            return []
        track = self.track
        made = track.add(x, y, t)
        if made:
            self._sizes.append(len(track.xs))
        waiting = len(track.xs) - self.pre.n
        # the samples wait for more unless the chunk is full, or the pen has slowed to
        # under a sample a point (it may be about to rest: a resting pen may send no
        # points at all), or the oldest has waited STREAM_WAIT_S; samples a bounded
        # batch left (STREAM_MOST) never wait
        if self.finder.pushed >= self.pre.n and (
                not waiting or self.started and made and waiting < STREAM_CHUNK and
                track.clock.now - track.ts[self.pre.n] < STREAM_WAIT_S):
            return []
        return self._advance()

    def finish(self) -> list[Candidate]:
        if self.finished:
            return []
        self.finished = True
        self.track.finish()
        return self._advance() if self.track.xs else []

    def _advance(self) -> list[Candidate]:
        track = self.track
        upto = None                    # (all of them)
        if not self.finished and \
                len(track.xs) - self.finder.pushed > STREAM_MOST + READ_AHEAD:
            upto = self.finder.pushed + STREAM_MOST
        self.pre.extend(track.xs, track.ys, track.ts,
                        None if upto is None else upto + READ_AHEAD)
        sizes, self._sizes = self._sizes, []
        out = []
        if not self.started:
            self.started = True
            out.append(Candidate(0, END, NO_FEATURES))
        # a boundary within MERGE of the stroke's own ends is the end itself
        new = [c for c in self.finder.update(self.pre, self.finished, sizes, upto)
               if c.index > MERGE]
        last = self.pre.n - 1
        if self.finished and last > 0:
            while new and last - new[-1].index <= MERGE:
                new.pop()
            new.append(Candidate(last, END, NO_FEATURES))
        return out + new


class ParseAnalyzer:
    """Incremental analyser with the Analyzer's interface: add() points, get newly
    committed gestures; finish() at pen-up.

    Bounded work per point (issue 14, Deliver 6): what the stream brings (final candidates,
    and places to look again for what can be committed) waits in a queue, and one point
    spends at most WORK_PER_POINT span measurements on it; what is left waits for the next
    points (pen-up takes it all). A point that releases a burst of candidates (the pen
    turned after a long climb) therefore costs what one look costs, and the queue drains
    within a few points: events come far less often than one per point. A look that a later
    look in the queue would repeat with nothing new in between is dropped. The queue is a
    function of the points alone, so a saved stroke read again reads exactly as it did live.
    """

    WORK_PER_POINT = 24     # span measurements (about MAX_SPAN: one candidate's worth)

    def __init__(self, params: SketchParams, model: SpanModel,
                 margin: float | None) -> None:
        self.params = params
        self.stream = CandidateStream(params)
        self.parser = SpanParser(model, self.stream.finder, self.stream.pre, margin)
        self.gestures: list[Gesture] = []
        self.readings: list[Reading] = []
        self._tops_seen = 0
        # (candidate, at_end) to add, or (None, sample) to look at, in stroke order
        self.queue: deque[tuple[Candidate | None, int | bool]] = deque()
        self._likely: tuple[tuple, list[Gesture], int] | None = None
        self._ends: tuple[tuple, list[Candidate], int | None] | None = None
        self._rests_known: tuple[tuple[int, int], list[tuple[int, int]]] | None = None
        # the likely reading's last arc, while a down-loop may still follow (_went_back):
        # its last point (raw), or None; no move ending there is offered yet
        self.likely_hold: int | None = None

    @property
    def track(self) -> PenTrack:
        return self.stream.track

    def add(self, x: float, y: float, t: float) -> list[Gesture]:
        new = self.stream.add(x, y, t)
        if not new and len(self.stream.finder.checkpoints) == self._tops_seen \
                and not self.queue:
            return []
        self._enqueue(new, done=False)
        return self._work(done=False)

    def finish(self) -> list[Gesture]:
        if self.stream.finished:
            return []
        self._enqueue(self.stream.finish(), done=True)
        return self._work(done=True)

    def _enqueue(self, new: list[Candidate], done: bool) -> None:
        """Queue the new candidates and, before each, the looks at tops and checkpoints
        that come before it (a look only where no candidate before it is still held back:
        there a boundary would be missing from the readings)."""
        last = self.stream.pre.n - 1
        finder = self.stream.finder
        tops = finder.checkpoints[self._tops_seen:]
        self._tops_seen = len(finder.checkpoints)
        held = finder.held
        looks = [] if done else [v for v in tops if held is None or held.index > v]
        k = 0
        for c in new:
            while k < len(looks) and looks[k] < c.index:
                self._look_later(looks[k])
                k += 1
            self.queue.append((c, done and c.index == last))
        for v in looks[k:]:
            self._look_later(v)

    def _look_later(self, v: int) -> None:
        if self.queue and self.queue[-1][0] is None:
            self.queue.pop()          # the later look sees all the earlier one would have
        self.queue.append((None, v))

    def _work(self, done: bool) -> list[Gesture]:
        parser = self.parser
        before = len(parser.committed)
        start = parser.work
        added = False
        while self.queue and (done or parser.work - start < self.WORK_PER_POINT):
            c, arg = self.queue.popleft()
            if c is None:
                parser.certain_at(int(arg))
            else:
                parser.add(c, at_end=bool(arg))
                added = True
        if done:
            found = parser.finish()
        elif added or len(parser.committed) > before:
            found = parser.certain()         # (the same state again would agree alike)
        else:
            found = parser.committed
        fresh = found[len(self.readings):]
        self.readings += fresh
        out = [self._gesture(r) for r in fresh if r.cls != NONE]
        self.gestures += out
        return out

    def likely(self, now_s: float | None = None) -> list[Gesture]:
        """The gestures after the committed ones that the parse's likely reading holds
        (SpanParser.likely), for the live reader (pipeline.StrokeReader): read to the
        newest boundary known, final or not yet (a footfall the rough segmenter has
        seen, a tested candidate its open turn holds back, one waiting in the queue, and
        a pen rest once now_s, the pen's stroke time, is pause_s past the sample before
        the last: sample L - 1 is then a rest's candidate, the pen's next sample coming
        later still). The same list until one of those changes; nothing here changes
        what is committed."""
        parser, stream = self.parser, self.stream
        if stream.finished:
            return []
        finder, pre, rough = stream.finder, stream.pre, stream.finder.rough
        more = [(c.index, c.flags) for c, _ in self.queue if c is not None]
        if now_s is not None:
            more += self._rests(now_s)
        held = finder.held
        # what the boundaries below are made of: most points change none of it
        state = (len(parser.cands), len(parser.committed), parser.floor, tuple(more),
                 None if held is None else (held.index, held.flags), tuple(finder.pending),
                 tuple(finder.turns.items()), pre.n, rough.direction, rough.extreme,
                 len(finder.lows), len(finder.highs))
        if self._ends is None or self._ends[0] != state:
            newest = parser.cands[-1].index if parser.cands else -1
            ends = finder.provisional(pre, max(newest, 0) + MERGE, more)
            # it closes at the newest boundary on the ground (_in_the_air)
            while ends and self._in_the_air(ends[-1].index):
                ends.pop()
            close = None
            if not ends:
                close = len(parser.cands) - 1
                while close > parser.floor and self._in_the_air(parser.cands[close].index):
                    close -= 1
            self._ends = (state, ends, close)
        _, ends, close = self._ends
        key = (len(parser.cands), len(parser.committed), close,
               tuple((c.index, c.flags) for c in ends))
        if self._likely is None or self._likely[0] != key:
            readings, part = parser.likely(ends, close)
            spans = [(self.parser.cands[r.i].index, self.parser.cands[r.j].index, r.cls,
                      r.loops) for r in readings]
            spans += [(p.a, p.b, p.cls, p.loops) for p in part]
            out = [self._gesture_to(*s) for s in spans if s[2] != NONE]
            last = next((s for s in reversed(spans) if s[2] != NONE), None)
            self._likely = (key, out, last[1] if last else -1)
        _, out, end = self._likely
        self.likely_hold = None
        if out and out[-1].kind == "arc" and self._went_back(end, out[-1].direction):
            self.likely_hold = out[-1].end
        return out

    def _went_back(self, b: int, direction: str) -> bool:
        """Has the pen gone back (against `direction`, by more than the tremor band)
        since sample b? An arc may be a down-loop's first half until the pen heads on
        (SPEC 4: an arc is held back until a down-loop is ruled out): the loop goes back
        under it from there, where a next step or a line heads on."""
        pre = self.stream.pre
        back = pre.cum_dx_neg if direction == "right" else pre.cum_dx_pos
        return back[pre.n - 1] - back[b] > self.params.vertical_hysteresis_px

    def _rests(self, now_s: float) -> list[tuple[int, int]]:
        """The pen rests among the samples not yet tested (CandidateFinder._test's test,
        the next samples' times, where they are still to come, at least now_s: the pen
        is still where the last one is)."""
        ts, pause = self.track.ts, self.params.pause_s
        last = min(len(ts), self.stream.pre.n) - 1
        first = max(self.stream.finder.scanned, 1)
        if first >= last or not now_s - ts[first] > pause:
            return []                         # (the times only grow: no rest at all)
        key = (first, last)
        if self._rests_known is None or self._rests_known[0] != key:
            self._rests_known = (key, [(k, REST) for k in range(first, last - 1)
                                       if ts[k + 2] - ts[k] > pause])
        out = list(self._rests_known[1])      # (those with both next samples: fixed)
        for k in range(max(first, last - 1), last):
            if now_s - ts[k] > pause:
                out.append((k, REST))
        return out

    def _in_the_air(self, k: int) -> bool:
        """Is sample k in the air: on the pen's way down to a low it has gone on to
        (above that low by more than the point filter's jitter), or on its way up from
        a low (above it by more than the rough segmenter's tremor band,
        vertical_hysteresis_px: a line's corner where the pen rises, a rest beside its
        low, lie within it)? Judged in the rough segmenter's newest climb and fall;
        boundaries before them are a doodle's that is over. A doodle ends on the ground
        (SPEC 5), so the likely reading does not close in the air: the pen went on
        down, or is drawing the next doodle's climb."""
        finder = self.stream.finder
        rough, y, p = finder.rough, self.stream.pre.y, self.params
        lows, highs = finder.lows, finder.highs
        if rough.direction == 0:
            return False
        if rough.direction < 0:               # falling from highs[-1] to its running low
            top = highs[-1] if highs else -1
            if k > top:
                low = rough.extreme
                band = p.vertical_hysteresis_px if k > low else p.min_point_distance_px
                return y[k] > y[low] + band
            low = lows[-1] if lows and lows[-1] < top else 0
            return k > low and y[k] > y[low] + p.vertical_hysteresis_px
        low = lows[-1] if lows else 0         # climbing from its last low
        if k > low:
            return y[k] > y[low] + p.vertical_hysteresis_px
        top = highs[-1] if highs and highs[-1] < low else -1
        return k > top and y[k] > y[low] + p.min_point_distance_px

    def _gesture_to(self, a: int, b: int, cls: int, loops: int) -> Gesture:
        """A gesture of class cls from sample a to sample b."""
        pre = self.stream.pre
        direction = "right" if pre.x[b] >= pre.x[a] else "left"
        raw = self.track.raw
        return Gesture(CLASSES[cls], direction, loops if cls in LOOP_INDEX else 0,
                       raw[a], raw[b])

    def _gesture(self, r: Reading) -> Gesture:
        a = self.parser.cands[r.i].index
        b = self.parser.cands[r.j].index
        pre = self.stream.pre
        direction = "right" if pre.x[b] >= pre.x[a] else "left"
        raw = self.track.raw
        return Gesture(CLASSES[r.cls], direction, r.loops if r.cls in LOOP_INDEX else 0,
                       raw[a], raw[b])


def parse_stroke(points: Iterable[Sequence[float]], params: SketchParams,
                 model: SpanModel, margin: float | None) -> list[Gesture]:
    """Batch form: the same decoder run over every point, then pen-up (margin None: the
    exact best reading, committing nothing early)."""
    an = ParseAnalyzer(params, model, margin)
    out: list[Gesture] = []
    for p in points:
        out += an.add(float(p[0]), float(p[1]), float(p[2]))
    return out + an.finish()
