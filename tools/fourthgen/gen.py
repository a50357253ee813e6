#!/usr/bin/env python3
"""fourthgen: an independent, labelled test-doodle generator for Motion Doodles.

Written WITHOUT reading the analyser (doodles/sketch, doodles/motion/parse*), the
`sketch:` config section or the other generators.  Only SPEC.md, the thesis (ch. 4,
Table 4.2), the real finger strokes in touch-gestures.json and the black-box output of
`python main.py scene --json` / `analyze --json` were used.

Model (see README.md):
  1. a doodle is planned as a child would draw it: a list of gesture shapes
     (arcs, ℓ-loops, rolling-wheel loops, spikes, hats, ground lines) laid end to end on
     the ground line, each with its own size / lopsidedness / flatness;
  2. a *target* runs along the ideal path with a speed from the two-thirds power law
     (v = K * curvature^(-1/3)), near-stops at corners / spike tips / footfalls,
     acceleration limits and optional hesitations (0.1-0.5 s dwell);
  3. the *pen* is a slightly under-damped spring (2nd order) chasing the target, which
     gives lag, rounding, overshoot and small corrective hooks; low-frequency wobble and
     8-12 Hz tremor are added, plus a pen-down skid and a pen-up flick / finger-lift tail;
  4. a device model samples the pen: mouse (60-125 Hz, jittery, coalesced events,
     skipped intervals, no events when still), touchpad (pointer acceleration and
     sub-pixel rounding), finger (~110 Hz split-frame timing, centroid noise, repeated
     points, lift tail, as measured in touch-gestures.json), stylus (200 Hz, smooth).
  5. every label is re-measured on the final integer points; doodles whose measured
     geometry falls in a grey zone or leaves the screen are redrawn.

Usage: python tools/fourthgen/gen.py --seed 1 --out /tmp/fg1 [--count 300]
"""
from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np

# ---------------------------------------------------------------------------------------
# Scene: HARD-CODED from `python main.py scene --json` (default level):
# {"width": 1280, "height": 720, "ground_y": 620.0, "start_x": 200.0,
#  "jump_threshold": 84.0, "max_step_length": 128.481}
SCENE = dict(width=1280, height=720, ground_y=620.0, start_x=200.0,
             jump_threshold=84.0, max_step_length=128.481)
W_SCR, H_SCR, GROUND = SCENE["width"], SCENE["height"], SCENE["ground_y"]
JT, MSL = SCENE["jump_threshold"], SCENE["max_step_length"]
MARGIN = 0.15
STEP_H_MAX = JT / (1 + MARGIN)      # 73.0  apex height of a step must stay below this
JUMP_H_MIN = JT * (1 + MARGIN)      # 96.6  apex height of a (height-)jump must exceed this
STEP_W_MAX = MSL / (1 + MARGIN)     # 111.7 span of a step / shuffle line below this
JUMP_W_MIN = MSL * (1 + MARGIN)     # 147.8 span of a (length-)jump / slide above this
EDGE = 6                            # points must stay this far inside the screen

DT = 0.001                          # pen simulation step (s)


# ---------------------------------------------------------------------------------------
# small helpers
def smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3 - 2 * u)


def resample(pts, ds=1.0):
    """Uniform arclength resampling of a polyline (N,2)."""
    d = np.hypot(*np.diff(pts, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(d)])
    n = max(2, int(math.ceil(s[-1] / ds)) + 1)
    si = np.linspace(0, s[-1], n)
    return np.stack([np.interp(si, s, pts[:, 0]), np.interp(si, s, pts[:, 1])], 1), si


def u_in(rng, lo, hi, bias=None, spread=0.28):
    """Uniform in [lo,hi]; with a doodle-level bias in [0,1], cluster around it."""
    if bias is None:
        return float(rng.uniform(lo, hi))
    u = float(np.clip(bias + spread * rng.standard_normal(), 0.0, 1.0))
    return lo + (hi - lo) * u


def band_noise(rng, t, f_lo, f_hi, amp, n=4):
    """Sum of n random sinusoids (2D), RMS about amp per axis."""
    out = np.zeros((len(t), 2))
    for ax in range(2):
        for _ in range(n):
            f = rng.uniform(f_lo, f_hi)
            out[:, ax] += (np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
                           * rng.uniform(0.5, 1.0))
    out *= amp / math.sqrt(n * 0.35)
    return out


def bow(u, amount):
    """A bump 0 at both ends, `amount` in the middle (for slightly bowed 'straight' lines)."""
    return amount * 4 * u * (1 - u)


# ---------------------------------------------------------------------------------------
# Gesture shapes.  Local frame: x forward (in the gesture's drawing direction), h up
# (height above the ground).  Every shape starts at (0,0) and ends at (W,0).
# Each returns (pts (N,2), corners [(i_local, stop_fraction)]).
def shape_arc(g):
    W, H, f, p, beta = g["W"], g["H"], g["f"], g["p"], g["beta"]
    phi = np.linspace(0, np.pi, 500)
    X = (1 - beta) * (1 - np.cos(phi)) / 2 + beta * phi / np.pi
    Y = np.sin(phi) ** (2.0 / p)
    x = np.where(X < 0.5, X / 0.5 * f, f + (X - 0.5) / 0.5 * (1 - f)) * W
    return np.stack([x, Y * H], 1), []


def shape_spike(g):
    W, H, f, b = g["W"], g["H"], g["f"], g["bow"]
    u = np.linspace(0, 1, 200)
    tip = np.array([f * W, H])
    up = np.outer(u, tip)
    dn = tip + np.outer(u, np.array([W, 0]) - tip)
    # slight bowing of each leg (perpendicular)
    for seg, a, bb in ((up, np.zeros(2), tip), (dn, tip, np.array([W, 0.0]))):
        d = bb - a
        nrm = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-9)
        seg += np.outer(bow(u, b * np.linalg.norm(d)), nrm)
    pts = np.concatenate([up, dn[1:]])
    return pts, [(199, g["tip_stop"])]


def shape_hat(g):
    H, top, s1, s2 = g["H"], g["top"], g["s1"], g["s2"]
    W = s1 + top + s2
    c = [np.array(v, float) for v in ((0, 0), (s1, H), (s1 + top, H + g["tilt"] * top), (W, 0))]
    segs, corners, n0 = [], [], 0
    for k in range(3):
        a, b = c[k], c[k + 1]
        n = 150
        u = np.linspace(0, 1, n)
        seg = a + np.outer(u, b - a)
        d = b - a
        nrm = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-9)
        seg += np.outer(bow(u, g["bow"][k] * np.linalg.norm(d)), nrm)
        if k:
            seg = seg[1:]
        segs.append(seg)
        n0 += len(seg)
        if k < 2:
            corners.append((n0 - 1, g["corner_stop"]))
    return np.concatenate(segs), corners


def shape_line(g):
    L = g["L"]
    u = np.linspace(0, 1, max(50, int(L)))
    return np.stack([u * L, bow(u, g["bow"] * L)], 1), []


def shape_uploop(g):
    """Cursive ℓ (ℓℓℓ): x = aθ + b sinθ, h = lift(θ) + H/2 (1 - cosθ), θ in [0, 2πn]."""
    n, H, b, a, lift = g["n"], g["H"], g["b"], g["a"], g["lift"]
    th = np.linspace(0, 2 * np.pi * n, 500 * n)
    x = a * th + b * np.sin(th)
    env = np.sin(np.pi * th / th[-1]) ** 2 if n > 1 else 0 * th
    h = lift * env + H / 2 * (1 - np.cos(th))
    # cursive lead-in: begin slightly into the first turn, end slightly before the last
    pts = np.stack([x, h], 1)
    return pts, []


def shape_downloop(g):
    """Rolling wheel: x = aθ - b sinθ, h = c(θ) - H/2 cosθ, θ in [π/2, 2πn + 3π/2]."""
    n, H, b, a, lift = g["n"], g["H"], g["b"], g["a"], g["lift"]
    t0, t1 = np.pi / 2, 2 * np.pi * n + 1.5 * np.pi
    th = np.linspace(t0, t1, 600 * (n + 1))
    x = a * (th - t0) - b * (np.sin(th) - 1)
    cmid = lift + H / 2
    r = g.get("ramp", 1.5 * np.pi)             # how long the lead-in / lead-out take (rad)
    c = cmid * (smoothstep((th - t0) / r) - smoothstep((th - (t1 - r)) / r))
    h = c - H / 2 * np.cos(th)
    return np.stack([x, h], 1), []


SHAPES = {"arc": shape_arc, "spike": shape_spike, "hat": shape_hat, "line": shape_line,
          "up-loop": shape_uploop, "down-loop": shape_downloop}


# ---------------------------------------------------------------------------------------
# Gesture parameter sampling (sizes are kept >= 15 % away from both thresholds)
def g_step_arc(rng, style, bias):
    f = {"walk": (0.44, 0.56), "tiptoe": (0.05, 0.2), "stomp": (0.8, 0.95)}[style]
    W = u_in(rng, 40, 100, bias)
    H = max(min(u_in(rng, 18, 62, bias), 1.3 * W), 0.25 * W)   # not so flat it reads as a line
    p = rng.uniform(1.4, 2.7) if style == "walk" else rng.uniform(1.3, 2.1)
    return dict(kind="arc", role="step", style=style, W=W, H=H, f=rng.uniform(*f), p=p,
                beta=rng.uniform(0, 0.35))


def g_jump_arc(rng, bias):
    if rng.random() < 0.15:       # long, low jump: a step would not reach that far
        W = u_in(rng, 170, 300, bias)
        H = max(u_in(rng, 35, 62, bias), 0.2 * W)
        how, p = "far", rng.uniform(1.5, 2.2)
    else:
        H = u_in(rng, 115, 320, bias)
        W = float(np.clip(u_in(rng, 60, 380, bias) * rng.uniform(0.7, 1.2), 0.4 * H, 3.2 * H))
        how, p = "high", rng.uniform(1.5, 3.0)
    return dict(kind="arc", role="jump", how=how, W=W, H=H, f=rng.uniform(0.38, 0.62),
                p=p, beta=rng.uniform(0, 0.3))


def g_spike(rng, big, bias):
    if big:
        H, W = u_in(rng, 115, 300, bias), u_in(rng, 40, 240, bias)
    else:
        W = u_in(rng, 28, 100, bias)
        H = max(min(u_in(rng, 22, 62, bias), 1.6 * W), W / 2.6)   # tip angle <= ~105 deg
    return dict(kind="spike", role="jump" if big else "step", W=W, H=H,
                f=rng.uniform(0.35, 0.65), bow=rng.uniform(-0.02, 0.02),
                tip_stop=rng.uniform(0.02, 0.12))


def g_hat(rng, bias):
    H = u_in(rng, 28, 160, bias)
    return dict(kind="hat", H=H, top=u_in(rng, 35, 160, bias), s1=H * rng.uniform(-0.05, 0.35),
                s2=H * rng.uniform(-0.05, 0.35), tilt=rng.uniform(-0.04, 0.04),
                bow=[rng.uniform(-0.03, 0.03) for _ in range(3)],
                corner_stop=rng.uniform(0.04, 0.2))


def g_line(rng, long, bias, reverse=False, L=None):
    if L is None:
        L = u_in(rng, 170, 520, bias) if long else u_in(rng, 32, 95, bias)
    return dict(kind="line", role="slide" if long else "shuffle", L=L, reverse=reverse,
                bow=rng.uniform(-0.018, 0.018))


def g_uploop(rng, bias):
    n = int(rng.choice([1, 2, 3], p=[0.6, 0.28, 0.12]))
    H = u_in(rng, 75, 240, bias)
    b = H * rng.uniform(0.15, 0.3)
    return dict(kind="up-loop", n=n, H=H, b=b, a=b / rng.uniform(1.7, 2.8),
                lift=H * rng.uniform(0.05, 0.2))


def g_downloop(rng, bias):
    n = int(rng.choice([1, 2, 3], p=[0.65, 0.25, 0.10]))
    H = u_in(rng, 60, 190, bias) / (1 + 0.25 * (n - 1))
    b = H / 2 * rng.uniform(0.8, 1.2)
    return dict(kind="down-loop", n=n, H=H, b=b, a=b / rng.uniform(2.6, 5.0),
                lift=rng.uniform(3, 30), ramp=rng.uniform(1.0, 1.5) * np.pi)


# ---------------------------------------------------------------------------------------
# Scenarios: each returns a list of gesture specs (in drawing order)
def sc_steps(style):
    def f(rng, bias):
        k = int(rng.integers(2, 6)) if style == "walk" else int(rng.integers(1, 5))
        if style == "mixed-steps":
            sts = list(rng.choice(["walk", "tiptoe", "stomp"], size=max(k, 2)))
            return [g_step_arc(rng, s, bias) for s in sts]
        return [g_step_arc(rng, style, bias) for _ in range(k)]
    return f


def sc_jump(rng, bias):
    return [g_jump_arc(rng, bias) for _ in range(int(rng.choice([1, 2], p=[0.7, 0.3])))]


def sc_leap(rng, bias):
    gs = [g_step_arc(rng, str(rng.choice(["walk", "walk", "tiptoe", "stomp"])), bias)
          for _ in range(int(rng.integers(1, 4)))]
    gs.append(g_jump_arc(rng, bias))
    if rng.random() < 0.4:
        gs.append(g_step_arc(rng, "walk", bias))
    return gs


def sc_moonwalk(rng, bias):
    gs = [g_step_arc(rng, "walk", bias)
          for _ in range(int(rng.choice([0, 1, 2], p=[0.5, 0.3, 0.2])))]
    a1 = g_step_arc(rng, "walk", bias)
    back = g_line(rng, False, bias, reverse=True, L=rng.uniform(26, min(90, 0.95 * a1["W"] + 20)))
    gs += [a1, back, g_step_arc(rng, "walk", bias)]
    return gs


def sc_hop(rng, bias):
    return [g_hat(rng, bias) for _ in range(int(rng.choice([1, 2, 3], p=[0.45, 0.35, 0.2])))]


def sc_shuffle(rng, bias):
    k = int(rng.choice([1, 2, 3, 4], p=[0.25, 0.35, 0.25, 0.15]))
    gs = [g_step_arc(rng, "walk", bias)] if rng.random() < 0.25 else []
    return gs + [dict(g_line(rng, False, bias), pause_after=(j < k - 1)) for j in range(k)]


def sc_slide(rng, bias):
    gs = [g_step_arc(rng, "walk", bias)
          for _ in range(int(rng.choice([0, 1, 2], p=[0.5, 0.3, 0.2])))]
    return gs + [g_line(rng, True, bias)]


def sc_loop(kind):
    def f(rng, bias):
        gs = [g_step_arc(rng, "walk", bias)
              for _ in range(int(rng.choice([0, 1, 2], p=[0.5, 0.3, 0.2])))]
        return gs + [g_uploop(rng, bias) if kind == "up-loop" else g_downloop(rng, bias)]
    return f


def sc_spikes(big):
    def f(rng, bias):
        k = int(rng.integers(1, 3)) if big else int(rng.integers(1, 5))
        return [g_spike(rng, big, bias) for _ in range(k)]
    return f


def sc_story(rng, bias):
    """A free mix of 3-6 gestures, obeying the rules that keep labels unambiguous."""
    k = int(rng.integers(3, 7))
    gs = []
    for _ in range(k):
        prev = gs[-1] if gs else None
        opts = ["step", "step", "spike", "bigspike", "hat", "uploop", "downloop", "slide"]
        if prev is None or (prev["kind"] == "arc" and prev["role"] in ("step", "jump")):
            opts.append("jump")       # start -> jump, after a jump -> jump, after a step -> leap
        if prev is not None and prev["kind"] == "line":
            opts.remove("slide")      # no two lines in a row without a pause
        if prev is not None and prev["kind"] == "up-loop":
            opts.remove("uploop")     # ℓ ℓ would read as one ℓℓ gesture
        if prev is not None and prev["kind"] == "down-loop":
            opts.remove("downloop")
        o = str(rng.choice(opts))
        if o == "step":
            gs.append(g_step_arc(rng, str(rng.choice(["walk", "walk", "tiptoe", "stomp"])), bias))
        elif o == "jump":
            gs.append(g_jump_arc(rng, bias))
        elif o == "spike":
            gs.append(g_spike(rng, False, bias))
        elif o == "bigspike":
            gs.append(g_spike(rng, True, bias))
        elif o == "hat":
            gs.append(g_hat(rng, bias))
        elif o == "uploop":
            gs.append(g_uploop(rng, bias))
        elif o == "downloop":
            gs.append(g_downloop(rng, bias))
        else:
            gs.append(g_line(rng, True, bias))
    return gs


SCENARIOS = [  # name, builder, weight
    ("walk", sc_steps("walk"), 3), ("tiptoe", sc_steps("tiptoe"), 2),
    ("stomp", sc_steps("stomp"), 2), ("mixed-steps", sc_steps("mixed-steps"), 2),
    ("jump", sc_jump, 2), ("step-leap", sc_leap, 2),
    ("moonwalk", sc_moonwalk, 2), ("hop", sc_hop, 2), ("shuffle", sc_shuffle, 2),
    ("slide", sc_slide, 2), ("up-loop", sc_loop("up-loop"), 2),
    ("down-loop", sc_loop("down-loop"), 2),
    ("stiff-walk", sc_spikes(False), 2), ("jump-stomp", sc_spikes(True), 1.5),
    ("story", sc_story, 3),
]


# ---------------------------------------------------------------------------------------
# Labels (SPEC 4-5, erratum applied)
def labels_for(gs, dirsign):
    gest, mot = [], []
    for g in gs:
        d = dirsign * (-1 if g.get("reverse") else 1)
        loops = g.get("n", 0) if g["kind"] in ("up-loop", "down-loop") else 0
        gest.append({"kind": g["kind"], "direction": "right" if d > 0 else "left", "loops": loops})
    i = 0
    prev_motion = None
    while i < len(gs):
        g = gs[i]
        if (g["kind"] == "arc" and g["role"] == "step" and i + 2 < len(gs)
                and gs[i + 1]["kind"] == "line" and gs[i + 1].get("reverse")
                and gs[i + 2]["kind"] == "arc" and gs[i + 2]["role"] == "step"):
            m = {"kind": "moonwalk", "loops": 0}
            i += 3
        else:
            k = g["kind"]
            if k == "arc":
                if g["role"] == "step":
                    m = {"kind": g["style"], "loops": 0}
                else:
                    leap = prev_motion in ("walk", "tiptoe", "stomp")
                    m = {"kind": "leap" if leap else "jump", "loops": 0}
            elif k == "spike":
                m = {"kind": "jump-stomp" if g["role"] == "jump" else "stiff-walk", "loops": 0}
            elif k == "hat":
                m = {"kind": "hop", "loops": 0}
            elif k == "line":
                m = {"kind": "slide" if g["role"] == "slide" else "shuffle", "loops": 0}
            else:
                ltr = dirsign > 0
                if k == "up-loop":
                    kind = "back-flip" if ltr else "front-flip"
                else:
                    kind = "front-flip" if ltr else "back-flip"
                m = {"kind": kind, "loops": g["n"]}
            i += 1
        mot.append(m)
        prev_motion = m["kind"]
    return gest, mot


# ---------------------------------------------------------------------------------------
# Drawers and devices
DRAWERS = {
    # K: power-law gain, vm: vmax/K, om: omega, ze: zeta, wob: wobble, tre: tremor,
    # hes: hesitation probability at a footfall
    "child":    dict(K=(55, 135), vm=(5.5, 8), om=(20, 34), ze=(0.55, 0.85),
                     wob=(0.6, 2.2), tre=(0.25, 0.75), hes=0.35),
    "parent":   dict(K=(100, 210), vm=(6, 9), om=(26, 44), ze=(0.6, 0.9),
                     wob=(0.3, 1.3), tre=(0.2, 0.6), hes=0.15),
    "animator": dict(K=(150, 300), vm=(6.5, 10), om=(34, 60), ze=(0.65, 0.95),
                     wob=(0.15, 0.7), tre=(0.12, 0.35), hes=0.07),
}
DEVICE_P = {"child": {"mouse": 0.35, "touchpad": 0.2, "finger": 0.35, "stylus": 0.1},
            "parent": {"mouse": 0.35, "touchpad": 0.35, "finger": 0.2, "stylus": 0.1},
            "animator": {"mouse": 0.25, "touchpad": 0.15, "finger": 0.1, "stylus": 0.5}}


def build_path(gs, dirsign, x0, fheights):
    """Lay gestures end to end.  Returns screen-space ideal path (x, h up) resampled at
    1 px, gesture boundary indices, corner list [(idx, stop)], pause list [(idx, sec)]."""
    pieces, corners, bounds = [], [], [0]
    x = x0
    n_acc = 0
    for j, g in enumerate(gs):
        pts, cs = SHAPES[g["kind"]](g)
        pts = pts.copy()
        W = pts[-1, 0]
        d = dirsign * (-1 if g.get("reverse") else 1)
        if g["kind"] not in ("up-loop", "down-loop"):
            u = np.clip(pts[:, 0] / W, 0, 1)
        else:
            u = np.linspace(0, 1, len(pts))
        h = pts[:, 1] - pts[-1, 1] * u + fheights[j] * (1 - u) + fheights[j + 1] * u
        xs = x + d * pts[:, 0]
        seg = np.stack([xs, h], 1)
        if j:
            seg = seg[1:]
            cs = [(i - 1, s) for i, s in cs]
        for i, s in cs:
            corners.append((n_acc + i, s))
        pieces.append(seg)
        n_acc += len(seg)
        bounds.append(n_acc - 1)
        x = xs[-1]
    raw = np.concatenate(pieces)
    # resample at 1 px, mapping key indices
    dseg = np.hypot(*np.diff(raw, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(dseg)])
    P, si = resample(raw, 1.0)

    def to_new(i):
        return int(np.argmin(np.abs(si - s[i])))

    return P, [to_new(b) for b in bounds], [(to_new(i), st) for i, st in corners]


def plan_speed(P, corners, pauses, K, vmax, acc, rng):
    n = len(P)
    w = 4
    ang = np.zeros(n)
    for i in range(w, n - w):
        a = P[i] - P[i - w]
        b = P[i + w] - P[i]
        ang[i] = abs(math.atan2(a[0] * b[1] - a[1] * b[0], a @ b))
    kappa = ang / (2 * w)
    kappa = np.convolve(kappa, np.ones(5) / 5, mode="same")
    v = np.minimum(K * (kappa + 1 / 500.0) ** (-1 / 3), vmax)
    # slow, correlated speed fluctuation
    tt = np.arange(n) / 200.0
    v *= 1 + 0.12 * np.sin(2 * np.pi * tt * rng.uniform(0.5, 1.5) + rng.uniform(0, 6)) \
        + 0.06 * np.sin(2 * np.pi * tt * rng.uniform(2, 4) + rng.uniform(0, 6))
    for i, st in corners:                      # near-stop at corners, tips and footfalls
        v[max(0, i - 1):i + 2] = np.minimum(v[max(0, i - 1):i + 2], st * vmax)
    v[0] = v[-1] = 0.0
    for i, _ in pauses:
        v[i] = 0.0
    for i in range(1, n):                      # acceleration limit, forward
        v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2 * acc))
    for i in range(n - 2, -1, -1):             # and backward (braking)
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2 * acc * 1.2))
    vv = np.maximum(0.5 * (v[1:] + v[:-1]), 6.0)
    dt = 1.0 / vv
    for i, sec in pauses:
        dt[min(i, n - 2)] += sec
    for i, st in corners:                      # the hand stops briefly at a sharp corner
        dt[min(i, n - 2)] += rng.uniform(0.012, 0.05) * (1.0 if st < 0.25 else 0.3)
    T = np.concatenate([[0.0], np.cumsum(dt)])
    return T


def simulate_pen(P, T, dr, dev, rng):
    """Critically/under-damped spring chasing the target moving along P at times T."""
    t_end = T[-1]
    tail = rng.uniform(0.04, 0.16)
    tg = np.arange(0, t_end + tail, DT)
    tx = np.interp(tg, T, P[:, 0])
    ty = np.interp(tg, T, P[:, 1])
    target = np.stack([tx, ty], 1)
    # target speed (for mouse: still hand -> no tremor)
    sp = np.hypot(*np.gradient(target, DT, axis=0).T)
    wob = band_noise(rng, tg, 0.6, 3.0, rng.uniform(*dr["wob"]))
    tre = band_noise(rng, tg, 7.5, 12.0, rng.uniform(*dr["tre"]), n=3)
    tre *= (0.6 + 0.4 * np.sin(2 * np.pi * 0.7 * tg + rng.uniform(0, 6)))[:, None]
    if dev == "mouse":
        tre *= 0.5
        still = np.clip(sp / 40.0, 0, 1)[:, None]
        tre *= still
        wob = wob * still + wob[0] * 0
    target = target + wob + tre
    om, ze = rng.uniform(*dr["om"]), rng.uniform(*dr["ze"])
    px, py = float(target[0, 0]), float(target[0, 1])
    # pen-down skid: a small initial slip in a random-ish direction
    sk = {"mouse": 30, "touchpad": 80, "finger": 160, "stylus": 120}[dev] * rng.uniform(0, 1.4)
    a0 = rng.uniform(0, 2 * np.pi)
    vx, vy = sk * math.cos(a0), sk * math.sin(a0)
    out = np.empty_like(target)
    o2, c2 = om * om, 2 * ze * om
    for i in range(len(tg)):
        ax = o2 * (target[i, 0] - px) - c2 * vx
        ay = o2 * (target[i, 1] - py) - c2 * vy
        vx += ax * DT
        vy += ay * DT
        px += vx * DT
        py += vy * DT
        out[i, 0] = px
        out[i, 1] = py
    # pen-up: stylus flick / finger-lift tail / mouse release twitch
    if dev == "stylus" and rng.random() < 0.7:
        k = int(rng.uniform(12, 25))
        vel = out[-1] - out[-6]
        d = vel / (np.linalg.norm(vel) + 1e-9) if np.linalg.norm(vel) > 0.3 else np.array([0, 1.0])
        d = d + np.array([0, 0.6])
        d /= np.linalg.norm(d)
        out[-k:] += np.outer(smoothstep(np.linspace(0, 1, k)) * rng.uniform(1.5, 6), d)
    elif dev == "finger":
        k = int(rng.uniform(30, 80))
        d = rng.normal(size=2) + np.array([0, -0.7])       # roll-off: mostly downwards on screen
        d /= np.linalg.norm(d)
        out[-k:] += np.outer(np.sqrt(np.linspace(0, 1, k)) * rng.uniform(0.8, 4), d)
    elif dev == "touchpad" and rng.random() < 0.5:
        k = int(rng.uniform(15, 40))
        d = rng.normal(size=2)
        d /= np.linalg.norm(d)
        out[-k:] += np.outer(np.linspace(0, 1, k) * rng.uniform(0.5, 3), d)
    return tg, out


def sample_device(tg, pen, dev, rng):
    """Return list of (x_screen:int, y_screen:int, t:float) events."""
    T = tg[-1]
    ev_t = []
    if dev == "mouse":
        rate = rng.uniform(60, 125)
        t = 0.0
        while t < T:
            ev_t.append(t)
            t += max(0.002, (1 / rate) * (1 + 0.15 * rng.standard_normal())
                     + (0.004 * rng.random() if rng.random() < 0.1 else 0))
    elif dev == "touchpad":
        rate = rng.uniform(80, 125)
        t = 0.0
        while t < T:
            ev_t.append(t)
            t += (1 / rate) * (1 + 0.05 * rng.standard_normal())
    elif dev == "finger":
        t = 0.0
        ev_t.append(0.0)
        t = rng.uniform(0.019, 0.045)
        split_p = rng.uniform(0.4, 0.7)
        while t < T:
            ev_t.append(t)
            if rng.random() < split_p:
                ev_t.append(t + rng.uniform(0.001, 0.009))
            t += rng.choice([0.009, 0.010, 0.010, 0.010, 0.011, 0.012])
    else:  # stylus
        t = 0.0
        while t < T:
            ev_t.append(t)
            t += 0.005 + 0.0002 * rng.standard_normal()
    ev_t = np.array(sorted(e for e in ev_t if e <= T))
    xs = np.interp(ev_t, tg, pen[:, 0])
    hs = np.interp(ev_t, tg, pen[:, 1])
    X, Y = xs, GROUND - hs                       # screen (y down)

    if dev == "touchpad":                        # pointer acceleration on finger deltas
        d = np.diff(np.stack([X, Y], 1), axis=0)
        dtv = np.maximum(np.diff(ev_t), 1e-3)
        v = np.hypot(*d.T) / dtv
        g_lo, g_hi = rng.uniform(0.7, 0.9), rng.uniform(1.15, 1.6)
        v1, v2 = rng.uniform(60, 150), rng.uniform(600, 1200)
        g = g_lo + (g_hi - g_lo) * smoothstep((v - v1) / (v2 - v1))
        g = np.convolve(g, np.ones(3) / 3, mode="same")
        g *= np.sum(np.hypot(*d.T)) / max(1e-9, np.sum(g * np.hypot(*d.T)))   # user adapts
        dd = d * g[:, None]
        trunc = rng.random() < 0.35              # driver truncates sub-pixel deltas
        tau = rng.uniform(0.2, 0.5)              # the user watches the cursor and corrects
        aim = np.stack([X, Y], 1)
        out = [aim[0].copy()]
        carry = np.zeros(2)
        for k in range(len(dd)):
            q = dd[k] + (aim[k] - out[-1]) * min(1.0, dtv[k] / tau)
            if trunc:
                q = q + carry
                iq = np.trunc(q)
                carry = (q - iq) * 0.5
                q = iq
            out.append(out[-1] + q)
        XY = np.array(out)
        X, Y = XY[:, 0], XY[:, 1]
    if dev == "finger":                          # contact-centroid noise
        X = X + 0.3 * rng.standard_normal(len(X))
        Y = Y + 0.3 * rng.standard_normal(len(Y))
    Xi = np.round(X).astype(int)
    Yi = np.round(Y).astype(int)
    ev = []
    for k in range(len(ev_t)):
        x, y, t = int(Xi[k]), int(Yi[k]), float(ev_t[k])
        if ev and dev in ("mouse", "touchpad") and (x, y) == ev[-1][:2] and k < len(ev_t) - 1:
            continue                             # no motion -> no event
        if (ev and dev == "finger" and (x, y) == ev[-1][:2] and rng.random() < 0.6
                and k < len(ev_t) - 1):
            continue                             # touch screens repeat some stationary points
        ev.append([x, y, t])
    if dev == "mouse":
        out = []
        k = 0
        while k < len(ev):
            r = rng.random()
            if r < 0.04 and k + 2 < len(ev):     # coalesced: 2-3 events, one timestamp
                m = int(rng.integers(2, 4))
                grp = ev[k:k + m]
                for e in grp:
                    out.append([e[0], e[1], grp[-1][2]])
                k += m
            elif r < 0.07 and 0 < k < len(ev) - 1:
                k += 1                           # skipped interval (event lost)
            else:
                out.append(ev[k])
                k += 1
        ev = out
    if dev == "finger":                          # lift: last event repeats after 15-30 ms
        ev.append([ev[-1][0], ev[-1][1], ev[-1][2] + rng.uniform(0.015, 0.030)])
    t0 = ev[0][2]
    res, last = [], -1.0
    for x, y, t in ev:
        tm = round(max(t - t0, last), 3)
        res.append([x, y, tm])
        last = tm
    return res


# ---------------------------------------------------------------------------------------
# Verification on the final integer points
def seg_intersections(pts, min_gap_len):
    """Count crossings between segments whose path distance apart >= min_gap_len."""
    p = np.asarray(pts, float)
    # drop repeated points
    keep = np.concatenate([[True], np.any(np.diff(p, axis=0) != 0, axis=1)])
    p = p[keep]
    if len(p) < 4:
        return 0
    a, b = p[:-1], p[1:]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])
    n = len(a)
    cnt = 0
    d = b - a
    for i in range(n):
        j0 = np.searchsorted(s, s[i + 1] + min_gap_len)
        if j0 >= n:
            break
        A, D = a[i], d[i]
        B, E = a[j0:], d[j0:]
        den = D[0] * E[:, 1] - D[1] * E[:, 0]
        ok = np.abs(den) > 1e-12
        w = B - A
        tt = np.where(ok, (w[:, 0] * E[:, 1] - w[:, 1] * E[:, 0]) / np.where(ok, den, 1), -1)
        uu = np.where(ok, (w[:, 0] * D[1] - w[:, 1] * D[0]) / np.where(ok, den, 1), -1)
        cnt += int(np.sum(ok & (tt >= 0) & (tt < 1) & (uu >= 0) & (uu < 1)))
    return cnt


def verify(ev, gs, dirsign, P, T, bounds, tg, corners=()):
    """Re-measure every label on the final points.  Returns None if fine, else a reason."""
    arr = np.array(ev, float)
    x, y, t = arr[:, 0], arr[:, 1], arr[:, 2]
    if x.min() < EDGE or x.max() > W_SCR - EDGE or y.min() < EDGE or y.max() > H_SCR - EDGE:
        return "offscreen"
    h = GROUND - y
    # boundary in the output: nearest point (in space) to the ideal footfall, near its time
    idx = []
    for b in bounds:
        tb = T[b]
        win = np.where((t >= tb - 0.08) & (t <= tb + 0.30))[0]
        if len(win) == 0:
            win = np.arange(len(t))
        dd = np.hypot(x[win] - P[b, 0], h[win] - P[b, 1])
        idx.append(int(win[np.argmin(dd)]))
    idx[0], idx[-1] = 0, len(x) - 1
    for j, g in enumerate(gs):
        i0, i1 = idx[j], idx[j + 1]
        if i1 - i0 < 4:
            return "too few points"
        gx, gh = x[i0:i1 + 1], h[i0:i1 + 1]
        d = dirsign * (-1 if g.get("reverse") else 1)
        span = abs(gx[-1] - gx[0])
        if (gx[-1] - gx[0]) * d <= 0:
            return "direction"
        hmax = gh.max()
        hrel = hmax - max(0.0, gh[0], gh[-1])
        if abs(gh[0]) > 10 or abs(gh[-1]) > 10:
            return "footfall off ground"
        k = g["kind"]
        if k in ("arc", "spike"):
            if g["role"] == "step":
                if not (hmax < STEP_H_MAX and span < STEP_W_MAX):
                    return "step size grey"
            else:
                if not (hrel >= JUMP_H_MIN or span >= JUMP_W_MIN):
                    return "jump size grey"
            if k == "arc" and g["role"] == "step" and span > 0:
                fa = (gx[np.argmax(gh)] - gx[0]) / (gx[-1] - gx[0])
                top = gh >= hmax - 1.5
                fc = (np.mean(gx[top]) - gx[0]) / (gx[-1] - gx[0])
                lo, hi = {"walk": (0.40, 0.60), "tiptoe": (0.0, 0.30),
                          "stomp": (0.70, 1.0)}[g["style"]]
                if not (lo <= fa <= hi and lo <= fc <= hi):
                    return "apex grey"
            if seg_intersections(np.stack([gx, gh], 1), 25) != 0:
                return "unwanted loop"
        elif k == "line":
            if g["role"] == "shuffle" and span >= STEP_W_MAX:
                return "shuffle too long"
            if g["role"] == "slide" and span < JUMP_W_MIN:
                return "slide too short"
            if hmax > 14:
                return "line off ground"
        elif k == "hat":
            if hrel < 18:
                return "hat too low"
            top = gx[gh >= hmax - max(3.0, 0.12 * g["H"])]
            if np.ptp(top) < 0.6 * g["top"]:
                return "hat top not flat"
            if seg_intersections(np.stack([gx, gh], 1), 25) != 0:
                return "unwanted loop"
        else:
            nl = seg_intersections(np.stack([gx, gh], 1), 0.3 * g["H"])
            if nl != g["n"]:
                return f"loops {nl}!={g['n']}"
    # sharp corners (spike tips, hat corners) must really look sharp
    for ci, lim in corners:
        dd = np.hypot(x - P[ci, 0], h - P[ci, 1]).min()
        if dd > lim:
            return "corner rounded"
    return None


# ---------------------------------------------------------------------------------------
REJECTS = {}


def make_doodle(rng, scen_builder, drawer, dev):
    dr = DRAWERS[drawer]
    bias = float(rng.uniform(0.1, 0.9))
    for _ in range(40):
        gs = scen_builder(rng, bias)
        dirsign = 1 if rng.random() < 0.5 else -1
        ext = 0.0
        xs = [0.0]
        for g in gs:
            w = SHAPES[g["kind"]](g)[0][-1, 0]
            xs.append(xs[-1] + w * (-1 if g.get("reverse") else 1))
        lo, hi = min(xs), max(xs)
        ext = hi - lo
        if ext > W_SCR - 80:
            continue
        if dirsign > 0:
            xmin_start = 40 - lo
            xmax_start = min(360, W_SCR - 40 - hi)
        else:
            xmin_start = max(W_SCR - 360, 40 + hi)
            xmax_start = W_SCR - 40 + lo
        if xmin_start > xmax_start:
            continue
        x0 = rng.uniform(xmin_start, xmax_start)
        fh = []
        for _ in range(len(gs) + 1):
            r = rng.random()
            fh.append(rng.uniform(0, 3) if r < 0.72
                      else rng.uniform(3, 7) if r < 0.93
                      else rng.uniform(-3, 0))
        P, bounds, corners = build_path(gs, dirsign, x0, fh)
        # footfall cusps / joins: corners with near-stops; hesitations at some footfalls
        pauses = []
        for j in range(1, len(gs)):
            a, b = gs[j - 1], gs[j]
            lineish = a["kind"] == "line" and b["kind"] == "line"
            if lineish:
                corners.append((bounds[j], 0.0))
                pauses.append((bounds[j], rng.uniform(0.25, 0.6)))
                continue
            cusp = 0.02 if (b.get("reverse") or a.get("reverse")) else rng.uniform(0.03, 0.18)
            corners.append((bounds[j], cusp))
            if rng.random() < dr["hes"]:
                pauses.append((bounds[j], rng.uniform(0.1, 0.5)))
        K = rng.uniform(*dr["K"])
        vmax = K * rng.uniform(*dr["vm"])
        acc = vmax ** 2 / (2 * rng.uniform(25, 70))
        T = plan_speed(P, corners, pauses, K, vmax, acc, rng)
        tg, pen = simulate_pen(P, T, dr, dev, rng)
        ev = sample_device(tg, pen, dev, rng)
        sharp = []
        for j, g in enumerate(gs):
            if g["kind"] in ("spike", "hat"):
                lim = max(4.0, 0.12 * min(g["H"], g.get("top", 1e9)))
                sharp += [(i, lim) for i, _ in corners if bounds[j] < i < bounds[j + 1]]
        why = verify(ev, gs, dirsign, P, T, bounds, tg, sharp)
        REJECTS[why] = REJECTS.get(why, 0) + 1
        if why is None:
            gest, mot = labels_for(gs, dirsign)
            return ev, gest, mot, gs, dirsign
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=300)
    ap.add_argument("--only", default="", help="debug: only this scenario")
    ap.add_argument("--stats", action="store_true", help="print redraw reasons")
    a = ap.parse_args(argv)
    rng = np.random.default_rng(a.seed)
    os.makedirs(a.out, exist_ok=True)
    for old in os.listdir(a.out):              # drop doodles of an earlier run
        if len(old) > 4 and old[:3].isdigit() and old[3] == "_" and old.endswith(".json"):
            os.remove(os.path.join(a.out, old))
    names = [s[0] for s in SCENARIOS]
    wts = np.array([s[2] for s in SCENARIOS], float)
    wts /= wts.sum()
    labels = {}
    k = 0
    while k < a.count:
        si = int(rng.choice(len(SCENARIOS), p=wts))
        if a.only and names[si] != a.only:
            continue
        drawer = str(rng.choice(list(DRAWERS), p=[0.45, 0.35, 0.2]))
        dp = DEVICE_P[drawer]
        dev = str(rng.choice(list(dp), p=list(dp.values())))
        res = make_doodle(rng, SCENARIOS[si][1], drawer, dev)
        if res is None:
            continue
        ev, gest, mot, gs, dirsign = res
        fn = f"{k:03d}_{names[si]}.json"
        sess = {"format": "motion-doodles-session", "version": 1, "level": "default",
                "character": "default", "mode": "2d", "strokes": [ev]}
        with open(os.path.join(a.out, fn), "w") as f:
            json.dump(sess, f, separators=(",", ":"))
        labels[fn] = {"gestures": gest, "motions": mot, "scenario": names[si], "device": dev,
                      "drawer": drawer, "direction": "right" if dirsign > 0 else "left"}
        k += 1
    with open(os.path.join(a.out, "labels.json"), "w") as f:
        json.dump(labels, f, indent=1)
    print(f"wrote {k} doodles to {a.out}")
    if a.stats:
        print("redraw reasons:",
              {str(k): v for k, v in sorted(REJECTS.items(), key=lambda kv: -kv[1])})


if __name__ == "__main__":
    main()
