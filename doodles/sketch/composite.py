"""A piece that is a line and a curve joined without a corner (thesis 4.2.3 extension).

A child's line along the ground often runs into the next step's climb so smoothly that
no corner shows; the piece then looks curved overall but hardly turns (the line adds
none, the climb a little). A real curve's half turns 45 degrees or more. Such a piece is
cut where its longest straight, flat end stops being straight. A piece that does turn
(a loop's or a jump's climb that a line ran into) is cut only at a long flat end, half the
piece or more.
"""

from __future__ import annotations

import math

import numpy as np

from doodles.config import SketchParams
from doodles.sketch.tokens import make_token
from doodles.sketch.track import PenTrack


def split_composite(track: PenTrack, s: int, e: int, params: SketchParams) -> list[tuple[int, int]]:
    """[(s, e)], or the piece cut into its flat straight end and the rest."""
    token = make_token(track, s, e, params)
    if token.straight or token.length_px < 2 * params.composite_line_min_px:
        return [(s, e)]
    gentle = abs(token.angle_deg) <= params.composite_turn_max_deg
    # a piece that turns more (a loop's climb, a jump's fall) gives up only a long
    # straight flat end: the line the child drew along the ground into it or out of it
    need = params.composite_line_min_px if gentle else max(
        params.composite_head_min_px, params.composite_head_ratio * token.length_px)
    if not gentle and need >= token.length_px:
        return [(s, e)]
    head = _straight_run(track, s, e, +1, params, need)
    tail = _straight_run(track, e, s, -1, params, need)
    if max(head, tail) == 0:
        return [(s, e)]
    cut = s + head if head >= tail else e - tail
    return [(s, cut), (cut, e)]


def _straight_run(track: PenTrack, start: int, stop: int, step: int,
                  params: SketchParams, min_px: float) -> int:
    """How many samples from `start` towards `stop` stay on one flat straight line (at
    least min_px of it, or 0).

    A longer stretch of a line-then-curve is never straighter than a shorter one, so a
    binary search finds it in a few tests, each vectorised: bounded work per piece.
    """
    need = int(math.ceil(min_px / params.resample_spacing_px))
    n = abs(stop - start)
    lo, hi = need, n - need
    if hi < lo or not _flat_straight(track, start, start + step * lo, params):
        return 0
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if _flat_straight(track, start, start + step * mid, params):
            lo = mid
        else:
            hi = mid - 1
    return lo


def _flat_straight(track: PenTrack, a: int, b: int, params: SketchParams) -> bool:
    dx, dy = track.xs[b] - track.xs[a], track.ys[b] - track.ys[a]
    chord = math.hypot(dx, dy)
    if chord == 0 or abs(math.degrees(math.atan2(dy, abs(dx)))) > params.bin_h_max_deg:
        return False
    lo, hi = min(a, b), max(a, b)
    x = np.asarray(track.xs[lo:hi + 1]) - track.xs[a]
    y = np.asarray(track.ys[lo:hi + 1]) - track.ys[a]
    worst = float(np.abs(x * dy - y * dx).max()) / chord
    return worst <= max(params.linear_offset_px, params.linear_offset_ratio * chord)
