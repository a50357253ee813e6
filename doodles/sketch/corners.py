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
  sharper than corner_sharp_deg is a corner at any speed;
* footfalls: where a bump's fall lands on a line along the ground (or a climb leaves it)
  the bend may be shallow, but the pen all but stops there. Such a cut is firm: no merge
  of straight pieces undoes it (an arc's fall running into a line, thesis Figure 6.16).

Runs once per rough segment when it closes: amortised O(1) work per sample.
"""

from __future__ import annotations

import numpy as np

from doodles.config import SketchParams

CONCENTRATION = 0.6   # see module docstring; part of the method, not a tunable
STRAIGHT_ARM = 0.92   # an arm whose chord is this much of its path is straight
VERY_STRAIGHT = 0.97  # ...and this much: a ruler line
CUSP_GROWTH = 1.2     # a cusp's bend hardly grows with wider arms (a curl's keeps growing)


_SCALES: dict[tuple[int, int], np.ndarray] = {}


def _scales(k_min: int, k_max: int) -> np.ndarray:
    """The arm lengths (samples) a segment is searched at: four, evenly on a log scale."""
    key = (k_min, k_max)
    if key not in _SCALES:
        if len(_SCALES) > 4096:
            _SCALES.clear()
        _SCALES[key] = np.array(sorted({int(v) for v in
                                        np.geomspace(k_min, k_max, num=4).round()}))
    return _SCALES[key]


def _bend_deg(x: np.ndarray, y: np.ndarray, lo: int, hi: int, k) -> np.ndarray:
    """Bend at every index of [lo, hi] with arms k samples long, clamped to the segment
    (k: one length, or a column of them, one row of answers each)."""
    idx = np.arange(lo, hi + 1)
    return _bend_at(x, y, idx, np.maximum(idx - k, lo), np.minimum(idx + k, hi))


def _bend_at(x: np.ndarray, y: np.ndarray, idx: np.ndarray, back: np.ndarray,
             ahead: np.ndarray) -> np.ndarray:
    """Bend at the samples idx between the arms to back and to ahead (and the arms'
    lengths)."""
    ax, ay = x[idx] - x[back], y[idx] - y[back]
    bx, by = x[ahead] - x[idx], y[ahead] - y[idx]
    na, nb = np.hypot(ax, ay), np.hypot(bx, by)
    ok = (na > 1e-9) & (nb > 1e-9)
    cos = np.where(ok, (ax * bx + ay * by) / np.where(ok, na * nb, 1.0), 1.0)
    bend = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return np.where(ok, bend, 0.0), na, nb


class _Frame:
    """What corner_cuts measures against that depends only on the segment's extent and
    arm lengths, not on its samples: the arms' indices and path lengths, clamped to the
    segment, and the limits made from them. Segments of the same length share one."""

    def __init__(self, lo: int, hi: int, ks: np.ndarray, sp: float) -> None:
        idx = np.arange(lo, hi + 1)
        k = ks[:, None]
        both = np.concatenate([k, 3 * k])       # arms k, and 3k below them
        self.idx = idx
        self.back, self.ahead = np.maximum(idx - both, lo), np.minimum(idx + both, hi)
        # path lengths of the arms, which the segment's ends may cut short
        small_back, small_ahead = idx - np.maximum(idx - k, lo), np.minimum(idx + k, hi) - idx
        wide_back = idx - np.maximum(idx - 3 * k, lo)
        wide_ahead = np.minimum(idx + 3 * k, hi) - idx
        # a smooth curve bends in proportion to the path it spans, a corner does not:
        # allow the wide bend only part of the growth a curve would show
        growth = (wide_back + wide_ahead) / np.maximum(small_back + small_ahead, 1)
        self.allowed_growth = 1.0 + (growth - 1.0) * (1.0 - CONCENTRATION)
        self.straight_back = STRAIGHT_ARM * wide_back * sp
        self.straight_ahead = STRAIGHT_ARM * wide_ahead * sp
        self.ruler_back = VERY_STRAIGHT * wide_back * sp
        self.ruler_ahead = VERY_STRAIGHT * wide_ahead * sp
        self.long_arms = (wide_back >= 2 * k) & (wide_ahead >= 2 * k)
        self.before, self.after = idx - small_back, idx + small_ahead
        for value in vars(self).values():
            value.setflags(write=False)


_FRAMES: dict[tuple, _Frame] = {}


def _frame(lo: int, hi: int, ks: np.ndarray, sp: float) -> _Frame:
    key = (lo, hi, tuple(ks.tolist()), sp)
    frame = _FRAMES.get(key)
    if frame is None:
        if len(_FRAMES) >= 512:
            del _FRAMES[next(iter(_FRAMES))]
        frame = _FRAMES[key] = _Frame(lo, hi, ks, sp)
    return frame


def corner_indices(x: np.ndarray, y: np.ndarray, t: np.ndarray, lo: int, hi: int,
                   params: SketchParams) -> list[int]:
    """Sample indices in (lo, hi) where the segment should be split."""
    return corner_cuts(x, y, t, lo, hi, params)[0]


def corner_cuts(x: np.ndarray, y: np.ndarray, t: np.ndarray, lo: int, hi: int,
                params: SketchParams, rise: float = np.inf) -> tuple[list[int], set[int]]:
    """The split indices, and which of them are footfalls (cuts that no merge undoes).

    rise: how far the pen climbed to the segment's start (a landing ends a bump's fall,
    and a bump has a climb too: a step down in a swipe is none)."""
    sp = params.resample_spacing_px
    n = hi - lo + 1
    k_min = max(1, int(round(params.corner_d_min_px / sp)))
    if n < 2 * k_min + 1:
        return [], set()
    seg_len = (n - 1) * sp
    d_max = max(params.corner_d_max_px, params.corner_d_max_ratio * seg_len)
    k_max = max(k_min, int(round(d_max / sp)))
    bend_limit = 180.0 - params.corner_alpha_max_deg    # inscribed angle <= alpha_max
    ks = _scales(k_min, k_max)
    f = _frame(lo, hi, ks, sp)
    idx = f.idx
    # every scale at once, one row each (the same arithmetic, element by element, as one
    # scale at a time): arms k, and 3k below them
    rows = len(ks)
    bends, arms_back, arms_ahead = _bend_at(x, y, idx, f.back, f.ahead)
    bend, na, nb = bends[:rows], arms_back[:rows], arms_ahead[:rows]
    wide, wa, wb = bends[rows:], arms_back[rows:], arms_ahead[rows:]
    real = (na >= k_min * sp * 0.8) & (nb >= k_min * sp * 0.8)
    concentrated = wide <= bend * f.allowed_growth
    # a corner joins at least one straight arm; a tight curl (loop top) has none
    back_straight = wa >= f.straight_back
    ahead_straight = wb >= f.straight_ahead
    shaped = real & concentrated
    # a reversal that wider arms see no more of is a cusp, even between wobbly arms
    cusp = shaped & (bend >= params.corner_cusp_deg) & (wide <= CUSP_GROWTH * bend)
    good = (shaped & (back_straight | ahead_straight) & (bend >= bend_limit)) | cusp
    # two ruler-straight arms meeting: a corner however fast it was drawn and however
    # shallow (a line along the ground meeting a step's climb, a hat's corner); the
    # speed test and alpha_max are for corners on curves
    ruled = ((wa >= f.ruler_back) & (wb >= f.ruler_ahead) & f.long_arms
             & shaped & (bend >= params.corner_ruled_min_deg))
    best = np.maximum(0.0, np.where(good | ruled, bend, 0.0).max(axis=0))
    both = np.maximum(0.0, np.where(ruled, bend, 0.0).max(axis=0))
    # a footfall: the pen comes down to the ground and (nearly) stops before it goes
    # on along it, or stops on the ground before it climbs; the bend may be shallow
    # (a gentle fall into a line, thesis Figure 6.16) but the stop is unmistakable
    lands, fall, climb = _lands(x, y, idx, f.before, f.after, bend, params)
    # ...off a bump at least corner_footfall_drop_px tall (the segment's end is its top)
    drop = params.corner_footfall_drop_px
    tall = ((fall & (y[lo] - y[idx] >= drop) & (rise >= drop))
            | (climb & (y[hi] - y[idx] >= drop)))
    footfall = shaped & (back_straight | ahead_straight) & lands & tall
    foot = np.maximum(0.0, np.where(footfall, bend, 0.0).max(axis=0))
    return _pick(best, both, foot, x, y, t, lo, hi, k_max, params)


def _pick(best: np.ndarray, both: np.ndarray, foot: np.ndarray, x, y, t, lo: int, hi: int,
          k_max: int, params: SketchParams) -> tuple[list[int], set[int]]:
    """Strongest candidate per neighbourhood, then the speed and end-distance tests."""
    sp = params.resample_spacing_px
    edge = int(np.ceil(params.corner_min_part_px / sp))
    either = np.maximum(best, foot)
    order = np.argsort(-either, kind="stable").tolist()
    either, best, both = either.tolist(), best.tolist(), both.tolist()   # plain floats: quicker
    chosen: list[int] = []
    footfalls: set[int] = set()
    for j in order:
        if either[j] <= 0:
            break
        i = lo + j
        if i - lo < edge or hi - i < edge:
            continue
        if any(abs(i - c) <= k_max for c in chosen):
            continue
        if best[j] <= 0:       # only a footfall: the pen must all but have stopped here
            if not _stopped(t, i, lo, hi, params):
                continue
            chosen.append(i)
            footfalls.add(i)
            continue
        sharp = best[j] >= 180.0 - params.corner_sharp_deg or both[j] > 0
        if not sharp and not _slow(t, i, lo, hi, params, params.corner_speed_ratio):
            continue
        chosen.append(i)
    return sorted(chosen), footfalls


def _slow(t: np.ndarray, i: int, lo: int, hi: int, params: SketchParams, ratio: float) -> bool:
    """Thesis 4.2.3: was the pen slower here than ratio x the local mean?"""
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
    return speed <= ratio * mean


def footfall_at(x: np.ndarray, y: np.ndarray, t: np.ndarray, i: int, lo: int, hi: int,
                tops: tuple[float, float], rise: float, params: SketchParams) -> bool:
    """Is the joint i of two rough segments (within [lo, hi]) a footfall (_lands): a landing
    corner_footfall_drop_px below the top the fall began at, or a take-off as far below the
    top of the climb (tops: those two heights), the pen all but stopped there? rise: how
    far the pen climbed to the fall's top (see corner_cuts)."""
    k = 2 * max(1, int(round(params.corner_d_min_px / params.resample_spacing_px)))
    kb, ka = min(k, i - lo), min(k, hi - i)
    if kb < k // 2 or ka < k // 2:
        return False
    ax, ay = x[i] - x[i - kb], y[i] - y[i - kb]
    bx, by = x[i + ka] - x[i], y[i + ka] - y[i]
    norm = np.hypot(ax, ay) * np.hypot(bx, by)
    if norm <= 1e-9:
        return False
    bend = np.degrees(np.arccos(np.clip((ax * bx + ay * by) / norm, -1.0, 1.0)))
    lands, fall, climb = _lands(x, y, i, i - kb, i + ka, bend, params)
    drop = params.corner_footfall_drop_px
    tall = (fall and tops[0] - y[i] >= drop and rise >= drop) or (climb and tops[1] - y[i] >= drop)
    return bool(lands and tall and _stopped(t, i, lo, hi, params))


def _lands(x, y, i, before, after, bend, params: SketchParams):
    """The shape of a footfall at i (arrays or scalars): the lowest point around, a bend
    of corner_footfall_min_deg, and on one side a climb or fall at least half that steep
    (a landing from a fall, or a take-off into a climb, off a line along the ground)."""
    near = params.corner_footfall_low_px
    slope = np.tan(np.radians(params.corner_footfall_min_deg / 2))
    low = (y[i] <= y[before] + near) & (y[i] <= y[after] + near)
    fall = (y[before] - y[i] > near) & (y[before] - y[i] >= slope * np.abs(x[i] - x[before]))
    climb = (y[after] - y[i] > near) & (y[after] - y[i] >= slope * np.abs(x[after] - x[i]))
    return low & (fall | climb) & (bend >= params.corner_footfall_min_deg), fall, climb


def _stopped(t: np.ndarray, i: int, lo: int, hi: int, params: SketchParams) -> bool:
    """Did the pen all but stop near i: its slowest step within d_min either side slower than
    corner_footfall_speed_ratio x the local mean? (A stop lasts an instant; a window's mean
    speed would blur it away.)"""
    sp = params.resample_spacing_px
    w = max(1, int(round(params.corner_d_min_px / sp)))
    big = max(w + 1, int(round(params.corner_speed_window_px / sp)))
    a, b = max(lo, i - w), min(hi, i + w)
    A, B = max(lo, i - big), min(hi, i + big)
    dt_mean = t[B] - t[A]
    if dt_mean <= 0 or b <= a:
        return False
    slowest_dt = float(np.max(np.diff(t[a:b + 1])))
    mean_dt = dt_mean / (B - A)
    return slowest_dt * params.corner_footfall_speed_ratio >= mean_dt
