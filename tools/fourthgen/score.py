#!/usr/bin/env python3
"""Score the Motion Doodles analyser on a fourthgen directory.

python tools/fourthgen/score.py --dir /tmp/fg1 [--show N] [--json]
Runs doodles.pipeline.analyze(strokes, flat_scene()) on every doodle and compares with
labels.json: gestures (kind, direction, loops) and motions (kind, loops), as sequences.
"""
from __future__ import annotations

import argparse
import difflib
import json
import os
import sys
from collections import Counter, defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.abspath(os.path.join(HERE, "..", "..")))

from doodles.pipeline import analyze  # noqa: E402
from doodles.world.scene import flat_scene  # noqa: E402


def gkey(g):
    return f"{g['kind']}{'>' if g['direction'] == 'right' else '<'}{g.get('loops') or 0}"


def mkey(m):
    return f"{m['kind']}{m.get('loops') or 0}"


def diff_patterns(want, got):
    out = []
    sm = difflib.SequenceMatcher(a=want, b=got, autojunk=False)
    for op, i0, i1, j0, j1 in sm.get_opcodes():
        if op == "equal":
            continue
        out.append(f"{' '.join(want[i0:i1]) or '-'} -> {' '.join(got[j0:j1]) or '-'}")
    return out


def table(title, rows):
    print(f"\n{title:<14} {'n':>4} {'gest%':>6} {'motion%':>8} {'both%':>6}")
    for k in sorted(rows):
        r = rows[k]
        n = r["n"]
        print(f"{k:<14} {n:>4} {100 * r['g'] / n:6.1f} {100 * r['m'] / n:8.1f}"
              f" {100 * r['b'] / n:6.1f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", default="/tmp/fg1")
    ap.add_argument("--show", type=int, default=25, help="failure patterns to list")
    ap.add_argument("--fails", action="store_true", help="list every failing file")
    a = ap.parse_args()
    labels = json.load(open(os.path.join(a.dir, "labels.json")))
    scene = flat_scene()
    tot = Counter()
    by_s, by_d = defaultdict(Counter), defaultdict(Counter)
    gpat, mpat = Counter(), Counter()
    fails = []
    for fn in sorted(labels):
        lab = labels[fn]
        strokes = json.load(open(os.path.join(a.dir, fn)))["strokes"]
        res = analyze(strokes, scene).to_json()
        wg = [gkey(g) for g in lab["gestures"]]
        gg = [gkey(g) for g in res["gestures"]]
        wm = [mkey(m) for m in lab["motions"]]
        gm = [mkey(m) for m in res["motions"]]
        ok_g, ok_m = wg == gg, wm == gm
        for c in (tot, by_s[lab["scenario"]], by_d[lab["device"]]):
            c["n"] += 1
            c["g"] += ok_g
            c["m"] += ok_m
            c["b"] += ok_g and ok_m
        if not ok_g:
            gpat.update(diff_patterns(wg, gg))
        if not ok_m:
            mpat.update(diff_patterns(wm, gm))
        if not (ok_g and ok_m):
            fails.append((fn, lab["device"], " ".join(wg), " ".join(gg),
                          " ".join(wm), " ".join(gm), res["tokens"]))
    n = tot["n"]
    print(f"{a.dir}: {n} doodles")
    print(f"all gestures right: {100 * tot['g'] / n:.1f}%"
          f"   all motions right: {100 * tot['m'] / n:.1f}%"
          f"   both: {100 * tot['b'] / n:.1f}%")
    table("scenario", by_s)
    table("device", by_d)
    print("\ngesture failure patterns (want -> got: count)")
    for p, c in gpat.most_common(a.show):
        print(f"  {c:4d}  {p}")
    print("\nmotion failure patterns (want -> got: count)")
    for p, c in mpat.most_common(a.show):
        print(f"  {c:4d}  {p}")
    if a.fails:
        print("\nfailing files")
        for f in fails:
            print(f"  {f[0]} [{f[1]}] tokens={f[6]}\n"
                  f"     want G: {f[2]}\n"
                  f"     got  G: {f[3]}\n"
                  f"     want M: {f[4]}\n"
                  f"     got  M: {f[5]}")


if __name__ == "__main__":
    main()
