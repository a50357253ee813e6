"""Segments to tokens (thesis 4.2.3 special steps and 4.2.4).

A piece of the track becomes a token: straight if arclength / chord <= linear_ratio_max
(measured on a few evenly spaced points, so tremor adds no length), else curved, a
(clockwise) or b (counter-clockwise) by its net turning. Straight tokens are binned by
undirected slope (Figure 4.5; bin edges in config.yaml). TokenStream then merges nearly
colinear straight neighbours (a wobbly line split by the rough segmentation is one line)
and splits straight tokens where the pen paused (shuffle steps, thesis 6.1.4). It holds
back at most one flat (h) token, which may still merge with what comes next.
"""

from __future__ import annotations

import math

import numpy as np

from doodles.config import SketchParams
from doodles.sketch.geometry import (
    decimate,
    path_length,
    signed_turning_deg,
    undirected_angle_deg,
)
from doodles.sketch.track import PenTrack
from doodles.sketch.types import Token


def make_token(track: PenTrack, s: int, e: int, params: SketchParams,
               flat: bool = False) -> Token:
    """Label the track's samples s..e (inclusive) as one token.

    flat=True: pieces of a wobbly flat line merged back together; it is straight if its
    chord is horizontal, however much the tremor lengthened it. The stages ask about
    the same pieces more than once, so the last few answers are kept (samples never
    change once written; only the stroke's end may be trimmed later, see trimmed()).
    """
    key = (s, e, flat, track.finished)
    cache = track.token_cache
    if key in cache:
        return cache[key]
    token = _label(track, s, e, params, flat)
    track.measures += 1
    track.work += e - s + 1
    cache[key] = token
    if len(cache) > 64:
        del cache[next(iter(cache))]
    return token


def _label(track: PenTrack, s: int, e: int, params: SketchParams, flat: bool) -> Token:
    x, y = track.xs, track.ys
    # measure on at most linearity_pieces pieces: tremor and wobble shorter than a piece
    # add no length, while a real curve (a quarter circle: 1.11) keeps its excess
    piece = max(params.linearity_step_px,
                (e - s) * params.resample_spacing_px / params.linearity_pieces)
    step = max(1, int(round(piece / params.resample_spacing_px)))
    idx = decimate(s, e, step)
    xs = np.asarray([x[i] for i in idx])
    ys = np.asarray([y[i] for i in idx])
    dx, dy = x[e] - x[s], y[e] - y[s]
    chord = math.hypot(dx, dy)
    length = path_length(xs, ys)
    offset, bow = _offset_and_bow(track, s, e)
    lo, hi = track.trimmed(s, e, params)   # a flick at pen-down or pen-up turns nothing
    if (lo, hi) != (s, e):
        trimmed = decimate(lo, hi, step)
        turning = signed_turning_deg(np.asarray([x[i] for i in trimmed]),
                                     np.asarray([y[i] for i in trimmed]))
    else:
        turning = signed_turning_deg(xs, ys)
    straight = chord > 0 and (
        length / chord <= params.linear_ratio_max
        or offset <= max(params.linear_offset_px, params.linear_offset_ratio * chord))
    if not straight and chord > 0 and abs(turning) <= params.straight_turn_max_deg:
        # a wobbly line is long and never quite straight, but it does not turn: a curve's
        # half turns 45 degrees or more
        straight = offset <= params.straight_turn_offset_ratio * chord
    if not straight and chord > 0 and _slope_bin(undirected_angle_deg(dx, dy), params) == "h":
        # a flat piece that stays near its chord is a line along the ground, however it
        # wobbles (a low arc's half strays 13 % or more)
        straight = offset <= max(params.flat_offset_px, params.flat_offset_ratio * chord)
    if flat and chord > 0:
        # flat pieces merged back: one line however the tremor lengthened it, unless they
        # bulge away from their common chord (a low, long arc's two halves)
        straight = _slope_bin(undirected_angle_deg(dx, dy), params) == "h" and (
            offset <= max(params.flat_merge_offset_px, params.flat_merge_offset_ratio * chord))
    if straight:
        theta = undirected_angle_deg(dx, dy)
        kind = _slope_bin(theta, params)
        angle = 0.0
    else:
        kind = "b" if turning > 0 else "a"
        angle = turning
    lead = min(e, s + max(1, int(round(params.corner_d_min_px / params.resample_spacing_px))))
    return Token(kind=kind, angle_deg=angle, vdir="up" if dy > 0 else "down",
                 start=track.raw[s], end=track.raw[e], x0=x[s], y0=y[s], x1=x[e], y1=y[e],
                 length_px=length, entry_dx=x[lead] - x[s],
                 ratio=length / chord if chord > 0 else float("inf"),
                 offset_px=offset, bow=abs(bow), bow_left=bow,
                 rs_start=s, rs_end=e)


def _offset_and_bow(track: PenTrack, s: int, e: int) -> tuple[float, float]:
    """The farthest distance of the samples s..e from their chord, and how far the piece
    bows from its chord, as a fraction of the chord (> 0 to the left).

    The bow is a least-squares fit of a parabola v = 4 b u (1 - u) in the chord's frame:
    tremor averages out, where the farthest single sample would count it in full.
    """
    x = np.asarray(track.xs[s:e + 1])
    y = np.asarray(track.ys[s:e + 1])
    dx, dy = x[-1] - x[0], y[-1] - y[0]
    chord = math.hypot(dx, dy)
    chord2 = dx * dx + dy * dy
    rx, ry = x - x[0], y - y[0]
    across = rx * dy - ry * dx           # the chord's length times each sample's offset
    offset = 0.0 if chord == 0 else float(np.abs(across).max() / chord)
    if chord2 == 0:
        return offset, 0.0
    u = (rx * dx + ry * dy) / chord2
    v = across / chord2
    w = 4.0 * u * (1.0 - u)
    return offset, -float((v * w).sum() / max(float((w * w).sum()), 1e-12))


def _slope_bin(theta: float, params: SketchParams) -> str:
    if theta < params.bin_h_max_deg or theta > 180.0 - params.bin_h_max_deg:
        return "h"
    if params.bin_g_min_deg <= theta <= 180.0 - params.bin_g_min_deg:
        return "g"
    return "e" if theta < 90.0 else "f"


def _both_flat(a: Token, b: Token) -> bool:
    """Two horizontal pieces going the same way: a flat line that tremor split."""
    return a.kind == "h" and b.kind == "h" and (a.x1 - a.x0) * (b.x1 - b.x0) > 0


def _colinear(a: Token, b: Token, params: SketchParams, cornered: bool = False) -> bool:
    """Thesis 4.2.3: neighbouring straight segments that are nearly one line.

    cornered: the two were split at a corner the detector found; two flat pieces then
    merge only if their directions agree too (a shallow climb off a line, 20 deg and more,
    is a take-off, not tremor)."""
    if not (a.straight and b.straight):
        return False
    if _both_flat(a, b) and not cornered:
        return True
    ax, ay, bx, by = a.x1 - a.x0, a.y1 - a.y0, b.x1 - b.x0, b.y1 - b.y0
    dot = ax * bx + ay * by
    cross = ax * by - ay * bx
    return dot > 0 and abs(math.degrees(math.atan2(cross, dot))) < params.merge_angle_deg


def merge_colinear_pieces(track: PenTrack, bounds: list[int], params: SketchParams,
                          firm: set[int] = frozenset()) -> list[tuple[int, int]]:
    """Join neighbouring pieces of one rough segment that are nearly one straight line.

    A corner test can cut a line at a slight kink; thesis 4.2.3 merges such pieces. A firm
    cut (a footfall, where the pen stopped on the ground) is never undone.
    """
    pieces: list[tuple[int, int]] = []
    last: Token | None = None
    for a, b in zip(bounds, bounds[1:]):
        token = make_token(track, a, b, params)
        if last is not None and a not in firm and _colinear(last, token, params, cornered=True):
            merged = make_token(track, pieces[-1][0], b, params)
            if merged.straight:
                pieces[-1] = (pieces[-1][0], b)
                last = merged
                continue
        pieces.append((a, b))
        last = token
    return pieces


class HookFilter:
    """Drops hooks: tokens that are short next to their longer neighbour (config: hook_*).

    A finger landing, a wobble at a spike's tip or a flick at pen-up makes a token a few
    pixels long that no child meant. Short tokens are held, together, until the next
    longer one arrives; longer ones pass at once.
    """

    def __init__(self, params: SketchParams) -> None:
        self.p = params
        self.prev: Token | None = None     # the last token let through
        self.held: list[Token] = []        # short tokens waiting for their next neighbour

    def push(self, token: Token) -> list[Token]:
        if token.length_px < self.p.hook_max_px:
            self.held.append(token)
            if sum(t.length_px for t in self.held) < self.p.hook_max_px:
                return []
            return self._judge(None)       # together they are too long to be one hook
        return self._judge(token) + [self._let(token)]

    def finish(self) -> list[Token]:
        return self._judge(None)

    def _judge(self, after: Token | None) -> list[Token]:
        held, self.held = self.held, []
        if not held or self._is_hook(held, self.prev, after):
            return []
        return [self._let(t) for t in held]

    def _let(self, token: Token) -> Token:
        self.prev = token
        return token

    def _is_hook(self, held: list[Token], before: Token | None, after: Token | None) -> bool:
        length = sum(t.length_px for t in held)
        if length >= self.p.hook_max_px:
            return False
        # with both neighbours known, a hook is short beside both (a stomp's steep little
        # fall before a big leap is no hook); at a stroke's end, beside the one it has
        sides = [t.length_px for t in (before, after) if t is not None]
        if (len(held) == 1 and held[0].kind == "h" and before is not None and after is not None
                and before.vdir == "up" and after.vdir == "down"):
            # a flat piece between a climb and a fall is a narrow top (a hat's, an arc's)
            # unless it is tiny beside both sides, like a finger's flat M tip
            return length < self.p.hook_top_ratio * min(sides)
        if (len(held) == 1 and before is not None and after is not None
                and "h" in (before.kind, after.kind) and held[0].kind != "h"
                and abs(held[0].y1 - held[0].y0) >= self.p.hook_side_min_px
                and abs(held[0].y1 - held[0].y0) >= abs(held[0].x1 - held[0].x0)):
            return False       # a low hat's steep side off its long flat top, not a hook
        relative = self.p.hook_ratio * min(sides, default=0.0)
        if before is None or after is None:
            # at pen-down or pen-up a hook is a flick of a few pixels, or tiny beside a
            # long neighbour; a tiptoe's short steep climb at the start is no hook
            relative = max(min(relative, self.p.hook_end_max_px),
                           self.p.hook_end_ratio * min(sides, default=0.0))
        return length < max(self.p.hook_min_px, relative)


class TokenStream:
    """Pieces in (sample ranges, in order), final tokens out."""

    def __init__(self, track: PenTrack, params: SketchParams) -> None:
        self.track = track
        self.p = params
        self.held: Token | None = None       # a straight token that may still merge

    def push(self, s: int, e: int, join: str = "any") -> list[Token]:
        """join: may the held piece merge on at s? "never" at a firm cut (a footfall),
        "aligned" at a corner (only if the two are nearly one line), "any" elsewhere."""
        token = make_token(self.track, s, e, self.p)
        if (self.held is not None and join != "never"
                and _colinear(self.held, token, self.p, cornered=join == "aligned")):
            merged = make_token(self.track, self.held.rs_start, e, self.p,
                                flat=_both_flat(self.held, token))
            if merged.straight:
                self.held = merged
                return []
        out = self._release()
        # only a flat piece can still merge: pieces split at a corner bend by more than
        # merge_angle_deg, and pieces on either side of an up/down turn are colinear only
        # when both are nearly horizontal
        if token.kind == "h":
            self.held = token
        elif token.straight:
            out += self._split_at_pauses(token)
        else:
            out.append(token)
        return out

    def finish(self) -> list[Token]:
        return self._release()

    def _release(self) -> list[Token]:
        if self.held is None:
            return []
        held, self.held = self.held, None
        return self._split_at_pauses(held)

    def _split_at_pauses(self, token: Token) -> list[Token]:
        """Thesis 4.2.3: a straight segment is cut where the pen came to a stop."""
        ts = self.track.ts
        edge = max(1, int(round(self.p.tiny_segment_px / self.p.resample_spacing_px)))
        pause = self.p.pause_s
        cuts = [i for i in range(token.rs_start + edge, token.rs_end - edge + 1)
                if ts[i] - ts[i - 1] >= pause]
        if token.kind == "h":          # a shuffle's steps go along the ground
            cuts = sorted(set(cuts) | set(self._rests(token, edge)))
        cuts = [c for n, c in enumerate(cuts) if n == 0 or c - cuts[n - 1] >= edge]
        if not cuts:
            return [token]
        bounds = [token.rs_start, *cuts, token.rs_end]
        return [make_token(self.track, a, b, self.p) for a, b in zip(bounds, bounds[1:])]

    def _rests(self, token: Token, edge: int) -> list[int]:
        """Where the pen rested without going silent: a finger on glass keeps reporting
        a pixel or two of jitter, which the point filter lets through. A rest is a run
        of samples within rest_radius_px of its first one lasting pause_s or longer;
        the cut goes where the pen sets off again."""
        xs, ys, ts = self.track.xs, self.track.ys, self.track.ts
        radius = self.p.rest_radius_px
        s, e = token.rs_start, token.rs_end

        def far(a: int, b: int) -> bool:     # a step's worth of line between a and b
            return math.hypot(xs[a] - xs[b], ys[a] - ys[b]) >= self.p.tiny_segment_px

        cuts: list[int] = []
        anchor = s
        for i in range(s + 1, e + 1):
            if math.hypot(xs[i] - xs[anchor], ys[i] - ys[anchor]) <= radius:
                continue
            # a rest at either end of the line is a footfall's, not a shuffle step's
            if (ts[i - 1] - ts[anchor] >= self.p.pause_s and s + edge <= i - 1 <= e - edge
                    and far(s, anchor) and far(i - 1, e)):
                cuts.append(i - 1)
            anchor = i
        return cuts
