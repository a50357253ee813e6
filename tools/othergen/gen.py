"""Independent doodle generator ("another hand") for Motion Doodles.

Written from SPEC.md sections 3-5 only.  Shapes are built in viewer coordinates
(x right, Y = height above the ground, up), drawn left to right from (0, 0); a stroke
drawn right to left is the mirror image.  A hand model then turns the clean polyline
into mouse samples: constant-ish speed that slows at corners, 50-250 Hz, integer
pixels, tremor, slow wobble, dropped samples and pen pauses (no samples while still).

Usage: python tools/othergen/gen.py [--seed N] [--out DIR]
"""
from __future__ import annotations

import argparse
import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

GROUND_Y = 620.0
START_X = 200.0
WIDTH = 1280.0
JUMP_T = 84.0
STEP_L = 128.5
STEP_SPAN_MAX = 0.8 * STEP_L      # 102.8
STEP_APEX_MAX = 0.7 * JUMP_T      # 58.8
JUMP_SPAN_MIN = 1.3 * STEP_L      # 167.05
JUMP_APEX_MIN = 1.4 * JUMP_T      # 117.6

STEP_KINDS = ("walk", "tiptoe", "stomp", "stiff-walk")


# ----------------------------------------------------------------------------- geometry
def resample(P: np.ndarray, step: float = 1.0) -> np.ndarray:
    """Polyline -> points `step` px apart along it (keeps the ends)."""
    d = np.hypot(*np.diff(P, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(d)])
    if s[-1] <= 0:
        return P[:1].copy()
    n = max(2, int(math.ceil(s[-1] / step)) + 1)
    u = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(u, s, P[:, 0]), np.interp(u, s, P[:, 1])], axis=1)


def bezier(p0, p1, p2, p3, n=200):
    t = np.linspace(0, 1, n)[:, None]
    p0, p1, p2, p3 = (np.asarray(p, float) for p in (p0, p1, p2, p3))
    return ((1 - t) ** 3) * p0 + 3 * ((1 - t) ** 2) * t * p1 + 3 * (1 - t) * t * t * p2 + t ** 3 * p3


def round_corners(P: np.ndarray, radius: float) -> np.ndarray:
    """P is a list of vertices of straight pieces; cut each inner corner with a quadratic."""
    if radius <= 0.5:
        return np.concatenate([resample(P[i:i + 2]) for i in range(len(P) - 1)])
    out = [P[0]]
    for i in range(1, len(P) - 1):
        a, b, c = P[i - 1], P[i], P[i + 1]
        la, lc = np.hypot(*(b - a)), np.hypot(*(c - b))
        r = min(radius, 0.3 * la, 0.3 * lc)
        pa = b + (a - b) * r / la
        pc = b + (c - b) * r / lc
        out.append(pa)
        t = np.linspace(0, 1, 12)[1:-1, None]
        out.extend(((1 - t) ** 2) * pa + 2 * (1 - t) * t * b + t * t * pc)
        out.append(pc)
    out.append(P[-1])
    return resample(np.array(out))


def warp_apex(P: np.ndarray, p: float) -> np.ndarray:
    """Move a symmetric bump's apex (at half its span) to fraction p, piecewise-linearly."""
    s = P[-1, 0] - P[0, 0]
    x = P[:, 0] - P[0, 0]
    half = s / 2
    xn = np.where(x <= half, x / half * p * s, p * s + (x - half) / half * (1 - p) * s)
    Q = P.copy()
    Q[:, 0] = P[0, 0] + xn
    return Q


def bump(rng, span, height, family):
    """Symmetric bump from (0,0) to (span,0), apex (span/2, height)."""
    x = np.linspace(0, span, 400)
    u = x / span
    if family == "parabola":
        y = 4 * height * u * (1 - u)
    elif family == "sine":
        y = height * np.sin(np.pi * u)
    elif family == "sine-pow":      # a rounder, fuller bump
        y = height * np.sin(np.pi * u) ** rng.uniform(0.6, 0.85)
    elif family == "circle":        # circular segment, chord=span, sagitta=height (flat-ish)
        h = min(height, 0.5 * span)
        R = (span ** 2 / 4 + h ** 2) / (2 * h)
        y = np.sqrt(np.maximum(R ** 2 - (x - span / 2) ** 2, 0)) - (R - h)
        y *= height / h
    elif family == "bezier":
        a = rng.uniform(0.0, 0.22)
        k = height / 0.75
        P = bezier((0, 0), (a * span, k), ((1 - a) * span, k), (span, 0), 400)
        P[:, 1] *= height / P[:, 1].max()
        return P
    else:
        raise ValueError(family)
    return np.stack([x, y], axis=1)


ARC_FAMILIES = ("parabola", "sine", "sine-pow", "circle", "bezier")


def measure(P):
    """(span, apex height, apex fraction) of an element drawn left to right."""
    span = abs(P[-1, 0] - P[0, 0])
    i = int(np.argmax(P[:, 1]))
    frac = (P[i, 0] - P[0, 0]) / span if span > 0 else 0.5
    return span, float(P[:, 1].max()), float(frac)


# ----------------------------------------------------------------------------- elements
@dataclass
class Element:
    P: np.ndarray                      # polyline, starts at (0, b0)
    gestures: list                     # [(kind, rel_dir, loops)] rel_dir +1 = drawing dir
    kind: str                          # element label (walk, jump, hop, moonwalk, ...)
    loops: int = 0
    pauses: list = field(default_factory=list)   # [(arclength along P, seconds)]
    cusps: list = field(default_factory=list)


APEX_BANDS = {"walk": (0.42, 0.58), "tiptoe": (0.18, 0.26), "stomp": (0.74, 0.82)}


def step_arc(rng, style):
    for _ in range(200):
        span = rng.uniform(42, STEP_SPAN_MAX - 4)
        h = rng.uniform(max(20, (0.3 if style != "walk" else 0.22) * span), STEP_APEX_MAX - 5)
        fam = rng.choice(ARC_FAMILIES)
        lo, hi = APEX_BANDS[style]
        p = rng.uniform(lo + 0.01, hi - 0.01)
        P = warp_apex(bump(rng, span, h, fam), p)
        P = tilt_ends(rng, P)
        s, a, f = measure(P)
        if s <= STEP_SPAN_MAX - 2 and a <= STEP_APEX_MAX - 2 and lo <= f <= hi:
            return Element(P, [("arc", 1, 0)], style)
    raise RuntimeError("step arc")


def jump_arc(rng, kind="jump"):
    for _ in range(200):
        mode = rng.choice(["tall", "long", "both"])
        if mode == "tall":
            h = rng.uniform(JUMP_APEX_MIN + 6, 230)
            span = rng.uniform(max(50, 0.35 * h), 160)
        elif mode == "long":
            span = rng.uniform(JUMP_SPAN_MIN + 8, 340)
            h = rng.uniform(max(30, 0.2 * span), 110)
        else:
            span = rng.uniform(JUMP_SPAN_MIN + 8, 320)
            h = rng.uniform(JUMP_APEX_MIN + 6, 240)
        fam = rng.choice(ARC_FAMILIES)
        p = rng.uniform(0.38, 0.62)
        P = warp_apex(bump(rng, span, h, fam), p)
        P = tilt_ends(rng, P)
        s, a, f = measure(P)
        if s >= JUMP_SPAN_MIN + 3 or a >= JUMP_APEX_MIN + 3:
            return Element(P, [("arc", 1, 0)], kind)
    raise RuntimeError("jump arc")


def tilt_ends(rng, P):
    """The pen rarely lands exactly where it took off: a few px of slope."""
    Q = P.copy()
    u = (Q[:, 0] - Q[0, 0]) / max(1e-9, Q[-1, 0] - Q[0, 0])
    Q[:, 1] += rng.uniform(-3, 3) * u
    return Q


def spike(rng, big):
    for _ in range(300):
        if big:
            if rng.random() < 0.5:
                h = rng.uniform(JUMP_APEX_MIN + 6, 230)
                span = rng.uniform(0.4 * h, 1.6 * h)
            else:
                span = rng.uniform(JUMP_SPAN_MIN + 8, 300)
                h = rng.uniform(0.45 * span, 1.0 * span)
        else:
            span = rng.uniform(36, STEP_SPAN_MAX - 4)
            h = rng.uniform(max(22, 0.55 * span), STEP_APEX_MAX - 4)
        p = rng.uniform(0.35, 0.65)
        tip = np.array([p * span, h])
        ang1 = math.degrees(math.atan2(h, p * span))
        ang2 = math.degrees(math.atan2(h, (1 - p) * span))
        if min(ang1, ang2) < 36:
            continue
        if not big and (span > STEP_SPAN_MAX - 2 or h > STEP_APEX_MAX - 2):
            continue
        if big and not (span >= JUMP_SPAN_MIN + 3 or h >= JUMP_APEX_MIN + 3):
            continue
        V = np.array([[0, 0], tip, [span, rng.uniform(-3, 3)]], float)
        r = rng.choice([0, 0, rng.uniform(1.5, 5)])
        P = round_corners(V, r)
        return Element(P, [("spike", 1, 0)], "jump-stomp" if big else "stiff-walk", cusps=[tip])
    raise RuntimeError("spike")


def hat(rng):
    h = rng.uniform(30, 120)
    top = rng.uniform(max(40, 0.6 * h), 180)
    def side():
        if rng.random() < 0.7:
            return h * math.tan(math.radians(rng.uniform(-4, 14)))   # near vertical: g
        return h / math.tan(math.radians(rng.uniform(44, 56)))     # slanted: e/f
    d1, d2 = side(), side()
    tilt = rng.uniform(-3, 3)
    V = np.array([[0, 0], [d1, h], [d1 + top, h + tilt], [d1 + top + d2, rng.uniform(-2, 3)]], float)
    r = rng.choice([0.0, rng.uniform(2, 8)])
    P = round_corners(V, r)
    return Element(P, [("hat", 1, 0)], "hop", cusps=[V[1], V[2]])


def slide(rng):
    L = rng.uniform(JUMP_SPAN_MIN + 13, 420)
    P = ground_line(rng, L)
    return Element(P, [("line", 1, 0)], "slide")


def ground_line(rng, L):
    x = np.linspace(0, L, max(2, int(L)))
    y = rng.uniform(-1.5, 1.5) * x / L + rng.uniform(0.5, 2.0) * np.sin(
        2 * np.pi * x / rng.uniform(60, 200) + rng.uniform(0, 6))
    y -= y[0]
    return np.stack([x, y], 1)


def shuffle(rng):
    k = int(rng.choice([1, 2, 2, 3, 3, 4]))
    lens = rng.uniform(30, 90, size=k)
    P = ground_line(rng, float(lens.sum()))
    pauses = [(float(s), float(rng.uniform(0.3, 0.8))) for s in np.cumsum(lens)[:-1]]
    return Element(P, [("line", 1, 0)] * k, "shuffle", pauses=pauses)


def up_loop(rng, n):
    """Cursive l's: flipped prolate cycloid, counter-clockwise drawn rightwards."""
    for _ in range(100):
        d = rng.uniform(22, 48)
        dv = d * rng.uniform(1.1, 2.0)
        c = d * rng.uniform(0.3, 0.6)
        t0 = -math.pi + rng.uniform(0.0, 0.35)
        t = np.linspace(t0, (2 * n - 1) * math.pi, 500 * n)
        x = c * (t + math.pi) - d * np.sin(t)
        y = dv * (1 + np.cos(t))
        x -= x[0]
        slant = rng.uniform(0.0, 0.3)
        x = x + slant * y
        P = np.stack([x, y], 1)
        if self_intersections(P) >= n and P[-1, 0] > 10:
            return Element(resample(P), [("up-loop", 1, n)], "up-loop", loops=n)
    raise RuntimeError("up loop")


def down_loop(rng, n):
    """Rolling wheel: lead-in arc, prolate cycloid looping at the bottom, lead-out arc."""
    for _ in range(100):
        d = rng.uniform(25, 50)
        dv = d * rng.uniform(0.8, 1.4)
        c = d * rng.uniform(0.3, 0.55)
        b = rng.uniform(6, 25)
        t = np.linspace(-math.pi, (2 * n - 1) * math.pi, 500 * n)
        x = c * t - d * np.sin(t)
        y = b + dv * (1 - np.cos(t))
        H = b + 2 * dv
        L = (d + c) * rng.uniform(0.9, 1.4)
        top0 = np.array([x[0], H])
        lead_in = bezier((x[0] - L, 0), (x[0] - L + 0.1 * L, 0.6 * H), (x[0] - 0.5 * L, H), top0, 120)
        top1 = np.array([x[-1], H])
        L2 = (d + c) * rng.uniform(0.9, 1.4)
        lead_out = bezier(top1, (x[-1] + 0.5 * L2, H), (x[-1] + L2 - 0.1 * L2, 0.6 * H), (x[-1] + L2, 0), 120)
        P = np.concatenate([lead_in, np.stack([x, y], 1)[1:-1], lead_out])
        P[:, 0] -= P[0, 0]
        if self_intersections(P) >= n:
            return Element(resample(P), [("down-loop", 1, n)], "down-loop", loops=n)
    raise RuntimeError("down loop")


def moonwalk(rng):
    a1 = step_arc(rng, "walk").P
    s1 = a1[-1, 0]
    back = rng.uniform(0.45, 0.75) * s1
    y0 = a1[-1, 1]
    line = np.stack([np.linspace(s1, s1 - back, max(2, int(back))), np.full(max(2, int(back)), y0)], 1)
    line[:, 1] += rng.uniform(0, 1.5) * np.sin(np.linspace(0, np.pi, len(line)))
    a2 = step_arc(rng, "walk").P
    a2 = a2 + line[-1] - a2[0]
    P = np.concatenate([a1, line[1:], a2[1:]])
    return Element(P, [("arc", 1, 0), ("line", -1, 0), ("arc", 1, 0)], "moonwalk",
                   cusps=[a1[-1], line[-1]])


def self_intersections(P, stride=3):
    Q = P[::stride]
    A, B = Q[:-1], Q[1:]
    count = 0
    n = len(A)
    for i in range(n):
        j0 = i + 2
        if j0 >= n:
            break
        C, D = A[j0:], B[j0:]
        p, r = A[i], B[i] - A[i]
        s = D - C
        den = r[0] * s[:, 1] - r[1] * s[:, 0]
        qp = C - p
        with np.errstate(divide="ignore", invalid="ignore"):
            tt = (qp[:, 0] * s[:, 1] - qp[:, 1] * s[:, 0]) / den
            uu = (qp[:, 0] * r[1] - qp[:, 1] * r[0]) / den
        count += int(np.sum((np.abs(den) > 1e-12) & (tt >= 0) & (tt < 1) & (uu >= 0) & (uu < 1)))
    return count


# ----------------------------------------------------------------------------- hand model
def hand(rng, P, pauses, t_start=0.0):
    """Clean polyline (viewer coords, absolute) -> list of [x, y, t] screen samples."""
    P = resample(P, 1.0)
    seg = np.diff(P, axis=0)
    ds = np.hypot(*seg.T)
    s = np.concatenate([[0.0], np.cumsum(ds)])
    ang = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    turn = np.abs(np.diff(ang, prepend=ang[0]))          # per ~1 px
    w = 9
    k = np.convolve(turn, np.ones(w) / w * 1.0, mode="same")  # rad per px, smoothed
    k = np.concatenate([[k[0]], k])
    v0 = rng.uniform(220, 700)
    rc = rng.uniform(12, 30)                              # px: slow to half where radius ~ rc
    v = v0 / (1 + rc * k * 3)
    # slow, smooth speed drift and gentle start/end ramps
    v *= 1 + 0.15 * np.sin(2 * np.pi * s / rng.uniform(150, 500) + rng.uniform(0, 6))
    ramp = np.clip(np.minimum(s, s[-1] - s) / 20.0, 0.35, 1.0)
    v = np.maximum(v * ramp, 0.12 * v0)
    dt = ds / (0.5 * (v[1:] + v[:-1]))
    tt = np.concatenate([[0.0], np.cumsum(dt)])
    # pauses: time gap at given arclengths, nothing sent while still
    gaps = []
    for sp, dur in sorted(pauses):
        i = int(np.searchsorted(s, sp))
        tt[i:] += dur
        gaps.append((tt[i] - dur, tt[i]))
    hz = rng.uniform(50, 250)
    T = np.arange(0.0, tt[-1], 1.0 / hz)
    T = np.append(T, tt[-1])
    keep = np.ones(len(T), bool)
    for g0, g1 in gaps:
        keep &= ~((T > g0 + 1e-6) & (T < g1 - 1e-6))
    T = T[keep]
    x = np.interp(T, tt, P[:, 0])
    y = np.interp(T, tt, P[:, 1])
    # tremor: white jitter + slow wobble
    sig = rng.uniform(0.15, 0.6)
    x = x + rng.normal(0, sig, len(T)) + rng.uniform(0, 1.5) * np.sin(2 * np.pi * T * rng.uniform(1, 4) + rng.uniform(0, 6))
    y = y + rng.normal(0, sig, len(T)) + rng.uniform(0, 1.5) * np.sin(2 * np.pi * T * rng.uniform(1, 4) + rng.uniform(0, 6))
    # dropped samples (never the first or last)
    drop = rng.random(len(T)) < rng.uniform(0.0, 0.05)
    if rng.random() < 0.3:
        i = int(rng.integers(1, max(2, len(T) - 5)))
        drop[i:i + int(rng.integers(2, 5))] = True
    drop[0] = drop[-1] = False
    T, x, y = T[~drop], x[~drop], y[~drop]
    X = np.rint(x).astype(int)
    Y = np.rint(GROUND_Y - y).astype(int)
    t = np.round(T + t_start, 4)
    return [[int(a), int(b), float(c)] for a, b, c in zip(X, Y, t)]


# ----------------------------------------------------------------------------- labelling
def motion_for(el: Element, direction: int, prev_kind: str | None):
    if el.kind in ("up-loop", "down-loop"):
        rightward = direction > 0
        if el.kind == "up-loop":
            return [("back-flip" if rightward else "front-flip", el.loops)]
        return [("front-flip" if rightward else "back-flip", el.loops)]
    if el.kind == "shuffle":
        return [("shuffle", 0)] * len(el.gestures)
    if el.kind == "jump":
        return [("leap" if prev_kind in STEP_KINDS else "jump", 0)]
    return [(el.kind, 0)]


def compose(rng, elements, direction, scenario):
    """Join elements into one stroke, drawn in `direction` (+1 right, -1 left)."""
    parts, pauses, x = [], [], 0.0
    b0 = rng.uniform(0, 4)                               # the pen's idea of the ground
    arclen = 0.0
    for el in elements:
        P = el.P - el.P[0] + np.array([x, b0])
        if parts:
            P = P[1:]
            prev = parts[-1][-1]
            arclen_off = arclen
        else:
            arclen_off = 0.0
        for sp, dur in el.pauses:
            pauses.append((arclen_off + sp, dur))
        seg = np.concatenate([[parts[-1][-1]], P]) if parts else P
        arclen += float(np.sum(np.hypot(*np.diff(seg, axis=0).T)))
        parts.append(P)
        x = P[-1, 0]
        b0 = P[-1, 1]
    P = np.concatenate(parts)
    width = P[:, 0].max() - P[:, 0].min()
    if direction > 0:
        x0 = rng.uniform(150, 250) if width < 1000 else 20 - P[:, 0].min()
        P[:, 0] += x0
    else:
        P[:, 0] = -P[:, 0]
        x0 = rng.uniform(1050, 1200)
        P[:, 0] += x0
        if P[:, 0].min() < 20:
            P[:, 0] += 20 - P[:, 0].min()
    if P[:, 0].max() > WIDTH - 15 or P[:, 0].min() < 10 or P[:, 1].max() > GROUND_Y - 30:
        return None
    # pauses were measured along the clean path before resampling: resample keeps arclength
    pts = hand(rng, P, pauses)
    gestures, motions, prev = [], [], None
    for el in elements:
        for kind, rel, loops in el.gestures:
            gestures.append({"kind": kind, "direction": "right" if rel * direction > 0 else "left",
                             "loops": loops})
        for kind, loops in motion_for(el, direction, prev):
            motions.append({"kind": kind, "loops": loops})
        prev = "leap" if el.kind == "jump" and prev in STEP_KINDS else el.kind
    return pts, {"gestures": gestures, "motions": motions, "scenario": scenario}


def make_element(rng, kind):
    if kind in ("walk", "tiptoe", "stomp"):
        return step_arc(rng, kind)
    if kind == "jump":
        return jump_arc(rng)
    if kind == "stiff-walk":
        return spike(rng, False)
    if kind == "jump-stomp":
        return spike(rng, True)
    if kind == "hop":
        return hat(rng)
    if kind == "slide":
        return slide(rng)
    if kind == "shuffle":
        return shuffle(rng)
    if kind == "up-loop":
        return up_loop(rng, int(rng.choice([1, 1, 2, 3])))
    if kind == "down-loop":
        return down_loop(rng, int(rng.choice([1, 1, 2, 3])))
    if kind == "moonwalk":
        return moonwalk(rng)
    raise ValueError(kind)


CHAIN_KINDS = ["walk", "walk", "tiptoe", "stomp", "jump", "jump", "stiff-walk", "jump-stomp", "hop",
               "slide", "shuffle", "up-loop", "down-loop", "moonwalk"]
JUMP_OK_AFTER = (None, "walk", "tiptoe", "stomp", "stiff-walk", "jump", "jump-stomp", "up-loop", "down-loop")


def chain_kinds(rng):
    target = int(rng.integers(2, 6))
    kinds, n, prev = [], 0, None
    while n < target:
        k = str(rng.choice(CHAIN_KINDS))
        if k == "jump" and prev not in JUMP_OK_AFTER:
            continue
        if k in ("slide", "shuffle") and prev in ("slide", "shuffle"):
            continue
        if k in ("up-loop", "down-loop") and k == prev:   # "ll" would be one gesture, 2 loops
            continue
        g = 3 if k == "moonwalk" else (1 if k != "shuffle" else 2)
        if n + g > 5:
            continue
        if k == "shuffle" and n + 2 > target:
            k = "slide"
        kinds.append(k)
        n += g
        prev = "leap" if k == "jump" and prev in STEP_KINDS else k
    return kinds


SINGLES = [  # (scenario, element kinds, direction, count)
    ("walk-R", ["walk"], 1, 10), ("walk-L", ["walk"], -1, 10),
    ("tiptoe-R", ["tiptoe"], 1, 10), ("tiptoe-L", ["tiptoe"], -1, 6),
    ("stomp-R", ["stomp"], 1, 10), ("stomp-L", ["stomp"], -1, 6),
    ("jump-R", ["jump"], 1, 10), ("jump-L", ["jump"], -1, 10),
    ("stiff-walk-R", ["stiff-walk"], 1, 8), ("stiff-walk-L", ["stiff-walk"], -1, 8),
    ("jump-stomp-R", ["jump-stomp"], 1, 8), ("jump-stomp-L", ["jump-stomp"], -1, 8),
    ("hop-R", ["hop"], 1, 8), ("hop-L", ["hop"], -1, 8),
    ("slide-R", ["slide"], 1, 6), ("slide-L", ["slide"], -1, 6),
    ("shuffle-R", ["shuffle"], 1, 8), ("shuffle-L", ["shuffle"], -1, 6),
    ("uploop-R", ["up-loop"], 1, 10), ("uploop-L", ["up-loop"], -1, 10),
    ("downloop-R", ["down-loop"], 1, 10), ("downloop-L", ["down-loop"], -1, 10),
    ("moonwalk-R", ["moonwalk"], 1, 10), ("moonwalk-L", ["moonwalk"], -1, 8),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=20240611)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "out"))
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    os.makedirs(args.out, exist_ok=True)
    for f in os.listdir(args.out):
        if f.endswith(".json"):
            os.remove(os.path.join(args.out, f))
    jobs = []
    for scen, kinds, d, cnt in SINGLES:
        jobs += [(scen, kinds, d)] * cnt
    for d, name in ((1, "leap-R"), (-1, "leap-L")):
        for _ in range(8 if d > 0 else 6):
            jobs.append((name, [str(rng.choice(STEP_KINDS)), "jump"], d))
    for d, name in ((1, "chain-R"), (-1, "chain-L")):
        for _ in range(40):
            jobs.append((name, None, d))
    labels = {}
    for i, (scen, kinds, d) in enumerate(jobs):
        for _ in range(100):
            ks = kinds if kinds is not None else chain_kinds(rng)
            els = [make_element(rng, k) for k in ks]
            res = compose(rng, els, d, scen)
            if res is not None:
                break
        else:
            raise RuntimeError(scen)
        pts, lab = res
        if kinds is None:
            lab["elements"] = ks
        name = f"{i:03d}_{scen}.json"
        with open(os.path.join(args.out, name), "w") as fh:
            json.dump({"format": "motion-doodles-session", "version": 1, "level": "default",
                       "character": "default", "mode": "2d", "strokes": [pts]}, fh)
        labels[name] = lab
    with open(os.path.join(args.out, "labels.json"), "w") as fh:
        json.dump(labels, fh, indent=1)
    print(f"wrote {len(labels)} doodles to {args.out}")


if __name__ == "__main__":
    main()
