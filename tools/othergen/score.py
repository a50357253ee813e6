"""Score the Motion Doodles analyser on tools/othergen/out (labels.json).

Usage: python tools/othergen/score.py [--out DIR] [--quiet]
Prints % doodles with every gesture right, every motion right, both; a per-scenario
table; every failure with the analyser's token string; and failure patterns.
"""
from __future__ import annotations

import argparse
import collections
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "..")))

from doodles.pipeline import analyze  # noqa: E402
from doodles.world.scene import flat_scene  # noqa: E402


def g_str(gs):
    return " ".join(f"{g['kind']}{'>' if g['direction'] == 'right' else '<'}"
                    + (f"x{g['loops']}" if g.get("loops") else "") for g in gs)


def m_str(ms):
    return " ".join(m["kind"] + (f"x{m['loops']}" if m.get("loops") else "") for m in ms)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "out"))
    ap.add_argument("--quiet", action="store_true", help="no per-failure listing")
    args = ap.parse_args()
    labels = json.load(open(os.path.join(args.out, "labels.json")))
    scene = flat_scene()
    per = collections.defaultdict(lambda: [0, 0, 0, 0])
    fails, patterns = [], collections.Counter()
    examples = {}
    tot = [0, 0, 0, 0]
    for name in sorted(labels):
        lab = labels[name]
        sess = json.load(open(os.path.join(args.out, name)))
        a = analyze(sess["strokes"], scene).to_json()
        eg = [(g["kind"], g["direction"], g["loops"]) for g in lab["gestures"]]
        gg = [(g["kind"], g["direction"], g["loops"]) for g in a["gestures"]]
        em = [(m["kind"], m["loops"]) for m in lab["motions"]]
        gm = [(m["kind"], m["loops"]) for m in a["motions"]]
        ok_g, ok_m = eg == gg, em == gm
        row = per[lab["scenario"]]
        for r in (row, tot):
            r[0] += 1
            r[1] += ok_g
            r[2] += ok_m
            r[3] += ok_g and ok_m
        if not (ok_g and ok_m):
            tokens = "".join(a["tokens"]) if isinstance(a["tokens"], list) else a["tokens"]
            fails.append((name, lab["scenario"], tokens, g_str(lab["gestures"]), g_str(a["gestures"]),
                          m_str(lab["motions"]), m_str(a["motions"])))
            pat = diff_pattern(eg, gg, em, gm)
            patterns[pat] += 1
            examples.setdefault(pat, name)
    n = tot[0]
    print(f"doodles: {n}")
    print(f"every gesture right: {100 * tot[1] / n:5.1f} %")
    print(f"every motion right:  {100 * tot[2] / n:5.1f} %")
    print(f"both right:          {100 * tot[3] / n:5.1f} %")
    print()
    print(f"{'scenario':14s} {'n':>4s} {'gest%':>6s} {'mot%':>6s} {'both%':>6s}")
    for sc in sorted(per):
        r = per[sc]
        print(f"{sc:14s} {r[0]:4d} {100 * r[1] / r[0]:6.0f} {100 * r[2] / r[0]:6.0f} {100 * r[3] / r[0]:6.0f}")
    if not args.quiet:
        print("\nfailures:")
        for f in fails:
            print(f"{f[0]}  tokens={f[2]}\n   gestures want [{f[3]}]\n            got  [{f[4]}]"
                  f"\n   motions  want [{f[5]}]\n            got  [{f[6]}]")
    print("\nfailure patterns (count, example):")
    for pat, c in patterns.most_common():
        print(f"{c:4d}  {pat}   e.g. {examples[pat]}")


def diff_pattern(eg, gg, em, gm):
    """The first differing gesture (or motion) of a chain, as want -> got."""
    if eg != gg:
        i = next((k for k in range(min(len(eg), len(gg))) if eg[k] != gg[k]), min(len(eg), len(gg)))
        w = eg[i] if i < len(eg) else None
        g = gg[i] if i < len(gg) else None
        def f(x):
            return "none" if x is None else x[0] + (f"x{x[2]}" if x[2] else "")
        if w and g and w[0] == g[0] and w[2] == g[2]:
            return f"gesture {f(w)} drawn {w[1]} -> reported {g[1]}"
        return f"gesture {f(w)} -> {f(g)}"
    i = next((k for k in range(min(len(em), len(gm))) if em[k] != gm[k]), min(len(em), len(gm)))
    w = em[i] if i < len(em) else None
    g = gm[i] if i < len(gm) else None
    def f(x):
        return "none" if x is None else x[0] + (f"x{x[1]}" if x[1] else "")
    return f"motion {f(w)} -> {f(g)}"


if __name__ == "__main__":
    main()
