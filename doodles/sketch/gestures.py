"""The six gestures of SPEC section 4 (thesis 4.2.5, Figure 4.6) as grammar plugins.

Registered in priority order: down-loop, up-loop, arc, hat, spike, line.
Token letters are for left-to-right drawing; mirrored strokes swap a<->b (and e<->f),
which every rule below handles through the turning sense instead of fixed letters.
"""

from __future__ import annotations

from collections.abc import Sequence

from doodles.sketch.grammar import Context, gesture, make
from doodles.sketch.types import Gesture, Token

SIDES = "efgab"     # what may climb or fall at a hat's sides (thesis: curves too)


def sense(token: Token) -> int:
    """-1 clockwise (a), +1 counter-clockwise (b), 0 straight."""
    return {"a": -1, "b": 1}.get(token.kind, 0)


def common_sense(tokens: Sequence[Token]) -> int | None:
    """The one turning sense of the curved tokens; 0 if none curved, None if mixed."""
    senses = {sense(t) for t in tokens} - {0}
    if len(senses) > 1:
        return None
    return senses.pop() if senses else 0


def rises(t: Token) -> bool:
    return t.vdir == "up"


def falls(t: Token) -> bool:
    return t.vdir == "down"


def travel_direction(tokens: Sequence[Token]) -> str:
    """Which way the pen went overall; a tie is broken by the first straight slope."""
    dx = tokens[-1].x1 - tokens[0].x0
    if dx == 0:
        dx = tokens[0].x1 - tokens[0].x0
    return "left" if dx < 0 else "right"


def loop_evidence(tokens: Sequence[Token], ctx: Context, extra_turn_deg: float = 0.0) -> bool:
    """Thesis 4.2.5: a loop crosses itself or turns at least loop_turn_min_deg."""
    turn = abs(ctx.turning(tokens))
    return turn >= ctx.params.loop_turn_min_deg + extra_turn_deg or ctx.crosses(tokens)


def pair_sense(up: Token, down: Token, ctx: Context) -> int:
    """Turning sense of an up-down pair: its curved tokens', else the pair's whole turn."""
    s = common_sense((up, down))
    if s is None:
        return 0
    return s or (1 if ctx.turning((up, down)) > 0 else -1)


def is_spike(up: Token, down: Token, ctx: Context) -> bool:
    """Two straight-ish sides meeting at a point (thesis 4.2.5; the tip test is ours)."""
    limit = ctx.params.spike_side_ratio_max
    if up.kind == "h" or down.kind == "h" or not (rises(up) and falls(down)):
        return False
    if up.ratio > limit or down.ratio > limit:
        return False
    return (up.straight and down.straight) or ctx.sharp_join(up, down)


def arc_pair_ok(up: Token, down: Token, ctx: Context) -> bool:
    """An up token then a down token turning one way, not a spike (thesis 4.2.5).

    The thesis wants one token curved; two straight halves that meet in a rounded top
    (a flat bump, a tiptoe's steep climb and long fall) are an arc too.
    """
    if up.kind == "h" and down.kind == "h":
        return False
    if not (rises(up) or up.kind == "h") or not (falls(down) or down.kind == "h"):
        return False
    if common_sense((up, down)) is None or is_spike(up, down, ctx):
        return False
    return not (up.straight and down.straight and ctx.sharp_join(up, down))


@gesture("down-loop")
class DownLoop:
    """a(aa)*a drawn left to right: a wheel rolling forward (SPEC section 4)."""

    @staticmethod
    def _shape_len(tokens: Sequence[Token]) -> int:
        """How many leading tokens follow the a(aa)*a letter pattern (loops not yet checked)."""
        if not tokens or not rises(tokens[0]) or tokens[0].kind == "h":
            return 0
        s = sense(tokens[0])
        n = 1
        while n < len(tokens):
            t = tokens[n]
            climb = n % 2 == 0
            if climb and not (rises(t) and t.curved):
                break                              # the inner climbs are curved
            if not climb and not falls(t):
                break
            if t.curved:
                if s == 0:
                    s = sense(t)
                elif sense(t) != s:
                    break
            if climb and t.entry_dx * s <= 0:
                break                              # under a loop the pen goes backwards
            n += 1
        return n

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        n = DownLoop._shape_len(tokens)
        for end in range(n if n % 2 == 0 else n - 1, 3, -2):
            part = tokens[:end]
            s = common_sense(part)
            if not s or any(t.straight for t in part[1:-1]):
                continue
            loops = (end - 2) // 2
            direction = "right" if s < 0 else "left"
            if travel_direction(part) != direction:
                continue
            if loop_evidence(part, ctx, 180.0 + 360.0 * (loops - 1)):
                return make("down-loop", direction, part, loops)
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        return DownLoop._shape_len(tokens) == len(tokens)


@gesture("up-loop")
class UpLoop:
    """A cursive l: up, curl back over the top, down across the up-stroke; l l l = 3 loops."""

    @staticmethod
    def _pair_ok(up: Token, down: Token, s: int, ctx: Context) -> bool:
        if not arc_pair_ok(up, down, ctx) or pair_sense(up, down, ctx) != s:
            return False
        return loop_evidence((up, down), ctx)

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if len(tokens) < 2 or not arc_pair_ok(tokens[0], tokens[1], ctx):
            return None
        s = pair_sense(tokens[0], tokens[1], ctx)
        loops = 0
        while 2 * loops + 1 < len(tokens) and UpLoop._pair_ok(
                tokens[2 * loops], tokens[2 * loops + 1], s, ctx):
            loops += 1
        if loops == 0:
            return None
        # an up-loop turns against an arc of the same drawing direction
        return make("up-loop", "right" if s > 0 else "left", tokens[:2 * loops], loops)

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        if len(tokens) == 1:
            return rises(tokens[0]) and tokens[0].kind != "h"
        found = UpLoop.match(tokens, ctx)
        if found is None or len(found.tokens) < len(tokens) - 1:
            return False
        if len(found.tokens) == len(tokens):
            return True                            # another loop may follow
        last = tokens[-1]
        return rises(last) and sense(last) in (0, pair_sense(*found.tokens[:2], ctx))


@gesture("arc")
class Arc:
    """An up token then a down token, one curved, one turning sense (thesis 4.2.5)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if len(tokens) < 2 or not arc_pair_ok(tokens[0], tokens[1], ctx):
            return None
        pair = tokens[:2]
        if loop_evidence(pair, ctx):
            return None                            # that is a loop, not an arc
        return make("arc", "right" if pair_sense(*pair, ctx) < 0 else "left", pair)

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        return len(tokens) == 1 and (rises(tokens[0]) or tokens[0].kind == "h")


@gesture("hat")
class Hat:
    """(f|e|g|a|b) h h* (f|g|e|a|b): up, flat, down - a square bump (thesis 4.2.5)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if len(tokens) < 3 or tokens[0].kind not in SIDES or not rises(tokens[0]):
            return None
        n = 1
        while n < len(tokens) and tokens[n].kind == "h":
            n += 1
        if n == 1 or n >= len(tokens):
            return None
        last = tokens[n]
        if last.kind not in SIDES or not falls(last):
            return None
        top = tokens[1:n]
        if sum(t.length_px for t in top) < ctx.params.hat_top_min_px:
            return None
        dx = sum(t.x1 - t.x0 for t in top)
        return make("hat", "left" if dx < 0 else "right", tokens[:n + 1])

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        first = tokens[0]
        return (first.kind in SIDES and rises(first)
                and all(t.kind == "h" for t in tokens[1:]))


@gesture("spike")
class Spike:
    """Two straight tokens, up then down: ^ (thesis 4.2.5)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if len(tokens) < 2:
            return None
        if is_spike(tokens[0], tokens[1], ctx):
            return make("spike", travel_direction(tokens[:2]), tokens[:2])
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        t = tokens[0]
        return (len(tokens) == 1 and t.kind != "h" and rises(t)
                and t.ratio <= ctx.params.spike_side_ratio_max)


@gesture("line")
class Line:
    """Any straight token no other gesture uses (SPEC section 4)."""

    @staticmethod
    def match(tokens: Sequence[Token], ctx: Context) -> Gesture | None:
        if tokens and tokens[0].straight:
            return make("line", travel_direction(tokens[:1]), tokens[:1])
        return None

    @staticmethod
    def viable(tokens: Sequence[Token], ctx: Context) -> bool:
        return False
