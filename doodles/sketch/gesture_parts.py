"""Token tests the gesture plugins share (thesis 4.2.5): which way a token goes, how it
turns, whether tokens make a loop."""

from __future__ import annotations

import math
from collections.abc import Sequence

from doodles.config import SketchParams
from doodles.sketch.grammar import Context
from doodles.sketch.types import Token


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


def up_then_down(up: Token, down: Token, params: SketchParams) -> bool:
    """A climb then a fall; a flat token may stand for either. Both flat only when they
    make a real bump: one that would not merge into one flat line (tokens.py), not a
    line that a pause or tremor cut (a low, long arc's halves are both flat)."""
    if up.kind == "h" and down.kind == "h":
        if not (rises(up) and falls(down)):
            return False
        chord = math.hypot(down.x1 - up.x0, down.y1 - up.y0)
        if chord == 0:
            return False
        # the junction's height over the chord joining the outer ends
        bump = ((down.x1 - up.x0) * (up.y1 - up.y0) - (down.y1 - up.y0) * (up.x1 - up.x0)) / chord
        return abs(bump) > max(params.flat_merge_offset_px, params.flat_merge_offset_ratio * chord)
    return (rises(up) or up.kind == "h") and (falls(down) or down.kind == "h")
