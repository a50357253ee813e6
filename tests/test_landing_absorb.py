"""Issue 16: a landing absorbs. From touch-down the knees bend as the centre of mass slows
from its contact speed, it holds low a moment, then rises smoothly to standing; it does not
spring up (thesis A.1 LANDING keeps the ground-contact velocity). And a flip's landing does
not slide the hips sideways over the feet.

Measured on hand-made moves (tests/synth_helpers.motion) drawn as fast as children draw
them (the corpus's median jump takes 0.57 s, flips 1.3-1.5 s) and slower, each both ways,
performed as the app does (the recovery to standing after the stroke), at 60 fps:

- absorb: from the last frame in the air to the CoM's lowest point after touch-down;
- rise: from there until the CoM is back within RISE_DONE of its drop below standing;
- the contact speed v (the CoM's fall in the last frame in the air) and the depth d (how
  far the CoM goes down after touch-down): slowing evenly from v to rest over d takes 2d/v.

Before (1d25b67) a jump drawn in 0.6 s absorbed in 0.07 s and stood up 0.07 s later; a
front flip's hips slid 25-40 px over its feet in the rise (bench/landing_check.py --absorb
prints these figures for the corpus).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from synth_helpers import CHARACTER, SCENE, max_step, motion

from bench.landing_check import touchdown_states
from doodles.motion.simulate import perform

ABSORB_MIN_S = 0.1       # a real jump's landing absorbs in 0.1-0.2 s, rises in 0.2-0.4 s;
RISE_MIN_S = 0.2         # ... drawn as fast as a child draws it (0.6 s), at least the low end
FAST_ABSORB_MIN_S = 0.08  # ... a 0.45 s jump: its flight keeps its drawn time, the landing
FAST_RISE_MIN_S = 0.15    # gets what the wind-up may lend
EVEN = (0.6, 1.8)        # the absorb's time is within this of 2d/v (it slows from v evenly,
                         # not stopping dead, not sinking on after the fall is spent)
HOLD_PX = 2.0            # low: the CoM within this of its lowest
HIPS_WINDOW_S = 0.1      # a flip's hips move at most HIPS_PX along the ground in any 0.1 s
HIPS_PX = 10.0           # after touch-down (they slid 25-40 px over the feet as it stood)
HIPS_TOTAL_PX = 30.0     # ... and at most this in all (the CoM's own way on included)

JUMPS = [                # (kind, width, apex height, drawn s)
    ("jump", 200, 150, 0.6), ("jump", 260, 200, 0.6), ("jump", 200, 150, 1.2),
    ("leap", 220, 150, 0.64), ("hop", 100, 80, 0.66), ("jump-stomp", 160, 170, 0.66)]
FAST = [("jump", 200, 150, 0.45), ("hop", 100, 80, 0.45)]
FLIPS = [("front-flip", 220, 200, 1.3, 1), ("back-flip", 220, 200, 1.5, 1),
         ("front-flip", 200, 180, 2.7, 1), ("back-flip", 240, 220, 2.0, 2)]
WAYS = ("right", "left")
RISE_DONE = 0.1          # risen: the CoM within this share of its drop of standing (1 px at least)
TOUCHDOWN = touchdown_states()      # kind -> the state its flight touches down into


def absorb_figures(motions, frames) -> list[dict]:
    """Per airborne move: from its last frame in the air to the end of its recovery, the
    contact speed v (px/s, down), depth (px), absorb_s, even_s (2d/v), hold_frames (at the
    lowest, within 1 px of it), rise_s, rise_speeds (px a frame, up) and the hips' most
    along the ground in any HIPS_WINDOW_S (hips_window_px) and in all (hips_total_px)."""
    index = [f.motion_index for f in frames]
    out = []
    for i, m in enumerate(motions):
        if m.kind not in TOUCHDOWN:
            continue
        own = [k for k, j in enumerate(index) if j == i]
        k = next(k for k in own if frames[k].state.startswith(TOUCHDOWN[m.kind])) - 1
        end = own[-1]
        while end + 1 < len(frames) and index[end + 1] is None:
            end += 1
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
    """The move drawn `way` from x 400, performed with its recovery: its absorb figures."""
    x0, x1 = (400.0, 400.0 + width) if way == "right" else (400.0 + width, 400.0)
    m = motion(kind, x0, x1, height, secs, loops)
    frames, _ = perform([m], CHARACTER, SCENE, 60.0, recover=True)
    figures = absorb_figures([m], frames)
    assert len(figures) == 1
    return figures[0], frames


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind,width,height,secs", JUMPS)
def test_a_jump_absorbs_its_landing_then_rises(kind, width, height, secs, way):
    """Drawn at a child's speed: the absorb takes at least ABSORB_MIN_S, about 2d/v (it
    slows from the contact speed evenly), the rise at least RISE_MIN_S."""
    fig, frames = landed(kind, width, height, secs, way)
    assert fig["v"] > 300.0 and fig["depth"] > 10.0, fig        # a real fall, a real crouch
    assert fig["absorb_s"] >= ABSORB_MIN_S, fig
    assert EVEN[0] <= fig["absorb_s"] / fig["even_s"] <= EVEN[1], fig
    assert fig["rise_s"] >= RISE_MIN_S, fig
    assert max_step(frames) <= 40.0


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind,width,height,secs", FAST)
def test_a_jump_drawn_faster_still_absorbs(kind, width, height, secs, way):
    fig, _ = landed(kind, width, height, secs, way)
    assert fig["absorb_s"] >= FAST_ABSORB_MIN_S, fig
    assert fig["rise_s"] >= FAST_RISE_MIN_S, fig


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind,width,height,secs", JUMPS[:3])
def test_the_rise_is_smooth_from_a_low_hold(kind, width, height, secs, way):
    """At the bottom the CoM holds low (within HOLD_PX for at least two frames) and then
    rises without a jolt: its upward speed grows and falls once (no second push)."""
    fig, _ = landed(kind, width, height, secs, way)
    assert fig["hold_frames"] >= 2, fig
    up = fig["rise_speeds"]                       # px per frame, + up, from the lowest point
    peak = int(np.argmax(up))
    assert np.all(np.diff(up[:peak + 1]) >= -0.3) and np.all(np.diff(up[peak:]) <= 0.3), up


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind,width,height,secs,loops", FLIPS)
def test_a_flip_lands_without_sliding_the_hips(kind, width, height, secs, loops, way):
    """After a flip's touch-down the hips move at most HIPS_PX along the ground in any
    HIPS_WINDOW_S, HIPS_TOTAL_PX in all; and the landing absorbs as a jump's does."""
    fig, _ = landed(kind, width, height, secs, way, loops)
    assert fig["hips_window_px"] <= HIPS_PX, fig
    assert fig["hips_total_px"] <= HIPS_TOTAL_PX, fig
    assert fig["absorb_s"] >= ABSORB_MIN_S and fig["rise_s"] >= RISE_MIN_S, fig
