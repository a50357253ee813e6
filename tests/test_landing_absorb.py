"""Issue 16: a landing absorbs. From touch-down the knees bend as the centre of mass slows
from its contact speed, it holds low a moment, then it rises smoothly to standing; it does
not spring straight back up (thesis A.1 LANDING keeps the ground-contact velocity).

Measured on hand-made moves (tests/synth_helpers.motion) drawn as fast as children draw
them (the corpus's median jump takes 0.57 s, hop and leap 0.65 s, flips 1.3-1.5 s) and
slower, each both ways, performed as the app does (with the recovery to standing after
the stroke), at 60 fps, from the last frame in the air:

- v, d: the contact speed (the CoM's fall in the last frame in the air, px/s) and the
  depth (how far the CoM goes down after touch-down); slowing evenly from v over d takes
  2d/v (even_s);
- absorb: to the first frame within HOLD_PX of the CoM's lowest; low: to the last such
  frame (the hold at the bottom); rise: from there until the CoM is back within RISE_DONE
  of its drop below standing; landing: touch-down to standing (low + rise).

Before (1d25b67) every jump-like landing stood straight back up: rise 0.03-0.18 s (a jump
drawn in 0.6 s: absorbed in 0.03-0.05 s, stood 0.10-0.12 s later), landing 0.10-0.32 s
(0.53 s only for the jump-stomp's long slam); flips rose in 0.08-0.17 s. Real jumps
absorb in 0.1-0.2 s and rise in 0.2-0.4 s.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from bench.landing_check import touchdown_states
from doodles.motion.simulate import perform
from tests.synth_helpers import CHARACTER, SCENE, max_step, motion, sweep, touchdown_and_rest

RISE_MIN_S = 0.2         # the rise out of the landing crouch takes at least this (real: 0.2-0.4)
LANDING_MIN_S = 0.4      # ... and touch-down to standing at least this
EVEN_MIN = 0.5           # the absorb takes at least this share of 2d/v (it slows from the
                         # contact speed, never stops dead; a fast fall absorbs fast)
FLIP_RISE_MIN_S = 0.3    # a flip, landing from its tuck, rises at least this long
HOLD_PX = 2.0            # low: the CoM within this of its lowest
RISE_DONE = 0.1          # risen: within this share of its drop of standing (1 px at least)
HIPS_WINDOW_S = 0.1      # the hips' most along the ground in any this long (figures only)

JUMPS = [                # (kind, width, apex height, drawn s): a child's speed, and slower
    ("jump", 200, 150, 0.6), ("jump", 260, 200, 0.6), ("jump", 200, 150, 1.2),
    ("jump", 200, 150, 0.45), ("leap", 220, 150, 0.64), ("hop", 100, 80, 0.66),
    ("hop", 100, 80, 0.45), ("jump-stomp", 160, 170, 0.66)]
FLIPS = [("front-flip", 220, 200, 1.3, 1), ("back-flip", 220, 200, 1.5, 1),
         ("front-flip", 200, 180, 2.7, 1), ("back-flip", 240, 220, 2.0, 2)]
WAYS = ("right", "left")
TOUCHDOWN = touchdown_states()      # kind -> the state its flight touches down into


def absorb_figures(motions, frames) -> list[dict]:
    """Per airborne move, from its last frame in the air to the end of its recovery (see
    the module doc): v, depth, drop (lowest below standing), absorb_s, even_s, hold_frames,
    low_s, rise_s, landing_s, rise_speeds (px a frame, up), and along the ground the CoM's
    travel (com_total_px) and the hips' most in any HIPS_WINDOW_S (hips_window_px) and in
    all (hips_total_px)."""
    out = []
    for i, m in enumerate(motions):
        if m.kind not in TOUCHDOWN:
            continue
        k, end = touchdown_and_rest(frames, i, TOUCHDOWN[m.kind])
        k -= 1
        y = np.array([f.com[1] for f in frames[k:end + 1]])     # screen: + down
        sign = 1.0 if m.end[0] > m.start[0] else -1.0
        hips = sign * np.array([f.joints["pelvis"][0] for f in frames[k:end + 1]])
        v = (y[0] - frames[k - 1].com[1]) * 60.0
        low = int(np.argmax(y))
        held = [low, *_consecutive(np.flatnonzero(y >= y[low] - HOLD_PX), low)]
        first, last = min(held), max(held)
        depth = float(y[low] - y[0])
        drop = float(y[low] - y[-1])
        done = max(1.0, RISE_DONE * drop)
        risen = next(j for j in range(last, len(y)) if y[j] - y[-1] <= done)
        w = max(1, round(HIPS_WINDOW_S * 60.0))
        com = sign * np.array([f.com[0] for f in frames[k:end + 1]])
        out.append({"kind": m.kind, "v": float(v), "depth": depth, "drop": drop,
                    "absorb_s": first / 60.0, "even_s": 2.0 * depth / max(v, 1e-9),
                    "hold_frames": len(held), "low_s": last / 60.0,
                    "rise_s": (risen - last) / 60.0, "landing_s": risen / 60.0,
                    "rise_speeds": -np.diff(y[last:risen + 1]),
                    "com_total_px": float(com.max() - com.min()),
                    "hips_window_px": float(np.abs(hips[w:] - hips[:-w]).max()),
                    "hips_total_px": float(hips.max() - hips.min())})
    return out


def _consecutive(near, low):
    """The indices next to `low` in `near`, both ways, while they run on without a gap."""
    have = set(int(j) for j in near)
    for step in (-1, 1):
        j = low + step
        while j in have:
            yield j
            j += step


@functools.cache
def landed(kind: str, width: float, height: float, secs: float, way: str, loops: int = 0):
    """The move drawn `way` from x 400, performed with its recovery: its figures, frames."""
    x0, x1 = (400.0, 400.0 + width) if way == "right" else (400.0 + width, 400.0)
    m = motion(kind, x0, x1, height, secs, loops)
    frames, _ = perform([m], CHARACTER, SCENE, 60.0, recover=True)
    figures = absorb_figures([m], frames)
    assert len(figures) == 1
    return figures[0], frames


# every case rightwards and the first of each kind leftwards in the default run; the other
# leftward ones with the long checks
@pytest.mark.parametrize("kind,width,height,secs,way", sweep(
    [(*j, way) for way in WAYS for j in JUMPS],
    lambda kind, *size_way: size_way[-1] == "right"
    or next(j for j in JUMPS if j[0] == kind)[1:] == tuple(size_way[:-1])))
def test_a_jump_absorbs_its_landing_then_rises(kind, width, height, secs, way):
    """A real fall and crouch; the absorb slows from the contact speed (at least EVEN_MIN
    of 2d/v); the rise out of it takes RISE_MIN_S or more, touch-down to standing
    LANDING_MIN_S or more; no joint moves more than 40 px in a frame."""
    fig, frames = landed(kind, width, height, secs, way)
    assert fig["v"] > 300.0 and fig["depth"] > 10.0, fig
    assert fig["absorb_s"] >= EVEN_MIN * fig["even_s"], fig
    assert fig["rise_s"] >= RISE_MIN_S, fig
    assert fig["landing_s"] >= LANDING_MIN_S, fig
    assert max_step(frames) <= 40.0


# every flip rightwards and each kind's first leftwards in the default run (the others
# leftwards with the long checks)
@pytest.mark.parametrize("kind,width,height,secs,loops,way", sweep(
    [(*f, way) for way in WAYS for f in FLIPS],
    lambda kind, *size_way: size_way[-1] == "right"
    or next(f for f in FLIPS if f[0] == kind)[1:] == tuple(size_way[:-1])))
def test_a_flip_rises_out_of_its_landing(kind, width, height, secs, loops, way):
    """Both flips, both ways: the rise out of the landing crouch takes FLIP_RISE_MIN_S or
    more: the hips, behind the feet at touch-down, come over them in it (the absorb is a
    flip's own: it lands slowly, 2d/v is far longer than a jump's)."""
    fig, frames = landed(kind, width, height, secs, way, loops)
    assert fig["depth"] > 10.0, fig
    assert fig["rise_s"] >= FLIP_RISE_MIN_S, fig
    assert max_step(frames) <= 40.0
