"""One call from strokes to tokens, gestures and motions (what `main.py analyze` prints).

Each stroke is analysed on its own (a child draws one stroke at a time); motion parsing
runs over the strokes in order, so the character's state (feet apart after a step) carries
from one stroke to the next.
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import Config, default_config
from doodles.motion.doodle import stroke_arrays
from doodles.motion.parse import ParseState, parse_motions
from doodles.motion.types import Motion
from doodles.sketch.analyzer import Analyzer, ParsedStroke, RulesAnalyzer, analyze_stroke
from doodles.sketch.clock import PenClock, session_strokes
from doodles.sketch.grammar import Next
from doodles.sketch.types import Gesture, Token
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Analysis:
    tokens: tuple[tuple[Token, ...], ...]     # per stroke
    gestures: tuple[Gesture, ...]             # all strokes, in order (Gesture.stroke says which)
    motions: tuple[Motion, ...]
    # per motion: the pen time (its stroke's own clock, s) at which the live reading handed
    # the right motion to the character (issue 14: the likely move's time when it turned
    # out right, or when the first version of a line that grew into it was, else the
    # switch's), when asked for (analyze(..., live=True))
    committed_at: tuple[float | None, ...] = ()

    def to_json(self) -> dict:
        motions = [m.to_json() for m in self.motions]
        for m, t in zip(motions, self.committed_at):
            m["committed_at"] = None if t is None else round(t, 4)
        return {"tokens": "".join(t.kind for stroke in self.tokens for t in stroke),
                "gestures": [g.to_json() for g in self.gestures],
                "motions": motions}


# The likely move (issue 14 item 4; thesis 4.2.6: a controller may be recognised before the
# one before it has been performed, and ARC-LINE-ARC may turn out to be no moonwalk after
# all). While the certain reading waits (an arc that may still become a loop, a step that
# may still start a moonwalk), the stroke so far is read as if the pen lifted where its
# last closed piece ends (RulesAnalyzer.likely; the parse analyser's as if the stroke
# ended at its newest boundary on the ground, final or not: ParseAnalyzer.likely), then
# parse_motions with done=True, and a
# motion of that reading is handed to the character once its doodle has been over for
# LIKELY_AFTER_S of pen time. Sooner, and most certain readings would not have come yet:
# more likely moves would turn out wrong and have to be switched; later, and the delay
# is that much longer for every motion that waits. Most certain readings come within
# 0.1-0.25 s (the next piece's turn), so this only hands over what would otherwise have
# waited longer.
LIKELY_AFTER_S = 0.15
# ... and only once its last doodle is back on the ground (within this of it, px): a doodle
# starts and ends on the ground (SPEC 5; over the corpora 99 % of gestures end within
# 10 px of it), so one that ends higher up is only the first piece of a longer one (the
# climb of a stiff step, a stomp or a jump read as a line, the first turn of a loop)
LIKELY_GROUND_PX = 12.0
# The pen resting or dragging on the ground after a doodle closes no rough segment, so the
# doodle's last piece stays open, and a line along the ground closes only at the pen's
# next turn up (issue 14: most of the latency tail). So the likely reading also closes the
# open segment (StrokeReader._open_to): where the pen is once it has rested there for
# LIKELY_AFTER_S (a shuffle's step before a pause; a pen held still may send no points,
# StrokeReader.wait); where the pen is, every corner arm (corner_d_max_px) of path, once
# the open segment has gone a corner arm along the ground (a line: its end is the corner
# where the pen rises into the next doodle, seen once that corner's arms are drawn, so
# reading more often finds nothing new; a doodle ending where it was cut is not offered,
# the pen is still on it); else at a fall's lowest point once that has been the lowest
# for LIKELY_AFTER_S (where the pen's next turn up would close it). Each again only when
# that point changes, for an open segment of at most LIKELY_OPEN_SAMPLES resampled
# samples (its cost: that length), and along the ground not where a new reading could
# hand nothing new over (StrokeReader._arm_cut: once the pen has climbed clear of every
# corner on the ground; while it drags on along the line it was read to, until
# LIKELY_AFTER_S later or a move is to be handed over).
LIKELY_OPEN_SAMPLES = 600
# The app asks the reader every frame whether a pen that sends no points has rested long
# enough (StrokeReader.wait); commit_times does the same between points, at the app's
# 60 fps, for as long as the pen clock counts a rest (pause_s + rest_max_s)
LIVE_FRAME_S = 1.0 / 60.0


class Handed(list):
    """The motions one call hands to the character (a list, in order), after it takes back
    the last `withdrawn` motions it was handed before: likely moves that the certain
    reading has turned out otherwise (StrokeReader). A plain list withdraws nothing.
    grown: the first motion is the first one taken back drawn further (a Growth: the
    character goes on with it from where it is, Timeline.withdraw)."""

    def __init__(self, motions=(), withdrawn: int = 0, grown: bool = False) -> None:
        super().__init__(motions)
        self.withdrawn = withdrawn
        self.grown = grown


@dataclass(frozen=True)
class Switch:
    """A likely move taken back: the motions withdrawn (the wrong one and any after it),
    the motion handed instead (None: at pen-up the stroke had no more motions), when the
    wrong one was handed and when the switch came (pen time)."""

    wrong: tuple[Motion, ...]
    right: Motion | None
    handed_at: float
    at: float


@dataclass(frozen=True)
class Growth:
    """A likely move handed on as the same move drawn further (grows): the version the
    character had, the longer one handed instead, when the first was handed and when the
    longer one came (pen time), and how many likely moves after it were taken back."""

    short: Motion
    long: Motion
    handed_at: float
    at: float
    dropped: int = 0


def grows(short: Motion, long: Motion, jitter_px: float) -> bool:
    """Is `long` the move `short` is, drawn on further? A line along the ground ends only
    where the pen leaves it (its next turn up, a pause), so the move it makes is handed
    over before its end is known: the same kind, direction, start and doodles, only the
    last doodle, a line, ending later (thesis 4.3.2: the time drawn is the time moved; the
    longer line is the same shuffle or slide lasting longer) and never behind where the
    shorter one ended (by more than jitter_px, the point filter's jitter): the character
    is never taken back over ground it has covered."""
    if (short.kind != long.kind or short.direction != long.direction
            or short.start != long.start or short.start_time != long.start_time
            or len(short.gestures) != len(long.gestures)
            or short.gestures[:-1] != long.gestures[:-1]):
        return False
    a, b = short.gestures[-1], long.gestures[-1]
    if a.kind != "line" or b.kind != "line" or a.start != b.start or b.end < a.end:
        return False
    ahead = (long.end[0] - short.end[0]) * (1.0 if long.direction == "right" else -1.0)
    return ahead >= -jitter_px and long.end_time >= short.end_time


class StrokeReader:
    """One stroke read live, point by point, as the app reads it: gestures from the
    incremental analyser as soon as they are certain, parsed into motions at once with the
    batch pipeline's hold-back rules (parse_motions with done=False), told what the next
    gesture can still be (the rules analyser's next_gestures) so a step need not wait for a
    moonwalk's line that can no longer come.

    While the certain reading waits, the likely one (LIKELY_AFTER_S) hands the character
    the move it most probably is; the certain motion (or a newer likely one) then either is
    that move (nothing changes), is that move drawn further (a line read longer: a Growth,
    the character goes on with it) or replaces it (a Switch). `motions` are the certain
    motions (the batch reading's), `handed` what the character holds of this stroke now,
    `committed_at` for each certain motion the pen time at which its move was handed over
    (the right one, or the first version of a line that grew into it), `exact_at` when
    that exact motion was."""

    def __init__(self, index: int, state: ParseState, config: Config,
                 likely_after_s: float | None = LIKELY_AFTER_S) -> None:
        self.index = index
        self.state = state
        state.new_stroke()
        self.analyzer = Analyzer(config.sketch)
        self.points: list[tuple[float, float, float]] = []
        self.gestures: list[Gesture] = []
        self.motions: list[Motion] = []
        self.handed: list[Motion] = []
        self.handed_at: list[float] = []
        self.committed_at: list[float] = []
        self.switched: list[bool] = []       # per certain motion: handed at a switch?
        self.switches: list[Switch] = []
        self.growths: list[Growth] = []
        self.exact_at: list[float] = []      # per certain motion: when that exact one came
        self._first_at: list[float] = []     # per motion handed: when its move began (the
                                             # first version of a move that grew)
        self._jitter_px = config.sketch.min_point_distance_px
        self._by_switch: list[bool] = []     # per motion handed: ... at a switch?
        self.likely_after_s = likely_after_s
        self._clock = PenClock(config.sketch)
        self._start: float | None = None
        self._pending: list[Gesture] = []
        self._next: Next | None = None
        self._likely_key: tuple | None = None
        self._likely: list[Motion] = []
        self._reading: list[Gesture] = []       # the analyser's likely gestures, and
        self._read_key: tuple | None = None     # when they were read
        self._read_open = False                 # ... with the open fall closed
        self._ground_from = -1                  # the open segment's samples on the
        self._ground_seen = 0                   # ground (_ground_since)
        self._ground: tuple[int, int] | None = None
        self._aloft = -1                        # ... and the last one off it
        self._arm_read: tuple[int, int, bool, float] | None = None   # the last reading
                                                # along the ground (_arm_cut) ...
        self._stale = False                     # ... put off since
        self._fresh = False                     # ... not to be put off now (_offer)
        self._cut_raw: int | None = None         # a raw point the likely reading cut at
        self._cut_lines = False                  # ... only lines ending there cut off
        self._arr = np.zeros((64, 4))            # x, y, t and t on the motions' clock
        self._doodles: dict = {}                 # ... and the doodles read of them

    def add(self, x: float, y: float, t: float) -> tuple[list[Gesture], Handed]:
        if self.points and t < self.points[-1][2]:
            t = self.points[-1][2]  # a clock never runs backwards inside a stroke
        self.points.append((x, y, t))
        now = self._keep(x, y, t)
        builder = getattr(self.analyzer, "builder", None)
        closed = builder.closed if builder is not None else None
        new = self.analyzer.add(x, y, t)
        # what the next gesture can still be (the rules analyser says; None: anything):
        # when it narrows, a motion waiting for a longer pattern may be certain now
        ahead = getattr(self.analyzer, "next_gestures", None)
        narrowed, self._next = ahead != self._next, ahead
        found, made = self._take(new, done=False, again=narrowed)
        handed = self._hand(made, t)
        if not (found or made or (builder is not None and builder.closed != closed)):
            self._offer(handed, t, now)   # (a point the analyser closed a segment at, or
        return found, handed              # that made certain moves, had its work: next)

    def wait(self, t: float) -> Handed:
        """No new point by pen time t, the pen still down (the app asks every frame): a
        pen held still may report nothing at all (a mouse), and it is resting all the same,
        so the likely reading may hand over the move its rest ends. Only likely moves come
        of this (the certain reading is the points'); nothing is kept."""
        out = Handed()
        analyzer = self.analyzer
        done = (analyzer.stream.finished if isinstance(analyzer, ParsedStroke)
                else analyzer.builder.done)
        if (self.likely_after_s is None or not self.points or not t > self.points[-1][2]
                or done):
            return out
        now = (self._start or 0.0) + copy.copy(self._clock)(t)   # (the clock unmoved)
        self._offer(out, t, now)
        return out

    def _keep(self, x: float, y: float, t: float) -> float:
        """Keep the point in the arrays parse_motions reads (grown by doubling, so a
        point costs O(1)), with its time on the motions' clock (sketch/clock.py clocked:
        the stroke's first finite time plus the pen clock's); that time."""
        n = len(self.points)
        if n > len(self._arr):
            grown = np.zeros((2 * len(self._arr), 4))
            grown[:len(self._arr)] = self._arr
            self._arr = grown
        if self._start is None and math.isfinite(t):
            self._start = t
            self._arr[:n - 1, 3] = t            # points before it had no time: its own
            self._doodles.clear()               # (so doodles read before are not)
        now = (self._start or 0.0) + self._clock(t)
        self._arr[n - 1] = (x, y, t, now)
        return now

    def _arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        arr = self._arr[:len(self.points)]
        return arr[:, 0], arr[:, 1], arr[:, 3]

    def finish(self) -> tuple[list[Gesture], Handed]:
        self._next = None
        found, made = self._take(self.analyzer.finish(), done=True)
        t = self.points[-1][2] if self.points else 0.0
        handed = self._hand(made, t)
        extra = len(self.handed) - len(self.motions)
        if extra:                    # likely moves the whole stroke does not have
            assert not handed, "withdrawals come before what is handed"
            self.switches.append(Switch(tuple(self.handed[len(self.motions):]), None,
                                        self.handed_at[len(self.motions)], t))
            self._drop(len(self.motions))
            handed.withdrawn += extra
        return found, handed

    def _hand(self, made: list[Motion], t: float) -> Handed:
        """Certain motions, against what the character was handed: the same likely move
        stays (handed when it was), a different one is withdrawn with all after it."""
        out = Handed()
        for motion in made:
            k = len(self.committed_at)
            if k < len(self.handed) and self.handed[k] == motion:
                self.committed_at.append(self._first_at[k])
                self.exact_at.append(self.handed_at[k])
                self.switched.append(self._by_switch[k])
                continue
            first = None
            if k < len(self.handed):
                first = self._replace(out, k, motion, t)
            self._give(out, motion, t, first)
            self.committed_at.append(t if first is None else first)
            self.exact_at.append(t)
            self.switched.append(out.withdrawn > 0 and first is None)
        return out

    def _replace(self, out: Handed, k: int, motion: Motion, t: float) -> float | None:
        """Take back the k-th motion handed and all after it for `motion`: a Growth when
        motion is the same move drawn further (then when that move began), else a
        Switch (None)."""
        first = None
        if grows(self.handed[k], motion, self._jitter_px):
            first = self._first_at[k]
            self.growths.append(Growth(self.handed[k], motion, self.handed_at[k], t,
                                       len(self.handed) - k - 1))
            out.grown = True
        else:
            self.switches.append(Switch(tuple(self.handed[k:]), motion,
                                        self.handed_at[k], t))
        out.withdrawn += len(self.handed) - k
        self._drop(k)
        return first

    def _drop(self, k: int) -> None:
        del self.handed[k:], self.handed_at[k:], self._by_switch[k:], self._first_at[k:]

    def _offer(self, out: Handed, t: float, now: float) -> None:
        """Hand over the likely reading's next moves whose doodles have been over for
        likely_after_s (now: the motions' clock) and are back on the ground. Where the
        likely reading has changed its mind about a likely move handed before, that move
        (and all after it) is switched for the new one as soon as the new one may be
        offered; until then the character keeps the old one."""
        if self.likely_after_s is None:
            return
        done = len(self.committed_at)
        tentative = self.handed[done:]
        same, ready = self._ready(tentative, now, t)
        if ready and self._stale:      # a reading along the ground put off (_arm_cut):
            self._fresh = True         # what is handed over is read where the pen is now
            same, ready = self._ready(tentative, now, t)
            self._fresh = False
        if same < len(tentative):
            if not ready:
                return               # the old likely move stays until a new one is ready
            if out:
                return               # (certain motions handed this call: next time)
            first = self._replace(out, done + same, ready[0], t)
            self._give(out, ready[0], t, first)
            ready = ready[1:]
        for motion in ready:
            self._give(out, motion, t)

    def _ready(self, tentative: list[Motion], now: float, t: float
               ) -> tuple[int, list[Motion]]:
        """How many of the likely moves handed over the likely reading still has, and
        its next moves that may be offered now."""
        likely = self._likely_motions(now, t)
        same = next((k for k, (a, b) in enumerate(zip(tentative, likely)) if a != b),
                    min(len(tentative), len(likely)))
        return same, list(itertools.takewhile(self._may_offer(now), likely[same:]))

    def _give(self, out: Handed, motion: Motion, t: float, first: float | None = None
              ) -> None:
        """Hand a motion over at t (first: when the move it grew from began)."""
        self.handed.append(motion)
        self.handed_at.append(t)
        self._first_at.append(t if first is None else first)
        self._by_switch.append(out.withdrawn > 0 and first is None)
        out.append(motion)

    def _may_offer(self, now: float):
        after = self.likely_after_s
        assert after is not None                 # (only asked with likely moves on)

        def ok(motion: Motion) -> bool:
            last = motion.gestures[-1]
            if (self._cut_raw is not None and last.end >= self._cut_raw
                    and (last.kind == "line" or not self._cut_lines)):
                return False
            return now >= motion.end_time + after and self._landed(motion)
        return ok

    def _landed(self, motion: Motion) -> bool:
        """Does the motion's last doodle end on the ground (LIKELY_GROUND_PX)?"""
        x, y, _ = self.points[motion.gestures[-1].end]
        return self.state.scene.ground_at(x) - y <= LIKELY_GROUND_PX

    def _likely_gestures(self, t: float, now: float) -> list[Gesture]:
        """The analyser's likely reading at pen time t (now on the motions' clock): the
        rules analyser's read again when a rough segment closes or a gesture is
        committed, and with the open segment closed where _open_to says
        (LIKELY_OPEN_SAMPLES); the parse analyser's to its newest boundary, final or not
        (ParseAnalyzer.likely, told the pen's stroke time for its rests)."""
        analyzer = self.analyzer
        if isinstance(analyzer, ParsedStroke):
            gestures = analyzer.likely(now - (self._start or 0.0))
            # (an arc that may be a down-loop's first half: not offered, not taken back)
            self._cut_raw, self._cut_lines = analyzer.likely_hold, False
            return gestures
        reading = analyzer.likely
        builder = analyzer.builder
        key = (builder.closed, len(self.gestures))
        x, y, _ = self.points[-1]
        track = builder.track
        wait = self.likely_after_s
        assert wait is not None
        open_to, cut = None, False
        if 0 < builder.open_length() <= LIKELY_OPEN_SAMPLES:
            open_to, cut = self._open_to(x, y, t, wait)
        # a doodle the reading cuts off where the pen still goes on is not over: any
        # doodle at an open segment cut where the pen drags or climbs on, and a line at
        # the last closed piece's end while the pen is still on the ground (it may go on)
        self._cut_raw, self._cut_lines = None, False
        if cut and open_to is not None:
            self._cut_raw = track.raw[open_to]
        elif open_to is None and self.state.scene.ground_at(x) - y <= LIKELY_GROUND_PX:
            self._cut_raw, self._cut_lines = track.raw[builder.seg_start], True
        if open_to is not None:   # (the analyser keeps it until that sample changes)
            self._reading = reading(open_to=open_to)
        elif key != self._read_key or self._read_open:
            self._reading = reading()      # (the same list until a segment closes)
        self._read_key, self._read_open = key, open_to is not None
        if not cut:
            self._arm_read, self._stale = None, False
        elif not self._stale and open_to is not None and self._cut_raw is not None:
            last_g = self._reading[-1] if self._reading else None   # (read to the cut:
            on_line = (last_g is not None and last_g.kind == "line"  # a line still drawn)
                       and last_g.end >= self._cut_raw)
            self._arm_read = (builder.seg_start, open_to, on_line, t)
        return self._reading

    def _open_to(self, x: float, y: float, t: float, wait: float) -> tuple[int | None, bool]:
        """Where the likely reading closes the pen's open rough segment (None: it does
        not), and whether that cuts off a doodle the pen is still drawing: resting on the
        ground, where the pen is; after a line along the ground (the open segment on the
        ground for a corner arm's length), where the pen is, every corner arm's length of
        path (a corner is seen once its arms are drawn: reading more often finds none),
        whether the pen still drags or rises into the next doodle (the line's end is the
        corner there); else, falling to the ground, at the fall's low point."""
        assert isinstance(self.analyzer, RulesAnalyzer)   # (the one with a likely reading)
        builder = self.analyzer.builder
        track, rough = builder.track, builder.rough
        last = len(track) - 1
        p = self.analyzer.params
        arm = max(1, int(round(p.corner_d_max_px / p.resample_spacing_px)))
        on_ground = self.state.scene.ground_at(x) - y <= LIKELY_GROUND_PX
        if on_ground and t - track.ts[-1] >= wait:   # resting on the ground: all of it
            return last, False
        ground = self._ground_since(builder.seg_start)
        if ground is not None and ground[1] - ground[0] >= arm:
            return self._arm_cut(builder.seg_start, last, arm, ground[1], t), True
        if on_ground and rough.direction < 0 and t - track.ts[rough.extreme] >= wait:
            return rough.extreme, False         # a fall down to the ground: to its low
        return None, False

    def _arm_cut(self, start: int, last: int, arm: int, ground_last: int, t: float) -> int:
        """Where a reading along the ground cuts the open segment (from `start`; the pen at
        sample `last`, its last sample on the ground `ground_last`, pen time t): every
        corner arm of path, but not again (the last reading's cut again: the analyser
        keeps that reading) where a new one could hand nothing new over:
        - the pen has climbed three of the widest corner arms (corners.py: the bend at 3d
          beside the bend at d, thesis 4.2.3) past its last sample on the ground: every
          corner on the ground, where a doodle can end (LIKELY_GROUND_PX), was seen with
          all its arms by that reading, and a doodle ending up in the air is not offered;
        - the pen has dragged on along the ground since a reading whose last doodle is a
          line running to where it cut: read again, that line is only longer (and not
          offered, the pen is still on it), until something in it can have changed: a
          rest within the line (a shuffle's step, at least pause_s), or the doodles
          before it refined as the segment grows (corner arms grow with its length), so
          again LIKELY_AFTER_S after the last reading, and at once before a move of the
          reading put off is handed over (_offer: it is read where the pen is now).
        What was read every corner arm (ten samples) is then read about once a climb and
        once every LIKELY_AFTER_S of a drag (issue 14 Deliver 6: bounded work a point)."""
        cut = start + (last - start) // arm * arm
        self._stale = False
        prev = self._arm_read
        if prev is None or prev[0] != start or cut == prev[1] or self._fresh:
            return cut
        _, before, on_line, read_at = prev
        p = self.analyzer.params
        k_max = max(arm, int(round(p.corner_d_max_ratio * (before - start))))
        assert self.likely_after_s is not None
        if (ground_last + 3 * k_max <= before
                or (on_line and self._aloft <= before
                    and t - read_at < self.likely_after_s)):
            self._stale = True
            return before
        return cut

    def _ground_since(self, start: int) -> tuple[int, int] | None:
        """The first and last samples from `start` on within LIKELY_GROUND_PX of the
        ground (None: none), kept up to date sample by sample (O(1) a sample)."""
        assert isinstance(self.analyzer, RulesAnalyzer)
        track = self.analyzer.builder.track
        if self._ground_from != start:
            self._ground_from, self._ground_seen, self._ground = start, start, None
            self._aloft = -1
        ground_at = self.state.scene.ground_at
        for i in range(self._ground_seen, len(track)):
            if ground_at(track.xs[i]) + track.ys[i] <= LIKELY_GROUND_PX:   # (ys: y up)
                self._ground = (i, i) if self._ground is None else (self._ground[0], i)
            else:
                self._aloft = i
        self._ground_seen = len(track)
        return self._ground

    def _likely_motions(self, now: float, t: float) -> list[Motion]:
        """The motions after the certain ones, if the pen lifted now (worked out again
        only when the analyser's likely reading or the certain reading changes: a reading
        along the ground read again often finds the same gestures, and then the same
        motions: parse_motions reads nothing else that can change, the points being
        kept as they came and the parse state only moving with the certain motions)."""
        gestures = self._likely_gestures(t, now)
        key = (len(self.gestures), len(self.motions), self._start is None)
        if self._likely_key is not None and self._likely_key[1] == key and (
                self._likely_key[0] is gestures or self._likely_key[0] == gestures):
            self._likely_key = (gestures, key)
            return self._likely
        mine = [dataclasses.replace(g, stroke=self.index) for g in gestures]
        self._likely = []
        if self._pending or mine:
            self._likely, _ = parse_motions(self._pending + mine, *self._arrays(),
                                            dataclasses.replace(self.state), done=True,
                                            on_clock=True, doodles_of=self._doodles)
        self._likely_key = (gestures, key)
        return self._likely

    def _take(self, new: list[Gesture], done: bool,
              again: bool = False) -> tuple[list[Gesture], list[Motion]]:
        if not new and not ((done or again) and self._pending):
            return [], []
        mine = [dataclasses.replace(g, stroke=self.index) for g in new]
        self.gestures += mine
        self._pending += mine
        motions, used = parse_motions(self._pending, *self._arrays(), self.state,
                                      done=done, ahead=self._next, on_clock=True,
                                      doodles_of=self._doodles)
        self._pending = self._pending[used:]
        self.motions += motions
        return mine, motions


def commit_times(strokes: Sequence[Sequence[Sequence[float]]], scene: Scene,
                 config: Config, gestures: dict[tuple[int, int, int], float] | None = None,
                 switches: list[Switch] | None = None,
                 likely_after_s: float | None = LIKELY_AFTER_S,
                 switched: list[bool] | None = None,
                 growths: list[Growth] | None = None,
                 exact: list[float] | None = None,
                 ) -> list[tuple[Motion, float]]:
    """Each motion the live reading gives (the certain ones: the batch reading's), with the
    pen time at which the right motion was handed to the character: the likely move's
    when it turned out right, else when the certain reading came (the time of the point
    that made it certain; pen-up's for those certain only then).

    gestures: if given, filled with the pen time at which the analyser handed over each
    gesture, by (stroke, start, end) (bench/latency.py: how much of a motion's delay is
    the analyser's and how much the motion parser's). switches: if given, filled with
    every likely move taken back; switched: with, per motion, whether the right one was
    handed over at a switch. growths: with every likely move handed on as the same move
    drawn further (a line's shuffle or slide: its time is when the first version was
    handed, the move's start); exact: with, per motion, when that exact motion was handed
    (after its last growth). likely_after_s: None reads without likely moves."""
    state = ParseState(scene, config.motion, clock=config.sketch)
    out: list[tuple[Motion, float]] = []
    seen = {} if gestures is None else gestures
    for n, stroke in enumerate(session_strokes(strokes, config.sketch)):
        reader = StrokeReader(n, state, config, likely_after_s)
        t = 0.0
        rest_s = config.sketch.pause_s + config.sketch.rest_max_s
        for k, (x, y, t) in enumerate(stroke):
            if k and likely_after_s is not None:      # the frames with no point
                before = stroke[k - 1][2]
                frames = int(min(t - before, rest_s) / LIVE_FRAME_S) if t > before else 0
                for f in range(1, frames + 1):
                    if before + f * LIVE_FRAME_S < t:
                        reader.wait(before + f * LIVE_FRAME_S)
            found, _ = reader.add(x, y, t)
            seen.update(((g.stroke, g.start, g.end), t) for g in found)
        found, _ = reader.finish()
        seen.update(((g.stroke, g.start, g.end), t) for g in found)
        assert reader.handed == reader.motions
        out += list(zip(reader.motions, reader.committed_at, strict=True))
        if switches is not None:
            switches += reader.switches
        if switched is not None:
            switched += reader.switched
        if growths is not None:
            growths += reader.growths
        if exact is not None:
            exact += reader.exact_at
    return out


def analyze(strokes: Sequence[Sequence[Sequence[float]]], scene: Scene,
            config: Config | None = None, live: bool = False) -> Analysis:
    """Analyse each stroke (points [x, y, t], screen px, y down) and parse the motions.

    live: also read the strokes point by point, as the app does, and say when each motion
    was handed to the character (Analysis.committed_at; None where the live reading made
    a different motion, which the property tests rule out)."""
    config = config or default_config()
    state = ParseState(scene, config.motion, clock=config.sketch)
    tokens, gestures, motions = [], [], []
    # one timeline, long rests bounded (a loaded session already is: this changes nothing)
    for n, stroke in enumerate(session_strokes(strokes, config.sketch)):
        found = analyze_stroke(stroke, config.sketch)
        tokens.append(found.tokens)
        mine = [dataclasses.replace(g, stroke=n) for g in found.gestures]
        gestures += mine
        xs, ys, ts = stroke_arrays(stroke)
        state.new_stroke()
        made, _ = parse_motions(mine, xs, ys, ts, state, done=True)
        motions += made
    committed: list[float | None] = []
    if live:
        timed = commit_times(strokes, scene, config)
        committed = [timed[k][1] if k < len(timed) and timed[k][0] == m else None
                     for k, m in enumerate(motions)]
    return Analysis(tuple(tokens), tuple(gestures), tuple(motions), tuple(committed))
