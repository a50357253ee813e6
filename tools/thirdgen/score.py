#!/usr/bin/env python3
"""Score the analyser on tools/thirdgen's doodles: every gesture right, every motion right.

python tools/thirdgen/score.py [--dir tools/thirdgen/out] [--plot DIR [--per N]]
"""
import argparse
import collections
import difflib
import json
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, ROOT)

from doodles import pipeline  # noqa: E402
from doodles.config import default_config  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402


def g_str(g):
    return f"{g['kind']}{'>' if g['direction'] == 'right' else '<'}" + (f"x{g['loops']}" if g["loops"] else "")


def m_str(m):
    return m["kind"] + (f"x{m['loops']}" if m["loops"] else "")


def patterns(want, got, counter):
    """Aligned differences, e.g. 'arc> -> spike>' or 'line< -> (none)'."""
    for op, a0, a1, b0, b1 in difflib.SequenceMatcher(None, want, got, autojunk=False).get_opcodes():
        if op != "equal":
            counter[f"{' '.join(want[a0:a1]) or '(none)'} -> {' '.join(got[b0:b1]) or '(none)'}"] += 1


def plot(path, out_png, label, result, scene):
    from PIL import Image, ImageDraw
    pts = json.load(open(path))["strokes"][0]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    gy, jt = scene.ground_y, scene.ground_y - scene.jump_threshold
    x0, x1 = min(xs) - 30, max(xs) + 30
    y0, y1 = min(min(ys), jt) - 30, max(max(ys), gy) + 30
    k = min(900 / (x1 - x0), 500 / (y1 - y0), 4)
    W, H = int((x1 - x0) * k), int((y1 - y0) * k) + 60
    im = Image.new("RGB", (W, H), "white")
    d = ImageDraw.Draw(im)
    tr = lambda x, y: ((x - x0) * k, (y - y0) * k + 60)
    d.line([tr(x0, gy), tr(x1, gy)], fill=(120, 90, 40), width=2)
    d.line([tr(x0, jt), tr(x1, jt)], fill=(200, 200, 255), width=1)
    step = scene.max_step_length
    d.line([tr(xs[0], gy + 8), tr(xs[0] + step * (1 if xs[-1] >= xs[0] else -1), gy + 8)], fill=(255, 150, 150), width=3)
    d.line([tr(x, y) for x, y in zip(xs, ys)], fill=(30, 30, 30), width=2)
    for i, (x, y) in enumerate(zip(xs, ys)):
        c = int(255 * i / max(1, len(xs) - 1))
        px, py = tr(x, y)
        d.ellipse([px - 2, py - 2, px + 2, py + 2], fill=(c, 60, 255 - c))
    px, py = tr(xs[0], ys[0])
    d.ellipse([px - 6, py - 6, px + 6, py + 6], outline=(0, 160, 0), width=2)
    d.text((5, 3), f"{os.path.basename(path)} [{label['device']}]  tokens {result['tokens']}", fill="black")
    d.text((5, 18), "want " + " ".join(map(g_str, label["gestures"])) + " | " + " ".join(map(m_str, label["motions"])), fill="black")
    d.text((5, 33), "got  " + " ".join(map(g_str, result["gestures"])) + " | " + " ".join(map(m_str, result["motions"])), fill="black")
    im.save(out_png)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default=os.path.join(os.path.dirname(__file__), "out"))
    ap.add_argument("--plot", metavar="DIR", help="write PNGs of a few doodles per scenario")
    ap.add_argument("--per", type=int, default=2, help="doodles per scenario to plot (failures first)")
    a = ap.parse_args()
    labels = json.load(open(os.path.join(a.dir, "labels.json")))
    config = default_config()
    rows = collections.defaultdict(lambda: [0, 0, 0])
    dev_rows = collections.defaultdict(lambda: [0, 0, 0])
    g_pat, m_pat = collections.Counter(), collections.Counter()
    results, fails = {}, []
    for name, lab in labels.items():
        path = os.path.join(a.dir, name)
        s = load_session(path)
        res = pipeline.analyze(s.strokes, scene_for(s.level, s.character, config), config).to_json()
        results[name] = res
        want_g, got_g = list(map(g_str, lab["gestures"])), list(map(g_str, res["gestures"]))
        want_m, got_m = list(map(m_str, lab["motions"])), list(map(m_str, res["motions"]))
        ok_g, ok_m = want_g == got_g, want_m == got_m
        for r in (rows[lab["scenario"]], dev_rows[lab.get("device", "?")]):
            r[0] += 1
            r[1] += ok_g
            r[2] += ok_m
        if not ok_g:
            patterns(want_g, got_g, g_pat)
        if not ok_m:
            patterns(want_m, got_m, m_pat)
        if not (ok_g and ok_m):
            fails.append(name)
    n = len(labels)
    tot_g, tot_m = sum(r[1] for r in rows.values()), sum(r[2] for r in rows.values())
    print(f"{n} doodles: every gesture right {100 * tot_g / n:.1f} %, every motion right {100 * tot_m / n:.1f} %\n")
    for title, table in (("scenario", rows), ("device", dev_rows)):
        print(f"{title:<16} {'n':>4} {'gest%':>7} {'motion%':>8}")
        for k in sorted(table):
            c, g, m = table[k]
            print(f"{k:<16} {c:>4} {100 * g / c:>7.1f} {100 * m / c:>8.1f}")
        print()
    for title, pat in (("gesture", g_pat), ("motion", m_pat)):
        print(f"{title} failure patterns (want -> got: count)")
        for k, v in pat.most_common():
            print(f"  {v:>3}  {k}")
        print()
    print("failing files:", " ".join(fails) or "none")
    if a.plot:
        os.makedirs(a.plot, exist_ok=True)
        by_scen = collections.defaultdict(list)
        for name in sorted(labels, key=lambda nm: nm not in fails):
            by_scen[labels[name]["scenario"]].append(name)
        sc = scene_for("default", "default", config)
        for names in by_scen.values():
            for name in names[:a.per]:
                plot(os.path.join(a.dir, name), os.path.join(a.plot, name[:-5] + ".png"),
                     labels[name], results[name], sc)
        print(f"plots in {a.plot}")


if __name__ == "__main__":
    main()
