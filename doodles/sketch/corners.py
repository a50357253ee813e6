"""Corner detection inside one rough segment (thesis 4.2.3, after IPAN99 [Che1999]).

At each sample p_i we inscribe triangles (p-, p_i, p+) with sides from d_min to d_max
(index offsets on the evenly resampled track) and keep p_i as a candidate where the
inscribed angle is at most alpha_max. The search stops at the segment's ends, as in the
thesis. Two additions make it hold on children's strokes, where the thesis's own detector
failed on quickly drawn hats and moonwalks (6.3):

* concentration: a corner's bend happens within its small triangle, a smooth curve's bend
  grows with the triangle's size. A candidate is kept only if the bend seen at side d is
  most of the bend seen at side 3d, and at least one of the 3d arms is straight; tight
  arcs and loop tops then give no false corners;
* the thesis's speed test (corners are drawn slowly) drops only gentle candidates; a cusp
  sharper than corner_sharp_deg is a corner at any speed.

Runs once per rough segment when it closes: amortised O(1) work per sample.
"""

from __future__ import annotations

import numpy as np

from doodles.config import SketchParams

CONCENTRATION = 0.6   # see module docstring; part of the method, not a tunable
STRAIGHT_ARM = 0.92   # an arm whose chord is this much of its path is straight
VERY_STRAIGHT = 0.97  # ...and this much: a ruler line
CUSP_GROWTH = 1.2     # a cusp's bend hardly grows with wider arms (a curl's keeps growing)


def _bend_deg(x: np.ndarray, y: np.ndarray, lo: int, hi: int, k: int) -> np.ndarray:
    """Bend at every index of [lo, hi] with arms k samples long, clamped to the segment."""
    idx = np.arange(lo, hi + 1)
    back = np.maximum(idx - k, lo)
    ahead = np.minimum(idx + k, hi)
    ax, ay = x[idx] - x[back], y[idx] - y[back]
    bx, by = x[ahead] - x[idx], y[ahead] - y[idx]
    na, nb = np.hypot(ax, ay), np.hypot(bx, by)
    ok = (na > 1e-9) & (nb > 1e-9)
    cos = np.where(ok, (ax * bx + ay * by) / np.where(ok, na * nb, 1.0), 1.0)
    bend = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return np.where(ok, bend, 0.0), na, nb


def corner_indices(x: np.ndarray, y: np.ndarray, t: np.ndarray, lo: int, hi: int,
                   params: SketchParams) -> list[int]:
    """Sample indices in (lo, hi) where the segment should be split."""
    sp = params.resample_spacing_px
    n = hi - lo + 1
    k_min = max(1, int(round(params.corner_d_min_px / sp)))
    if n < 2 * k_min + 1:
        return []
    seg_len = (n - 1) * sp
    d_max = max(params.corner_d_max_px, params.corner_d_max_ratio * seg_len)
    k_max = max(k_min, int(round(d_max / sp)))
    bend_limit = 180.0 - params.corner_alpha_max_deg    # inscribed angle <= alpha_max
    best = np.zeros(n)
    both = np.zeros(n)
    idx = np.arange(lo, hi + 1)
    for k in sorted({int(v) for v in np.geomspace(k_min, k_max, num=4).round()}):
        bend, na, nb = _bend_deg(x, y, lo, hi, k)
        wide, wa, wb = _bend_deg(x, y, lo, hi, 3 * k)
        real = (na >= k_min * sp * 0.8) & (nb >= k_min * sp * 0.8)
        # path lengths of the arms, which the segment's ends may cut short
        small_back, small_ahead = idx - np.maximum(idx - k, lo), np.minimum(idx + k, hi) - idx
        wide_back, wide_ahead = idx - np.maximum(idx - 3 * k, lo), np.minimum(idx + 3 * k, hi) - idx
        # a smooth curve bends in proportion to the path it spans, a corner does not:
        # allow the wide bend only part of the growth a curve would show
        growth = (wide_back + wide_ahead) / np.maximum(small_back + small_ahead, 1)
        concentrated = wide <= bend * (1.0 + (growth - 1.0) * (1.0 - CONCENTRATION))
        # a corner joins at least one straight arm; a tight curl (loop top) has none
        back_straight = wa >= STRAIGHT_ARM * wide_back * sp
        ahead_straight = wb >= STRAIGHT_ARM * wide_ahead * sp
        shaped = real & concentrated
        # a reversal that wider arms see no more of is a cusp, even between wobbly arms
        cusp = shaped & (bend >= params.corner_cusp_deg) & (wide <= CUSP_GROWTH * bend)
        good = (shaped & (back_straight | ahead_straight) & (bend >= bend_limit)) | cusp
        # two ruler-straight arms meeting: a corner however fast it was drawn and however
        # shallow (a line along the ground meeting a step's climb, a hat's corner); the
        # speed test and alpha_max are for corners on curves
        ruled = ((wa >= VERY_STRAIGHT * wide_back * sp) & (wb >= VERY_STRAIGHT * wide_ahead * sp)
                 & (wide_back >= 2 * k) & (wide_ahead >= 2 * k)
                 & shaped & (bend >= params.corner_ruled_min_deg))
        best = np.maximum(best, np.where(good | ruled, bend, 0.0))
        both = np.maximum(both, np.where(ruled, bend, 0.0))
    return _pick(best, both, x, y, t, lo, hi, k_max, params)


def _pick(best: np.ndarray, both: np.ndarray, x, y, t, lo: int, hi: int, k_max: int,
          params: SketchParams) -> list[int]:
    """Strongest candidate per neighbourhood, then the speed and end-distance tests."""
    sp = params.resample_spacing_px
    edge = int(np.ceil(params.corner_min_part_px / sp))
    order = np.argsort(-best, kind="stable")
    chosen: list[int] = []
    for j in order:
        if best[j] <= 0:
            break
        i = lo + int(j)
        if i - lo < edge or hi - i < edge:
            continue
        if any(abs(i - c) <= k_max for c in chosen):
            continue
        sharp = best[j] >= 180.0 - params.corner_sharp_deg or both[j] > 0
        if not sharp and not _slow(t, i, lo, hi, params):
            continue
        chosen.append(i)
    return sorted(chosen)


def _slow(t: np.ndarray, i: int, lo: int, hi: int, params: SketchParams) -> bool:
    """Thesis 4.2.3: was the pen slower here than corner_speed_ratio x the local mean?"""
    sp = params.resample_spacing_px
    w = max(1, int(round(params.corner_d_min_px / sp)))
    big = max(w + 1, int(round(params.corner_speed_window_px / sp)))
    a, b = max(lo, i - w), min(hi, i + w)
    A, B = max(lo, i - big), min(hi, i + big)
    dt_local, dt_mean = t[b] - t[a], t[B] - t[A]
    if dt_mean <= 0:
        return True            # no usable clock: judge by shape alone
    if dt_local <= 0:
        return False           # drawn "instantly" here: fast
    speed = (b - a) * sp / dt_local
    mean = (B - A) * sp / dt_mean
    return speed <= params.corner_speed_ratio * mean
