"""The two loop gestures (SPEC section 4; thesis 4.2.5): up-loop and down-loop.

Imported by doodles.sketch.gestures before the other gestures, so that they are
registered first: a loop outranks an arc of the same tokens.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from doodles.sketch.gesture_parts import falls, loop_evidence, rises, travel_direction
from doodles.sketch.grammar import Context, gesture, make
from doodles.sketch.types import Gesture, Token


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


def without_flat_head(run: Sequence[Token]) -> list[Token]:
    """A climb without the flat stroke along the ground that may lead into it."""
    out = list(run)
    while out and out[0].kind == "h":
        out.pop(0)
    return out


def run_sense(run: Sequence[Token], ctx: Context) -> int:
    turn = ctx.turning(run)
    return 0 if abs(turn) < ctx.params.arc_turn_min_deg else (1 if turn > 0 else -1)


def flatten(parts: Sequence[Sequence[Token]]) -> list[Token]:
    return [t for part in parts for t in part]


def _drags(inner: Sequence[Token], climb: Sequence[Token], ctx: Context,
           backwards: float) -> bool:
    """Does the pen go straight back along the ground under this would-be loop, as in a
    moonwalk's drag? A round loop's bottom is flat for a little of its path (flat_share);
    a loop hanging in the air (its flat stretch well above where its climb began) may be
    flatter still: a drag is on the ground."""
    share, height = ctx.flat_share(inner, backwards)
    p = ctx.params
    if share <= p.loop_flat_max:
        return False
    base, top = climb[0].y0, inner[0].y0
    aloft = top > base and (height - base) >= p.loop_aloft_min * (top - base)
    return not (aloft and share <= p.loop_aloft_flat_max)


def _sets_off_back(inner: Sequence[Token], climb: Token, ctx: Context, s: int) -> bool:
    """Under a loop the pen goes backwards: the climb out of its bottom sets off backwards,
    or, at a slanted loop's lowest point where it hardly goes either way at first (within
    loop_entry_slack_px), the fall into it went back far enough (_goes_back). A walk's
    next step goes forwards from its footfall, and is known for one at once."""
    if climb.entry_dx * s > 0:
        return True
    if climb.entry_dx * s <= -ctx.params.loop_entry_slack_px:
        return False
    return _goes_back(inner, ctx, s)


def _goes_back(inner: Sequence[Token], ctx: Context, s: int) -> bool:
    """Under a loop the pen travels backwards by a good part of the loop: at least
    loop_back_min_px and loop_back_min_ratio of the fall's height. The pen overshooting
    a footfall between two steep steps curls back only a few pixels."""
    xs, ys = ctx.polyline(inner[0], inner[-1])
    ahead = np.asarray(xs) * -s                  # s < 0: drawn rightwards
    back = float(np.max(np.maximum.accumulate(ahead) - ahead))
    height = inner[0].y0 - float(np.min(ys))
    p = ctx.params
    return back >= max(p.loop_back_min_px, p.loop_back_min_ratio * height)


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
                # under a loop the pen goes backwards (_goes_back below measures how far;
                # the climb's first few pixels may hardly go either way)
                inner = [*parts[n - 1], *part]
                if s == 0 or fall_sense != s or not _sets_off_back(inner, part[0], ctx, s):
                    break
                backwards = 180.0 if s < 0 else 0.0        # heading under the loop
                if _drags(inner, parts[n - 2], ctx, backwards):
                    break                          # a drag along the ground: a moonwalk
                if not (growing and n == len(parts) - 1):
                    if ctx.smooth_turning(inner) * s < ctx.params.loop_curl_min_deg:
                        break
                    if not _goes_back(inner, ctx, s):
                        break                      # a curl at a footfall: two steps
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
    def _loop_sense(up: Sequence[Token], down: Sequence[Token], ctx: Context,
                    inner: bool = False) -> int:
        """The turning sense of a climb and a fall if together they are one loop, else 0.

        inner: a later loop of an l l l, whose climb may start with the flat stroke along
        the bottom that joins it to the loop before (cursive writing does)."""
        down = without_flat_tail(down)
        if inner:
            up = without_flat_head(up)
            if not up:
                return 0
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
                parts[2 * loops], parts[2 * loops + 1], ctx, inner=True) == s:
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
