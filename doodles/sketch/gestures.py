"""The six gestures of SPEC section 4 (thesis 4.2.5, Figure 4.6) as grammar plugins.

Registered in priority order: down-loop, up-loop, hat, arc, spike, line.
Token letters are for left-to-right drawing; mirrored strokes swap a<->b (and e<->f),
which every rule below handles through turning senses instead of fixed letters.

Where the thesis reads letters alone, children's strokes need a little more (6.3): an
arc is judged by the turning of its whole up-down pair (a flick at its foot may curl the
other way), a spike by its pointed tip (a finger bows its sides a little), a hat by its
steep sides (an arc with a flattened top is still an arc).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from doodles.sketch import loops  # noqa: F401 - registers down-loop and up-loop first
from doodles.sketch.gesture_parts import (
    falls,
    loop_evidence,
    rises,
    travel_direction,
    up_then_down,
)
from doodles.sketch.grammar import Context, gesture, make
from doodles.sketch.types import Gesture, Token

SIDES = "efgab"     # what may climb or fall at a hat's sides (thesis: curves too)


def is_spike(up: Token, down: Token, ctx: Context) -> bool:
    """Two straight sides meeting at a point (thesis 4.2.5; the tip test is ours)."""
    if up.kind == "h" or down.kind == "h" or not (rises(up) and falls(down)):
        return False
    p = ctx.params
    most = max(up.bow, down.bow)
    if most > p.spike_bowed_side_max:
        return False
    # sides that climb and fall the same height but one far longer than the other put the
    # top well off the middle: a tiptoe's or a stomp's arc (SPEC 5), drawn pointy; a
    # spike's sides match (a finger's M differs in height instead: its middle is high)
    rise, fall = abs(up.y1 - up.y0), abs(down.y1 - down.y0)
    if (min(rise, fall) >= p.spike_level_ratio * max(rise, fall)
            and min(up.length_px, down.length_px)
            < p.spike_lopsided_ratio * max(up.length_px, down.length_px)):
        return False
    small, wide = ctx.tip(up, down)
    ruled = most <= p.spike_ruled_bow_max
    # both sides bulging outward, as a dome's do, make an arc unless the top is a clear
    # point; sides that stay straight (or curl in) make a spike with any tip the pen
    # turned at (a finger's M has a rounded tip, its sides never bulge together)
    bulge = (up.bow_left + down.bow_left) * (1.0 if down.x1 > up.x0 else -1.0)
    # a tent (sides ruler-straight, or straight and not bulging together) may be wider
    tent = ruled or (most <= p.spike_side_bow_max and bulge <= p.spike_flat_bulge_max)
    if wide < (p.spike_ruled_tip_min_deg if tent else p.spike_tip_min_deg):
        return False                   # too wide a tent: the pen hardly turned at the top
    share = small / wide
    if bulge >= p.spike_dome_bulge_min:
        return share >= p.spike_dome_tip_share
    if bulge <= p.spike_flat_bulge_max and most <= p.spike_side_bow_max:
        return True
    if ruled:
        return True                    # ruler-straight sides meeting at a tip: a spike
    if most <= p.spike_side_bow_max:
        # two straight sides: a spike if the tip is steep or pointed; a flat, round top
        # on straight halves is a low arc (corpus arcs: tip bend 68-115, share 0.44-0.83)
        # (steep and domed, both sides bowing out, is a tall jump's round top unless its
        # tip is fairly pointed)
        steep = wide >= p.spike_steep_tip_deg and (
            bulge <= p.spike_steep_bulge_max or min(up.bow, down.bow) <= p.spike_steep_side_bow
            or share >= p.spike_steep_point_share)
        return steep or share >= p.spike_tip_share_straight
    # sides bowed a little more make a spike only with a pointed tip; a big one (a
    # finger's M) may be less pointed than a small bump, where a lopsided, pointy top
    # is a tiptoe's or a stomp's arc
    big = min(up.length_px, down.length_px) >= p.spike_big_side_px
    return share >= (p.spike_tip_share if big else p.spike_tip_share_straight)


def spike_side(t: Token, ctx: Context) -> bool:
    """Straight enough to start a spike: judged by the fitted bow (see is_spike)."""
    return t.bow <= ctx.params.spike_side_bow_max


@gesture("hat")
class Hat:
    """(f|e|g|a|b) h h* (f|g|e|a|b): up, flat, down - a square bump (thesis 4.2.5).

    A side may come out as two tokens (a corner drawn with two bends): then the two
    together must climb (or fall) steeply.
    """

    @staticmethod
    def _climb(tokens: Sequence[Token], ctx: Context) -> int:
        """How many leading tokens (1 or 2) make the climbing side; 0 if none does."""
        for n in (2, 1):
            side = tokens[:n]
            if len(side) == n and all(t.kind in SIDES and rises(t) for t in side) \
                    and _steep_span(side[0], side[-1], ctx):
                return n
        return 0

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        for first in (2, 1):
            if Hat._climb(tokens, ctx) < first:
                continue
            n = first
            while n < len(tokens) and tokens[n].kind == "h":
                n += 1
            if n == first or n >= len(tokens):
                continue
            top = tokens[first:n]
            # a square bump's top is not a speck on a tall climb: that is an arc drawn
            # slowly over its apex (a flat token of its own there, see Arc)
            flat = sum(t.length_px for t in top)
            rise = tokens[first - 1].y1 - tokens[0].y0
            if flat < max(ctx.params.hat_top_min_px, ctx.params.hat_top_min_ratio * rise):
                continue
            for last in (2, 1):
                side = tokens[n:n + last]
                if len(side) == last and all(t.kind in SIDES and falls(t) for t in side) \
                        and _steep_span(side[0], side[-1], ctx) \
                        and Hat._square(tokens[:n + last], first, n, ctx):
                    dx = sum(t.x1 - t.x0 for t in top)
                    return make("hat", "left" if dx < 0 else "right", tokens[:n + last])
        return None

    @staticmethod
    def _square(tokens: Sequence[Token], first: int, n: int, ctx: Context) -> bool:
        """A square bump turns at its two top corners; an arc whose curved sides run
        round into a flat top does not (straight sides need no corner test)."""
        p = ctx.params
        if max(t.bow for t in (*tokens[:first], *tokens[n:])) <= p.hat_straight_side_bow:
            return True
        lo, hi = tokens[0].rs_start, tokens[-1].rs_end
        return min(ctx.corner(tokens[first].rs_start, p.hat_corner_arm_px, lo, hi),
                   ctx.corner(tokens[n].rs_start, p.hat_corner_arm_px, lo, hi)) \
            >= p.hat_corner_min_deg

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        first = Hat._climb(tokens, ctx) or (
            1 if len(tokens) == 1 and tokens[0].kind in SIDES and rises(tokens[0]) else 0)
        if first == 0:
            return False
        # a climb (perhaps still one token short), flat top(s), or one falling token
        # that a second may still complete
        rest = tokens[first:]
        while rest and rest[0].kind == "h":
            rest = rest[1:]
        return len(rest) == 0 or (len(rest) == 1 and rest[0].kind in SIDES
                                   and falls(rest[0]) and len(tokens) > first + 1)


def _steep_span(a: Token, b: Token, ctx: Context) -> bool:
    """A hat's side: steep, or slanted but straight (a trapezoid's side; a boxy arc's
    slanted sides bow)."""
    angle = math.degrees(math.atan2(abs(b.y1 - a.y0), abs(b.x1 - a.x0)))
    if angle >= ctx.params.hat_side_min_deg:
        return True
    straight = a is b and a.bow <= ctx.params.hat_slant_bow_max
    return straight and angle >= ctx.params.hat_slant_min_deg


def arc_turn(up: Token, down: Token, path_turn: float) -> float:
    """How much an arc turns: along its path, or from its climb's chord to its fall's,
    whichever says more (the path's ends may be trimmed; two straight halves still turn
    at their top)."""
    chords = math.degrees(math.atan2(down.y1 - down.y0, down.x1 - down.x0)
                          - math.atan2(up.y1 - up.y0, up.x1 - up.x0))
    chords = (chords + 180.0) % 360.0 - 180.0
    if chords * path_turn >= 0 and abs(chords) > abs(path_turn):
        return chords
    return path_turn


def _slope_deg(t: Token) -> float:
    """How steeply a token climbs (negative: falls), in degrees."""
    return math.degrees(math.atan2(t.y1 - t.y0, abs(t.x1 - t.x0)))


def _high(top: Token, first: Token, peak: float) -> bool:
    """Is a flat token up at an arc's top (not a line along the ground)?"""
    return min(top.y0, top.y1) >= first.y0 + 0.5 * (peak - first.y0)


@gesture("arc")
class Arc:
    """An up token then a down token, turning one way (thesis 4.2.5).

    A slowly drawn top may come out as a flat token of its own: climb, flat top(s), fall
    is an arc too when the sides are not a hat's.
    """

    @staticmethod
    def _tops_ok(part: Sequence[Token], ctx: Context) -> bool:
        """Are all tokens between the first and the last flat (or tiny) and up at the top?"""
        peak = max(max(t.y0, t.y1) for t in part)
        tiny = ctx.params.hook_max_px
        return all((t.kind == "h" or t.length_px < tiny) and _high(t, part[0], peak)
                   for t in part[1:-1])

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        flats = 0
        while 1 + flats < len(tokens) and (tokens[1 + flats].kind == "h"
                                           or tokens[1 + flats].length_px < ctx.params.hook_max_px):
            flats += 1
        for tops in range(min(flats, len(tokens) - 2), -1, -1):
            part = tokens[:tops + 2]
            if len(part) < 2 or not Arc._tops_ok(part, ctx):
                continue
            up, down = part[0], part[-1]
            if not up_then_down(up, down, ctx.params) or (tops == 0 and is_spike(up, down, ctx)):
                continue
            if tops and (not falls(down) or (up.kind == "h" and _slope_deg(up)
                                             < ctx.params.arc_flat_climb_min_deg)):
                continue            # a flat climb to a flat top is a line, unless it climbs
            turn = arc_turn(up, down, ctx.turning(part))
            if abs(turn) < ctx.params.arc_turn_min_deg:
                continue
            s = 1 if turn > 0 else -1
            if (down.x1 - up.x0) * s > 0:
                continue    # over an arc's top the pen goes the way it turns: clockwise, right
            if loop_evidence(part, ctx):
                continue                           # that is a loop, not an arc
            return make("arc", "right" if s < 0 else "left", part)
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        first = tokens[0]
        if not (rises(first) or first.kind == "h"):
            return False
        if len(tokens) == 1:
            return True
        # climb, flat top(s) so far: a fall may still come (it cannot raise the peak)
        climbs = first.kind != "h" or _slope_deg(first) >= ctx.params.arc_flat_climb_min_deg
        return climbs and Arc._tops_ok([*tokens, tokens[-1]], ctx)


@gesture("spike")
class Spike:
    """Two straight tokens, up then down: ^ (thesis 4.2.5)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if len(tokens) >= 2 and is_spike(tokens[0], tokens[1], ctx):
            return make("spike", travel_direction(tokens[:2]), tokens[:2])
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        t = tokens[0]
        return len(tokens) == 1 and t.kind != "h" and rises(t) and spike_side(t, ctx)


@gesture("line")
class Line:
    """Any straight token no other gesture uses (SPEC section 4)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if tokens and tokens[0].straight and tokens[0].length_px >= ctx.params.line_min_px:
            return make("line", travel_direction(tokens[:1]), tokens[:1])
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        return False
