#!/usr/bin/env python3
"""A third, independent generator of labelled human-like doodles (see README.md).

Pen model: sigma-lognormal (Plamondon's kinematic theory).  The pen's velocity is a sum of
pulses, each a circular-arc movement (length D, heading ths -> the) with a lognormal speed
profile.  A shape is a polygon of virtual targets, one pulse per edge: large overlap rounds a
vertex (arcs), small overlap leaves a corner where the pen nearly stops (spikes, hats, the
feet between gestures).  Durations: isochrony, capped by the two-thirds power law in curves.
A loop is a circle pulse plus a parallel straight "carry" pulse (a trochoid).  A device then
samples it.  Geometry is y-up from the ground while building; screen y-down when written.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PI = math.pi
Z = 2.576                       # a pulse's window holds 0.5 %..99.5 % of its distance
PROFILES = {    # rate Hz, rate jitter, tremor px, sensor noise px, corner overlap, speed, still
    "mouse":    dict(rate=(125, 125), jit=.04, trem=(.3, .8), noise=0., ovc=(-.06, .12), speed=1.0, still="drop", lag=0, skip=0., calm=0.),
    "touchpad": dict(rate=(60, 90), jit=.25, trem=(.5, 1.3), noise=.3, ovc=(0., .2), speed=.65, still="drop", lag=1, skip=.06, calm=0.),
    "finger":   dict(rate=(60, 120), jit=.08, trem=(.4, 1.), noise=.35, ovc=(.15, .32), speed=1.15, still="sparse", lag=0, skip=.01, calm=.2),
    "stylus":   dict(rate=(120, 240), jit=.03, trem=(.15, .45), noise=.2, ovc=(-.06, .1), speed=.95, still="keep", lag=0, skip=0., calm=.25),
}


def scene():
    try:
        out = subprocess.run([sys.executable, "main.py", "scene", "--json"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout
        return json.loads(out)
    except (OSError, subprocess.CalledProcessError, ValueError):
        return dict(width=1280, height=720, ground_y=620., start_x=200., jump_threshold=84.,
                    max_step_length=128.48)


def C(D, ths, the=None, **kw):
    return dict(D=float(D), ths=float(ths), the=float(ths if the is None else the), **kw)


def unit_disp(ths, the, u=1.0):
    """Displacement of a unit-length circular-arc pulse after fraction u (array ok)."""
    d = the - ths
    if abs(d) < 1e-9:
        return np.cos(ths) * u, np.sin(ths) * u
    return (np.sin(ths + d * u) - math.sin(ths)) / d, -(np.cos(ths + d * u) - math.cos(ths)) / d


def wrap(a):
    return (a + PI) % (2 * PI) - PI


def pulses(vias, smooth, bow=0.):
    """One straight (or slightly bowed) pulse per edge of a virtual-target polygon.
    smooth[i]: is inner vertex i+1 smooth (big overlap: the pen rounds it) or a corner."""
    out = []
    for i in range(len(vias) - 1):
        (xa, ya), (xb, yb) = vias[i], vias[i + 1]
        h, L = math.atan2(yb - ya, xb - xa), math.hypot(xb - xa, yb - ya)
        D = L if abs(bow) < 1e-6 else L * (bow / 2) / math.sin(bow / 2)
        out.append(C(D, h - bow / 2, h + bow / 2, join="smooth" if i and smooth[i - 1] else "corner"))
    return out


def fit(rng, prof, vias, smooth, H, y0, y1, bow=0.):
    """Scale the polygon's inner heights until the drawn (timed, blended) apex is H above the base."""
    vias, H = np.array(vias, float), H + max(y0, y1)
    vias[0, 1], vias[-1, 1] = y0, y1
    draws = [dict(ovr=rng.random(), tf=rng.uniform(.85, 1.15), sig=rng.uniform(.18, .32))
             for _ in range(len(vias) - 1)]
    for _ in range(4):
        cs = [dict(c, **dr) for c, dr in zip(pulses(vias, smooth, bow), draws)]
        time_pulses(cs, prof, 1.)
        t = np.linspace(0, max(c["on"] + c["T"] for c in cs), 400)
        apex = evaluate(cs, t, y0)[1].max()
        vias[1:-1, 1] = np.maximum(vias[1:-1, 1] * H / max(apex, 1.), 1.)
    return cs


def gesture_comps(rng, prof, g, y0, y1):
    k, S, H = g["kind"], g.get("S", 0), g.get("H", 0)
    u = rng.uniform
    if k == "arc":
        st, bow = g["style"], -math.radians(u(10, 40))
        f = {"tiptoe": u(.03, .12), "stomp": u(.88, .97), "walk": u(.45, .55)}.get(st, u(.35, .65))
        if st in ("tiptoe", "stomp"):        # steep side, then a long gentle side (or reverse)
            v = [(0, 0), (f * S, 1), (u(.3, .45) * S if st == "tiptoe" else u(.55, .7) * S, u(.7, .9)), (S, 0)]
            if st == "stomp":
                v[1], v[2] = v[2], v[1]
            return fit(rng, prof, v, [True, True], H, y0, y1, bow)
        if rng.random() < .5:                # aim at one high target: a parabola-like arch
            return fit(rng, prof, [(0, 0), (f * S, 1), (S, 0)], [True], H, y0, y1, bow)
        a, b = max(.05, f - u(.08, .2)), min(.95, f + u(.08, .2))    # or two: a fuller arch
        return fit(rng, prof, [(0, 0), (a * S, 1), (b * S, u(.9, 1.1)), (S, 0)], [True, True], H, y0, y1, bow)
    if k == "spike":
        return fit(rng, prof, [(0, 0), (u(.38, .62) * S, 1), (S, 0)], [False], H, y0, y1)
    if k == "hat":
        a, b, W = u(0, .3) * H, u(0, .3) * H, g["W"]
        return fit(rng, prof, [(0, 0), (a, 1), (a + W, u(.9, 1.1)), (a + W + b, 0)], [False, False], H, y0, y1)
    if k == "line":
        return pulses([(0, y0), (S, y1)], [])
    n, r = g["n"], u(22, 50) if k == "down-loop" else u(16, 40)
    if k == "down-loop":    # wheel rolling forward: rise, n clockwise circles, descend
        Hr, p, th0, phi = 2 * r + u(5, 30), u(.6, 1.3) * r, math.radians(u(60, 88)), math.radians(u(0, 30))
        th1 = -math.radians(u(70, 90))
        turn_in, turn_out = C(r * (th0 - phi), th0, phi), C(r * (phi - th1), phi, th1)
        loops = [C(2 * PI * r, phi, phi - 2 * PI) for _ in range(n)]
        carry = C(p * n, 0., par=n)
    else:                   # up-loop "ℓ": rise curling left, n anticlockwise loops, descend
        Hr, p, th0 = max(r + 14, u(1.6, 3.) * r), u(.7, 1.3) * r, math.radians(u(40, 68))
        th1 = 1.5 * PI + math.radians(u(15, 50))
        turn_in, turn_out = C(r * (PI / 2 - th0), th0, PI / 2), C(.5 * r * (th1 - 1.5 * PI), 1.5 * PI, th1)
        loops = [C(2 * PI * r, PI / 2, PI / 2 + 2 * PI) for _ in range(n - 1)] + [C(PI * r, PI / 2, 1.5 * PI)]
        carry = C(p * (n - .5), 0., par=n)
    rise = C((Hr - y0 - turn_in["D"] * unit_disp(th0, turn_in["the"])[1]) / math.sin(th0), th0)
    drop = C((Hr - y1 + turn_out["D"] * unit_disp(turn_out["ths"], th1)[1]) / -math.sin(th1), th1)
    return [rise, turn_in] + loops + [carry, turn_out, drop]


# --- timing (sigma-lognormal) and evaluation -------------------------------------------------

def lognormal_cdf(t, t0, mu, sig):
    z = (np.log(np.maximum(t - t0, 1e-9)) - mu) / (sig * math.sqrt(2))
    s = np.sign(z)
    a = np.abs(z)                                  # Abramowitz-Stegun 7.1.26 erf
    k = 1 / (1 + .3275911 * a)
    erf = 1 - (((((1.061405429 * k - 1.453152027) * k) + 1.421413741) * k - .284496736) * k + .254829592) * k * np.exp(-a * a)
    return np.where(t > t0, .5 * (1 + s * erf), 0.)


def time_pulses(comps, prof, speed):
    """Onsets and lengths: isochrony (bigger pulses are faster, tight loops slower), overlap
    by the join: a lot at smooth joins, little at corners (the pen nearly stops), pauses."""
    prev = None
    for c in comps:
        c.setdefault("ovr", .5), c.setdefault("tf", 1.), c.setdefault("sig", .25)
        if c.get("par"):
            continue
        turn = abs(c["the"] - c["ths"])          # 2/3 power law: v <= k R^(1/3) in curves
        vmax = 450 * speed * (c["D"] / turn / 100) ** (1 / 3) if turn > .05 else 1e9
        c["T"] = max((.04 + .3 * (c["D"] / 100) ** .6) / speed, c["D"] / vmax) * c["tf"]
        if prev is None:
            c["on"] = 0.
        elif c.get("pause"):
            c["on"] = prev["on"] + prev["T"] + c["pause"]
        else:
            if c.get("join") == "smooth":       # blending towards a new virtual target
                lo, hi = .6, .85
            elif abs(wrap(c["ths"] - prev["the"])) < math.radians(12):
                lo, hi = .2, .4                  # the heading already runs on
            else:
                lo, hi = prof["ovc"]             # a corner: the pen nearly stops
            c["on"] = prev["on"] + prev["T"] - (lo + (hi - lo) * c["ovr"]) * min(prev["T"], c["T"])
        prev = c
    for i, c in enumerate(comps):
        if c.get("par"):
            span = [comps[j] for j in range(i - c["par"], i)]
            c["on"], c["T"], c["sig"] = span[0]["on"], span[-1]["on"] + span[-1]["T"] - span[0]["on"], .15
    for c in comps:
        c["mu"] = math.log(c["T"] / (2 * math.sinh(Z * c["sig"])))
        c["t0"] = c["on"] - math.exp(c["mu"] - Z * c["sig"])


def evaluate(comps, t, y0):
    x, y = np.zeros_like(t), np.full_like(t, y0)
    for c in comps:
        uu = lognormal_cdf(t, c["t0"], c["mu"], c["sig"])
        dx, dy = unit_disp(c["ths"], c["the"], uu)
        x, y = x + c["D"] * dx, y + c["D"] * dy
    return x, y


# --- checks: the drawn shape really means its label (with margins) ---------------------------

def crossings(x, y):
    p = np.stack([x, y], 1)[::2]
    a, b = p[:-1], p[1:]
    d = b - a
    cr = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
    A, B, D = a[:, None], a[None], d[None]
    den = cr(d[:, None], D)
    with np.errstate(divide="ignore", invalid="ignore"):
        s, r = cr(B - A, D) / den, cr(B - A, d[:, None]) / den
    ok = (s > 0) & (s < 1) & (r > 0) & (r < 1) & (np.abs(den) > 1e-9)
    idx = np.arange(len(a))
    ok &= np.abs(idx[:, None] - idx[None]) > 2
    return int(ok.sum() // 2)


def check(g, x, y, sc):
    JT, MS = sc["jump_threshold"], sc["max_step_length"]
    span, H = abs(x[-1] - x[0]), y.max()
    if g["dir"] * (x[-1] - x[0]) <= 0 and g["kind"] != "line" or y.min() < -5:
        return False
    if g["kind"] == "line":
        return g["dir"] * (x[-1] - x[0]) > 0 and np.abs(y).max() < 12 and (
            25 < span < .87 * MS if g["size"] == "small" else span > 1.17 * MS)
    if g["kind"] in ("up-loop", "down-loop"):
        return crossings(x, y) >= g["n"]
    if g["kind"] == "hat":
        return H > 20
    if g.get("size") == "small":
        if not (H < .83 * JT and 25 < span < .87 * MS and H > 10):
            return False
    elif not (H > 1.17 * JT or span > 1.15 * MS):
        return False
    if g["kind"] == "arc" and g["style"] != "jump":
        f = (x[np.argmax(y)] - x[0]) / (x[-1] - x[0])
        return {"tiptoe": f < .26, "stomp": f > .74, "walk": .37 < f < .63}[g["style"]]
    return True


# --- the plan: scenarios as gestures with the motions SPEC section 5 gives them ---------------

def g_arc(rng, d, style):
    u = rng.uniform
    if style == "jump-high":
        H = u(100, 230)
        return dict(kind="arc", style="jump", size="big", dir=d, H=H, S=u(max(60, .45 * H), 260))
    if style == "jump-long":
        S = u(155, 300)
        return dict(kind="arc", style="jump", size="big", dir=d, S=S, H=u(max(35, .22 * S), .5 * S))
    S = u(35, 105)
    lo, hi = (.2, .7) if style == "walk" else (.25, .55)
    return dict(kind="arc", style=style, size="small", dir=d, S=S, H=min(62, max(13, u(lo, hi) * S)))


def g_spike(rng, d, big):
    u = rng.uniform
    if not big:
        S = u(35, 100)
        return dict(kind="spike", size="small", dir=d, S=S, H=min(64, max(16, S / 2 * math.tan(math.radians(u(45, 72))))))
    if rng.random() < .6:
        H = u(100, 210)
        return dict(kind="spike", size="big", dir=d, H=H, S=2 * H / math.tan(math.radians(u(52, 75))))
    S = u(160, 270)
    return dict(kind="spike", size="big", dir=d, S=S, H=S / 2 * math.tan(math.radians(u(35, 55))))


MOTION_OF_STEP = {"walk": "walk", "tiptoe": "tiptoe", "stomp": "stomp"}


def element(rng, name, d, feet):
    """One element: (gestures, motions, feet after). feet: together | apart | other."""
    u, gs = rng.uniform, []
    if name in MOTION_OF_STEP:
        return [g_arc(rng, d, name)], [(name, 0)], "apart"
    if name in ("jump-high", "jump-long"):
        return [g_arc(rng, d, name)], [("leap" if feet == "apart" else "jump", 0)], feet_after(name, feet)
    if name == "stiff-walk":
        return [g_spike(rng, d, False)], [("stiff-walk", 0)], "apart"
    if name == "jump-stomp":
        return [g_spike(rng, d, True)], [("jump-stomp", 0)], "other"
    if name == "hop":
        return [dict(kind="hat", dir=d, H=u(25, 110), W=u(30, 115))], [("hop", 0)], "other"
    if name in ("shuffle", "slide"):
        small = name == "shuffle"
        L = u(35, 105) if small else u(170, 400)
        return [dict(kind="line", size="small" if small else "big", dir=d, S=L)], [(name, 0)], "other"
    if name == "moonwalk":
        gs = [g_arc(rng, d, "walk"), dict(kind="line", size="small", dir=-d, S=u(35, 100)),
              g_arc(rng, d, "walk")]
        return gs, [("moonwalk", 0)], "other"
    n = int(name[-1])                                   # up-loop1 .. down-loop3
    kind = name[:-1]
    flip = ("back-flip" if kind == "up-loop" else "front-flip") if d > 0 else \
           ("front-flip" if kind == "up-loop" else "back-flip")
    return [dict(kind=kind, dir=d, n=n)], [(flip, n)], "together"


FEET = {"walk": "apart", "tiptoe": "apart", "stomp": "apart", "stiff-walk": "apart"}


def feet_after(nm, feet):
    """Feet apart after a step; together after a jump or a flip; 'other' when SPEC is silent."""
    if nm in ("jump-high", "jump-long"):
        return "other" if feet == "apart" else "together"
    return "together" if nm[-1] in "123" else FEET.get(nm, "other")


def chain_names(rng, n_gest):
    names, feet, count = [], "together", 0
    pool = ["walk", "walk", "tiptoe", "stomp", "jump-high", "jump-long", "stiff-walk", "jump-stomp",
            "hop", "shuffle", "slide", "moonwalk", "up-loop", "down-loop"]
    while count < n_gest:
        nm = pool[rng.integers(len(pool))]
        if nm in ("jump-high", "jump-long") and feet == "other" or nm == "moonwalk" and count + 3 > n_gest:
            continue                    # a jump arc only where SPEC says jump or leap
        nm += str(rng.integers(1, 4)) if nm.endswith("loop") else ""
        names.append(nm)
        count += 3 if nm == "moonwalk" else 1
        feet = feet_after(nm, feet)
    return names


def plan(rng, scen):
    pick = lambda xs: xs[rng.integers(len(xs))]
    if scen in MOTION_OF_STEP:
        return [scen] * int(rng.integers(1, 5 if scen == "walk" else 4))
    if scen in ("jump-high", "jump-long", "jump-stomp", "slide"):
        return [scen]
    if scen in ("hop", "stiff-walk"):
        return [scen] * int(rng.integers(1, 3 if scen == "hop" else 4))
    if scen == "shuffle":
        return ["shuffle"] * int(rng.integers(1, 5))
    if scen == "leap":
        return [pick(["walk", "walk", "tiptoe", "stomp", "stiff-walk"]), pick(["jump-high", "jump-long"])]
    if scen == "moonwalk":
        return ["moonwalk"]
    if scen in ("up-loop", "down-loop"):
        return [scen + str(rng.integers(1, 4))]
    if scen == "fig6.16":
        return ["walk", "shuffle", "walk", "shuffle", "walk"][:int(rng.integers(3, 6))]
    if scen == "fig6.17":
        return ["stiff-walk", "walk", "stiff-walk", "walk"][:int(rng.integers(3, 5))]
    if scen == "fig6.18":
        return ["walk", pick(["jump-high", "jump-long"]), "down-loop1", "shuffle", "hop"]
    if scen == "fig6.19":   # drawn right to left in the thesis; -R is its mirror
        return ["walk", "walk", "moonwalk", "up-loop1"]
    if scen == "fig6.25":
        return ["jump-high", "down-loop1", "walk", "walk"]
    if scen == "fig6.26":
        return ["up-loop2", "jump-high", "walk", "walk", pick(["jump-high", "jump-long"])]
    return chain_names(rng, int(rng.integers(2, 7)))


SCENARIOS = ["walk", "tiptoe", "stomp", "jump-high", "jump-long", "leap", "moonwalk", "hop",
             "shuffle", "slide", "stiff-walk", "jump-stomp", "up-loop", "down-loop", "fig6.16",
             "fig6.17", "fig6.18", "fig6.19", "fig6.25", "fig6.26", "chain", "chain", "chain"]


# --- one doodle -------------------------------------------------------------------------------

def attempt(rng, scen, d, sc, devname):
    prof = PROFILES[devname]
    child = rng.random() < .6
    speed = (rng.uniform(.7, 1.3) if child else rng.uniform(1.1, 2.2)) * prof["speed"]
    gest, mot, feet, names = [], [], "together", plan(rng, scen)
    for nm in names:
        gs, ms, feet = element(rng, nm, d, feet)
        gest += gs
        mot += ms
    comps, owner, y = [], [], rng.uniform(-1, 5)
    y_start = y
    for gi, g in enumerate(gest):
        y1 = rng.uniform(-1, 5)
        cs = gesture_comps(rng, prof, g, y, y1)
        if g["dir"] < 0:
            for c in cs:
                c["ths"], c["the"] = PI - c["ths"], PI - c["the"]
        if gi and (g["kind"] == "line" and gest[gi - 1]["kind"] == "line" and g["dir"] == gest[gi - 1]["dir"]):
            cs[0]["pause"] = rng.uniform(.25, .7)
        elif gi and rng.random() < (.2 if child else .08):
            cs[0]["pause"] = rng.uniform(.12, .6)        # a hesitation on the ground
        comps += cs
        owner += [gi] * len(cs)
        y = y1
    first, last = comps[0], comps[-1]          # the hooks of pen-down and pen-up
    if rng.random() < (.5 if devname == "finger" else .3):          # pen-down hook
        a = first["ths"] + PI + rng.uniform(-1, 1)
        comps.insert(0, C(rng.uniform(2, 6), a))
        owner.insert(0, 0)
    if rng.random() < .3:                                           # pen-up hook or overshoot
        if rng.random() < .5:
            extra = [C(rng.uniform(3, 8), last["the"] + rng.choice([-1, 1]) * rng.uniform(.5, 2))]
        else:
            dd = rng.uniform(2, 6)
            extra = [C(dd, last["the"]), C(dd * rng.uniform(.6, 1), last["the"] + PI)]
        comps += extra
        owner += [len(gest) - 1] * len(extra)
    for c in comps:
        c.setdefault("ovr", rng.random()), c.setdefault("tf", rng.uniform(.85, 1.15))
        c.setdefault("sig", rng.uniform(.18, .32))
    time_pulses(comps, prof, speed)
    t_end = max(c["on"] + c["T"] for c in comps) + .01
    tf = np.arange(0, t_end, .002)
    x, yy = evaluate(comps, tf, y_start)
    x0 = sc["start_x"] + rng.uniform(-20, 30) if d > 0 else sc["width"] - rng.uniform(80, 240)
    if (x0 + x).min() < 10 or (x0 + x).max() > sc["width"] - 10 or yy.max() > sc["ground_y"] - 10:
        return None
    bounds = []                                # gesture boundaries, mid-way through each join
    for gi in range(1, len(gest)):
        a = [c for c, o in zip(comps, owner) if o == gi - 1 and not c.get("par")][-1]
        b = [c for c, o in zip(comps, owner) if o == gi and not c.get("par")][0]
        bounds.append(.5 * (a["on"] + a["T"] + b["on"]))
    edges = [0.] + bounds + [t_end]
    for gi, g in enumerate(gest):
        m = (tf >= edges[gi]) & (tf <= edges[gi + 1])
        if not check(g, x[m], yy[m], sc):
            return None
    pts = sample(rng, comps, prof, t_end, x0, y_start, sc, child)
    labels = dict(gestures=[dict(kind=g["kind"], direction="right" if g["dir"] > 0 else "left",
                                 loops=g.get("n", 0)) for g in gest],
                  motions=[dict(kind=k, loops=n) for k, n in mot], elements=names)
    return pts, labels


def sample(rng, comps, prof, t_end, x0, y0, sc, child):
    """What the device reports: its clock, its quantisation, tremor, drift, dropped events."""
    rate = rng.uniform(*prof["rate"])
    n = int(t_end * rate * 1.6) + 10
    dt = np.clip(1 / rate * (1 + prof["jit"] * rng.standard_normal(n)), .3 / rate, None)
    dt *= np.where(rng.random(n) < prof["skip"], 2, 1)
    t = np.concatenate([[0.], np.cumsum(dt)])
    t = np.append(t[t < t_end], t_end)
    ts = t - (rng.uniform(0, 1 / rate, len(t)) if prof["lag"] else 0)   # uneven, never backwards
    ts[0], ts[-1] = 0., t_end
    ts = np.maximum.accumulate(ts)
    x, y = evaluate(comps, ts, y0)
    amp = rng.uniform(*prof["trem"]) * (1.3 if child else 1.)     # RMS 0.1-1.2 px
    dx = dy = 0
    for f_lo, f_hi, a in ((6, 12, amp / 1.7), (6, 12, amp / 1.7), (6, 12, amp / 1.7), (.15, .7, rng.uniform(.5, 3))):
        f, ph = rng.uniform(f_lo, f_hi, 2), rng.uniform(0, 2 * PI, 2)
        dx, dy = dx + a * np.sin(2 * PI * f[0] * ts + ph[0]), dy + a * np.sin(2 * PI * f[1] * ts + ph[1])
    x2, y2 = evaluate(comps, ts + .004, y0)     # a pen held still on a surface hardly shakes
    calm = prof["calm"] + (1 - prof["calm"]) * np.clip(np.hypot(x2 - x, y2 - y) / .004 / 80, 0, 1)
    dx = (dx + prof["noise"] * rng.standard_normal(len(t))) * calm
    dy = (dy + prof["noise"] * rng.standard_normal(len(t))) * calm
    X, Y = np.rint(x0 + x + dx).astype(int), np.rint(sc["ground_y"] - (y + dy)).astype(int)
    keep = np.ones(len(t), bool)
    if prof["still"] != "keep":
        same = np.zeros(len(t), bool)
        same[1:] = (X[1:] == X[:-1]) & (Y[1:] == Y[:-1])
        keep = ~same if prof["still"] == "drop" else ~same | (rng.random(len(t)) < .04)
        keep[0] = keep[-1] = True
    ms = np.floor(t * 1000 + rng.uniform(0, 2, len(t))).astype(int)
    X, Y, ms = X[keep], Y[keep], ms[keep]
    for i in range(1, len(ms)):
        r = rng.random()
        if r < .01:
            ms[i] = ms[i - 1]                                   # a duplicated stamp
        elif r < .014:
            ms[i - 1], ms[i] = ms[i], ms[i - 1]                 # an out-of-order pair
    off = 0 if rng.random() < .6 else int(rng.integers(0, 20000))
    return [[int(a), int(b), round((m + off) / 1000, 3)] for a, b, m in zip(X, Y, ms)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "out"))
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--count", type=int, default=300)
    a = ap.parse_args()
    sc = scene()
    os.makedirs(a.out, exist_ok=True)
    slots = [(s, d) for s in SCENARIOS for d in (1, -1)]
    devices = list(PROFILES)
    labels = {}
    for i in range(a.count):
        rng = np.random.default_rng([a.seed, i])
        scen, d = slots[i % len(slots)]
        dev = devices[rng.integers(len(devices))]
        for _ in range(200):
            got = attempt(rng, scen, d, sc, dev)
            if got:
                break
        else:
            raise SystemExit(f"could not make a {scen} doodle")
        name = f"{i:03d}_{scen}-{'R' if d > 0 else 'L'}.json"
        session = {"format": "motion-doodles-session", "version": 1, "level": "default",
                   "character": "default", "mode": "2d", "strokes": [got[0]]}
        with open(os.path.join(a.out, name), "w") as f:
            json.dump(session, f, separators=(",", ":"))
        labels[name] = dict(**got[1], scenario=f"{scen}-{'R' if d > 0 else 'L'}", device=dev)
    with open(os.path.join(a.out, "labels.json"), "w") as f:
        json.dump(labels, f, indent=1)
    print(f"wrote {len(labels)} doodles to {a.out}")


if __name__ == "__main__":
    main()
