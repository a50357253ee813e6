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

from doodles.sketch.grammar import Context, gesture, make
from doodles.sketch.types import Gesture, Token

SIDES = "efgab"     # what may climb or fall at a hat's sides (thesis: curves too)


def sense(token: Token) -> int:
    """-1 clockwise (a), +1 counter-clockwise (b), 0 straight."""
    return {"a": -1, "b": 1}.get(token.kind, 0)


def rises(t: Token) -> bool:
    return t.vdir == "up"


def falls(t: Token) -> bool:
    return t.vdir == "down"


def travel_direction(tokens: Sequence[Token]) -> str:
    """Which way the pen went overall; a tie is broken by the first token."""
    dx = tokens[-1].x1 - tokens[0].x0
    if dx == 0:
        dx = tokens[0].x1 - tokens[0].x0
    return "left" if dx < 0 else "right"


def loop_evidence(tokens: Sequence[Token], ctx: Context, extra_turn_deg: float = 0.0) -> bool:
    """Thesis 4.2.5: a loop crosses itself or turns at least loop_turn_min_deg."""
    turn = abs(ctx.smooth_turning(tokens))    # a moonwalk's cusp is no loop
    return turn >= ctx.params.loop_turn_min_deg + extra_turn_deg or ctx.crosses(tokens)


def up_then_down(up: Token, down: Token) -> bool:
    """A climb then a fall; a flat token may stand for either, but not for both."""
    if up.kind == "h" and down.kind == "h":
        return False
    return (rises(up) or up.kind == "h") and (falls(down) or down.kind == "h")


def is_spike(up: Token, down: Token, ctx: Context) -> bool:
    """Two straight sides meeting at a point (thesis 4.2.5; the tip test is ours)."""
    if up.kind == "h" or down.kind == "h" or not (rises(up) and falls(down)):
        return False
    p = ctx.params
    most = max(up.bow, down.bow)
    if most > p.spike_bowed_side_max:
        return False
    small, wide = ctx.tip(up, down)
    if wide < p.spike_tip_min_deg:
        return False                   # a wide tent: the pen hardly turned at the top
    share = small / wide
    if most <= p.spike_ruled_bow_max:
        return True                    # ruler-straight sides meeting at a tip: a spike
    if most <= p.spike_side_bow_max:
        # two straight sides: a spike if the tip is steep or pointed; a flat, round top
        # on straight halves is a low arc (corpus arcs: tip bend 68-115, share 0.44-0.83)
        return wide >= p.spike_steep_tip_deg or share >= p.spike_tip_share_straight
    # sides bowed a little more make a spike only with a pointed tip; a big one (a
    # finger's M) may be less pointed than a small bump, where a lopsided, pointy top
    # is a tiptoe's or a stomp's arc
    big = min(up.length_px, down.length_px) >= p.spike_big_side_px
    return share >= (p.spike_tip_share if big else p.spike_tip_share_straight)


def spike_side(t: Token, ctx: Context) -> bool:
    """Straight enough for a spike's side: a finger bows it a little, tremor shakes it.

    Judged by the fitted bow, which tremor does not inflate: drawn spikes' sides bow at
    most 0.08 (99 %: 0.10), arcs' halves at least 0.09 (95 %), finger M's 0.10 (95 %).
    """
    return t.bow <= ctx.params.spike_side_bow_max


def pair_turn_sense(up: Token, down: Token, ctx: Context) -> int:
    """-1 if the pair turns clockwise overall, +1 counter-clockwise, 0 if it hardly turns."""
    turn = ctx.turning((up, down))
    if abs(turn) < ctx.params.arc_turn_min_deg:
        return 0
    return 1 if turn > 0 else -1


def runs(tokens: Sequence[Token]) -> list[list[Token]]:
    """Tokens grouped into climbs and falls (a tight curl may cut one into two tokens)."""
    out: list[list[Token]] = []
    for t in tokens:
        if out and out[-1][-1].vdir == t.vdir:
            out[-1].append(t)
        else:
            out.append([t])
    return out


def without_flat_tail(run: Sequence[Token]) -> list[Token]:
    """A loop's last fall without the line along the ground that may follow it."""
    out = list(run)
    while out and out[-1].kind == "h":
        out.pop()
    return out


def run_sense(run: Sequence[Token], ctx: Context) -> int:
    turn = ctx.turning(run)
    return 0 if abs(turn) < ctx.params.arc_turn_min_deg else (1 if turn > 0 else -1)


def flatten(parts: Sequence[Sequence[Token]]) -> list[Token]:
    return [t for part in parts for t in part]


@gesture("down-loop")
class DownLoop:
    """a(aa)*a drawn left to right: a wheel rolling forward (SPEC section 4).

    Read on climbs and falls rather than single tokens. Under each loop the pen goes
    backwards, and the fall into it and the climb out of it curl round together, one
    way (clockwise drawn rightwards) by most of a turn: a moonwalk's drag back along
    the ground reverses at a cusp instead, and a walk's next step goes forwards.
    """

    @staticmethod
    def _shape_len(parts: Sequence[Sequence[Token]], ctx: Context, growing: bool) -> int:
        """How many leading climbs/falls fit the pattern (loops not yet counted).

        growing: the last part may still get tokens; only what cannot change is tested.
        """
        if not parts or not rises(parts[0][0]) or parts[0][0].kind == "h":
            return 0
        s = 0
        n = 1
        while n < len(parts):
            part = parts[n]
            if n % 2 == 0:                         # an inner climb: after a fall
                fall_sense = run_sense(parts[n - 1], ctx)
                s = s or fall_sense
                if s == 0 or fall_sense != s or part[0].entry_dx * s <= 0:
                    break                          # under a loop the pen goes backwards
                inner = [*parts[n - 1], *part]
                backwards = 180.0 if s < 0 else 0.0        # heading under the loop
                if ctx.flat_share(inner, backwards) > ctx.params.loop_flat_max:
                    break                          # a drag along the ground: a moonwalk
                if not (growing and n == len(parts) - 1):
                    if ctx.smooth_turning(inner) * s < ctx.params.loop_curl_min_deg:
                        break
            n += 1
        return n

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        parts = runs(tokens)
        n = DownLoop._shape_len(parts, ctx, growing=False)
        for end in range(n if n % 2 == 0 else n - 1, 3, -2):
            last = without_flat_tail(parts[end - 1])
            if not last:
                continue
            used = flatten(parts[:end - 1]) + last
            s = run_sense(parts[1], ctx)
            loops = (end - 2) // 2
            direction = "right" if s < 0 else "left"
            if travel_direction(used) != direction:
                continue
            if loop_evidence(used, ctx, 180.0 + 360.0 * (loops - 1)):
                return make("down-loop", direction, used, loops)
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        parts = runs(tokens)
        return DownLoop._shape_len(parts, ctx, growing=True) == len(parts)


@gesture("up-loop")
class UpLoop:
    """A cursive l: up, curl back over the top, down across the up-stroke; l l l = 3 loops."""

    @staticmethod
    def _loop_sense(up: Sequence[Token], down: Sequence[Token], ctx: Context) -> int:
        """The turning sense of a climb and a fall if together they are one loop, else 0."""
        down = without_flat_tail(down)
        if not down or not (rises(up[0]) and falls(down[0])) or up[0].kind == "h":
            return 0                               # a loop's climb starts climbing
        if all(t.straight for t in (*up, *down)):
            return 0
        pair = [*up, *down]
        if not loop_evidence(pair, ctx):
            return 0
        return run_sense(pair, ctx)

    @staticmethod
    def _loops(parts: Sequence[Sequence[Token]], ctx: Context) -> tuple[int, int]:
        if len(parts) < 2:
            return 0, 0
        s = UpLoop._loop_sense(parts[0], parts[1], ctx)
        if s == 0:
            return 0, 0
        loops = 1
        while 2 * loops + 1 < len(parts) and UpLoop._loop_sense(
                parts[2 * loops], parts[2 * loops + 1], ctx) == s:
            loops += 1
        return loops, s

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        parts = runs(tokens)
        loops, s = UpLoop._loops(parts, ctx)
        if loops == 0:
            return None
        used = flatten(parts[:2 * loops - 1]) + without_flat_tail(parts[2 * loops - 1])
        # an up-loop turns against an arc of the same drawing direction; it may end a
        # little behind its start (the fall crosses the climb), never far behind
        direction = "right" if s > 0 else "left"
        xs = [v for t in used for v in (t.x0, t.x1)]
        back = (used[0].x0 - used[-1].x1) * (1 if s > 0 else -1)
        if back > 0.5 * (max(xs) - min(xs)):
            return None
        return make("up-loop", direction, used, loops)

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        parts = runs(tokens)
        loops, _ = UpLoop._loops(parts, ctx)
        if loops == 0 and not rises(tokens[0]):
            return False
        # after the loops found so far: a climb, or a climb and a fall that may still grow
        # into one more loop, or the last fall itself growing
        return len(parts) - 2 * loops <= 2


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
            if sum(t.length_px for t in top) < ctx.params.hat_top_min_px:
                continue
            for last in (2, 1):
                side = tokens[n:n + last]
                if len(side) == last and all(t.kind in SIDES and falls(t) for t in side) \
                        and _steep_span(side[0], side[-1], ctx):
                    dx = sum(t.x1 - t.x0 for t in top)
                    return make("hat", "left" if dx < 0 else "right", tokens[:n + last])
        return None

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
            if not up_then_down(up, down) or (tops == 0 and is_spike(up, down, ctx)):
                continue
            if tops and (not falls(down) or up.kind == "h"):
                continue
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
        return first.kind != "h" and Arc._tops_ok([*tokens, tokens[-1]], ctx)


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
