"""Tokens to gestures (thesis 4.2.5): a registry of gesture matchers and the parser.

Each gesture is a plugin registered with @gesture(name); registration order is priority
(thesis: "defined implicitly by the order in which they are added"). The parser takes the
longest match at the current token, then the earliest registered. It commits a gesture
only when no gesture could still grow into a longer match with tokens yet to come, so
what it reports while the pen moves is never taken back: an arc waits until a down-loop
is ruled out (SPEC section 4), a hat until its top ends.

Directions: a drawn left-to-right arc turns clockwise (tokens a); mirrored, b. Loops turn
the other way to an arc of the same drawing direction (up-loop), or the same way with
the pen going backwards under each loop (down-loop).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from doodles.config import SketchParams
from doodles.sketch.geometry import decimate, self_intersects, signed_turning_deg
from doodles.sketch.track import PenTrack
from doodles.sketch.types import Gesture, Token


@dataclass(frozen=True)
class Context:
    track: PenTrack
    params: SketchParams

    def polyline(self, first: Token, last: Token, trim: bool = False
                 ) -> tuple[np.ndarray, np.ndarray]:
        """The pen path from first's start to last's end, thinned to linearity_step_px.

        trim: leave out end_trim_px at the stroke's own ends, where a flick of the pen can
        turn the path round in a few pixels (3 px going back would add 100 degrees).
        """
        lo, hi = first.rs_start, last.rs_end
        if trim:
            lo, hi = self.track.trimmed(lo, hi, self.params)
        return self._remember(("path", lo, hi), self._path, lo, hi)

    def _path(self, lo: int, hi: int) -> tuple[np.ndarray, np.ndarray]:
        sp = self.params.resample_spacing_px
        idx = decimate(lo, hi, max(1, int(round(self.params.linearity_step_px / sp))))
        xs, ys = self.track.xs, self.track.ys
        out = np.asarray([xs[i] for i in idx]), np.asarray([ys[i] for i in idx])
        for a in out:
            a.setflags(write=False)
        return out

    def _remember(self, key: tuple, compute: Callable, *args):
        """compute(*args), kept by key: the parse asks about the same tokens again each
        time a token comes (and the pen's samples never change once written; the
        stroke's trimmed ends are in the key, see polyline). The least recently used
        answers go."""
        cache = self.track.geo_cache
        if key in cache:
            value = cache[key] = cache.pop(key)      # the most recently used go last
            return value
        value = cache[key] = compute(*args)
        self.track.measures += 1
        self.track.work += key[2] - key[1] + 1
        if len(cache) > GEO_CACHE:
            del cache[next(iter(cache))]
        return value

    def _span(self, tokens: Sequence[Token], trim: bool) -> tuple[int, int]:
        lo, hi = tokens[0].rs_start, tokens[-1].rs_end
        return self.track.trimmed(lo, hi, self.params) if trim else (lo, hi)

    def turning(self, tokens: Sequence[Token]) -> float:
        lo, hi = self._span(tokens, trim=True)
        return self._remember(("turn", lo, hi), lambda: signed_turning_deg(
            *self.polyline(tokens[0], tokens[-1], trim=True)))

    def smooth_turning(self, tokens: Sequence[Token]) -> float:
        """Turning without cusps: how far the path curls, not how often it reverses."""
        lo, hi = self._span(tokens, trim=True)
        return self._remember(("smooth", lo, hi), lambda: signed_turning_deg(
            *self.polyline(tokens[0], tokens[-1], trim=True), cusp_deg=self.params.cusp_deg))

    def crosses(self, tokens: Sequence[Token]) -> bool:
        lo, hi = self._span(tokens, trim=False)
        return self._remember(("cross", lo, hi), lambda: self_intersects(
            *self.polyline(tokens[0], tokens[-1])))

    def corner(self, i: int, arm_px: float, lo: int, hi: int) -> float:
        """The bend at sample i between arms arm_px long (clamped to [lo, hi])."""
        k = max(1, int(round(arm_px / self.params.resample_spacing_px)))
        return _bend(self.track, i, k, lo, hi)

    def tip(self, before: Token, after: Token) -> tuple[float, float]:
        """How a climb and a fall meet: (bend within short arms, bend within long arms).

        The arms are spike_tip_arm_px (or spike_tip_arm_ratio of the shorter side) and five
        times that, from the highest point between the two tokens (a dropped hook may lie
        there). A point has most of its bend within the short arms; a round top's bend
        grows with the arms (as in corners.py).
        """
        sp = self.params.resample_spacing_px
        ys = self.track.ys
        j = max(range(before.rs_end, after.rs_start + 1), key=lambda i: ys[i])
        # where the pen was sampled sparsely (fast, at 60 Hz) its tip was cut by a chord:
        # look at it no closer than the input's own steps there
        gap = max(self.track.gap[max(0, j - 1):j + 2])
        arm = max(self.params.spike_tip_arm_px, gap,
                  self.params.spike_tip_arm_ratio * min(before.length_px, after.length_px))
        k = max(1, int(round(arm / sp)))
        small = _bend(self.track, j, k, before.rs_start, after.rs_end)
        wide = _bend(self.track, j, 5 * k, before.rs_start, after.rs_end)
        return small, wide


    def flat_share(self, tokens: Sequence[Token], heading_deg: float) -> tuple[float, float]:
        """The longest stretch going straight along heading_deg (within flat_heading_deg),
        as a share of the tokens' whole path (a drag along the ground, not a curl), and
        the stretch's mean height."""
        lo, hi = self._span(tokens, trim=False)
        return self._remember(("flat", lo, hi, heading_deg), self._flat_share, tokens,
                              heading_deg)

    def _flat_share(self, tokens: Sequence[Token], heading_deg: float) -> tuple[float, float]:
        xs, ys = self.polyline(tokens[0], tokens[-1])
        dx, dy = np.diff(xs), np.diff(ys)
        steps = np.hypot(dx, dy)
        total = float(steps.sum())
        if total == 0:
            return 0.0, float(ys[0]) if len(ys) else 0.0
        off = np.abs((np.degrees(np.arctan2(dy, dx)) - heading_deg + 180.0) % 360.0 - 180.0)
        best = run = 0.0
        start = end = run_start = 0
        for i, (length, ok) in enumerate(zip(steps, off <= self.params.flat_heading_deg)):
            if not ok:
                run = 0.0
                continue
            if run == 0.0:
                run_start = i
            run += length
            if run > best:
                best, start, end = run, run_start, i + 1
        return best / total, float(np.mean(ys[start:end + 1]))


def _bend(track: PenTrack, j: int, k: int, lo: int, hi: int) -> float:
    a, b = max(lo, j - k), min(hi, j + k)
    ax, ay = track.xs[j] - track.xs[a], track.ys[j] - track.ys[a]
    bx, by = track.xs[b] - track.xs[j], track.ys[b] - track.ys[j]
    na, nb = math.hypot(ax, ay), math.hypot(bx, by)
    if na == 0 or nb == 0:
        return 0.0
    cos = max(-1.0, min(1.0, (ax * bx + ay * by) / (na * nb)))
    return math.degrees(math.acos(cos))


GEO_CACHE = 4096  # answers Context keeps: a 60-loop doodle's parts, a few of each

Matcher = Callable[[Sequence[Token], Context], "Gesture | None"]
Viable = Callable[[Sequence[Token], Context], bool]


@dataclass(frozen=True)
class GestureRule:
    name: str
    match: Matcher      # longest gesture starting at tokens[0] using only these tokens
    viable: Viable      # could tokens (all of them) be the start of a longer match?


REGISTRY: list[GestureRule] = []


def gesture(name: str) -> Callable[[type], type]:
    """Register a gesture plugin: a class with static match(tokens, ctx) and viable()."""
    def register(cls: type) -> type:
        if any(rule.name == name for rule in REGISTRY):
            raise ValueError(f"gesture {name!r} is registered twice")
        REGISTRY.append(GestureRule(name, cls.match, cls.viable))
        return cls
    return register


def parse(tokens: Sequence[Token], ctx: Context, done: bool, at_start: bool = True,
          stroke_tokens: int | None = None,
          rules: Sequence[GestureRule] | None = None,
          previous: Gesture | None = None) -> tuple[list[Gesture], int]:
    """Gestures that are certain from tokens[0:], and how many tokens they used up.

    With done=False (the pen is still down) it stops at the first place where a longer
    match might still come; with done=True it reads everything. at_start: tokens[0] is
    the stroke's first token; stroke_tokens: how many tokens the stroke has so far
    (default: these), which tells a lone line from a line leading in to a doodle;
    previous: the gesture found just before tokens[0], if any.
    """
    total = len(tokens) if stroke_tokens is None else stroke_tokens
    rules = REGISTRY if rules is None else rules
    out: list[Gesture] = []
    pos = 0
    while pos < len(tokens):
        rest = tokens[pos:]
        if not done and any(rule.viable(rest, ctx) for rule in rules):
            break
        best: Gesture | None = None
        for rule in rules:
            found = rule.match(rest, ctx)
            if found is not None and (best is None or len(found.tokens) > len(best.tokens)):
                best = found
        before = out[-1] if out else previous
        lead = best is not None and _lead(best, at_start and pos == 0,
                                          done and pos == len(tokens) - 1, ctx, before)
        if lead and total == 1:
            if not done:
                break              # a lead-in, or a stroke that is just this line: wait
            lead = False
        if lead:
            best = None
        if best is None and total == 1 and _sweep(rest[0], ctx):
            if not done:
                break              # a stroke that may be just this sweep: wait for pen-up
            best = make("line", "left" if rest[0].x1 < rest[0].x0 else "right", rest[:1])
        if best is None:
            pos += 1           # a token no gesture uses (a curl, a scribble): skipped
            continue
        out.append(best)
        pos += len(best.tokens)
    return out, pos


# Gestures whose match on some tokens stays a match when more tokens follow (each reads
# a fixed prefix: an arc its climb, flat tops and fall; a spike two tokens; a hat its
# sides and top). A loop's runs may still grow, so a loop match now is no such promise.
SETTLED = ("arc", "spike", "hat")

# What the next gesture can still be: (kind, direction), direction None for either way.
Next = frozenset[tuple[str, "str | None"]]


def next_gestures(rest: Sequence[Token], ctx: Context,
                  rules: Sequence[GestureRule] | None = None) -> Next | None:
    """What the next gesture can still be while the pen is down, rest being the tokens the
    parse has not used yet (issue 14: the motion parser need not wait for a moonwalk's
    line once the next gesture cannot be one); None when it may be anything.

    The parse takes the longest match at rest[0]. Once an arc, spike or hat matches rest,
    the gesture there is certain to use at least two tokens: it is no line, and nothing
    is skipped before it (which kind it becomes may still change: an arc may grow into a
    loop). A straight token long enough for a line is never skipped while the pen is down
    either: it is that line, drawn its way, or the start of a longer gesture. Anything
    else may yet be skipped, and a line come after it.
    """
    rules = REGISTRY if rules is None else rules
    if not rest:
        return None
    others = frozenset((rule.name, None) for rule in rules if rule.name != "line")
    if any(rule.name in SETTLED and rule.match(rest, ctx) is not None for rule in rules):
        return others
    line = next((found for rule in rules if rule.name == "line"
                 for found in [rule.match(rest, ctx)] if found is not None), None)
    if line is not None and len(line.tokens) == 1:
        return others | {("line", line.direction)}
    return None


def _sweep(t: Token, ctx: Context) -> bool:
    """A whole stroke that is one long, gently curving token is a swipe: a line (the real
    finger swipes of shared/data sweep corner to corner in a curve of 40-60 degrees)."""
    p = ctx.params
    return t.curved and abs(t.angle_deg) <= p.sweep_turn_max_deg and t.length_px >= p.sweep_min_px


def _lead(found: Gesture, first: bool, last: bool, ctx: Context,
          before: Gesture | None = None) -> bool:
    """A steep line down to the ground at pen-down, or up off it at pen-up, is the pen
    coming and going, not a move: the doodle starts and ends on the ground (SPEC 5).
    So is a short flat tail at pen-up after a loop: the pen running out of the loop's
    fall along the ground (a shuffle step is longer). (A stroke that is nothing but a
    line stays a line.)"""
    t = found.tokens[0]
    if found.kind != "line":
        return False
    if (last and before is not None and before.kind.endswith("loop")
            and t.length_px < ctx.params.lead_tail_max_px):
        return True
    steep = math.degrees(math.atan2(abs(t.y1 - t.y0), abs(t.x1 - t.x0)))
    if steep < ctx.params.lead_min_deg:
        return False
    return (first and t.vdir == "down") or (last and t.vdir == "up")


def make(kind: str, direction: str, tokens: Sequence[Token], loops: int = 0) -> Gesture:
    return Gesture(kind=kind, direction=direction, loops=loops, start=tokens[0].start,
                   end=tokens[-1].end, tokens=tuple(tokens))
