#!/usr/bin/env python3
"""Contact sheet of fourthgen doodles.

python tools/fourthgen/plot.py DIR OUT.png [--first N] [--only SUBSTR]
"""
import argparse
import json
import os

from PIL import Image, ImageDraw

GROUND = 620.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("out")
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--only", default="")
    ap.add_argument("--cols", type=int, default=4)
    ap.add_argument("--full", action="store_true", help="show the whole screen, not the bbox")
    a = ap.parse_args()
    labels = json.load(open(os.path.join(a.dir, "labels.json")))
    names = [n for n in sorted(labels) if a.only in n or a.only in labels[n]["device"]]
    names = names[a.first:a.first + a.n]
    cw, ch = 420, 300
    rows = (len(names) + a.cols - 1) // a.cols
    img = Image.new("RGB", (cw * a.cols, ch * rows), "white")
    dr = ImageDraw.Draw(img)
    for k, n in enumerate(names):
        ox, oy = (k % a.cols) * cw, (k // a.cols) * ch
        pts = json.load(open(os.path.join(a.dir, n)))["strokes"][0]
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        if a.full:
            x0, x1, y0, y1 = 0, 1280, 0, 720
        else:
            x0, x1 = min(xs) - 20, max(xs) + 20
            y0, y1 = min(min(ys), GROUND - 90) - 15, max(max(ys), GROUND) + 15
        s = min((cw - 10) / (x1 - x0), (ch - 60) / (y1 - y0))

        def X(x, ox=ox, x0=x0, s=s):
            return ox + 5 + (x - x0) * s

        def Y(y, oy=oy, y0=y0, s=s):
            return oy + 50 + (y - y0) * s

        dr.rectangle([ox, oy, ox + cw - 1, oy + ch - 1], outline=(200, 200, 200))
        dr.line([X(x0), Y(GROUND), X(x1), Y(GROUND)], fill=(0, 160, 0))
        dr.line([X(x0), Y(GROUND - 84), X(x1), Y(GROUND - 84)], fill=(230, 200, 200))
        dr.line([X(x0), Y(GROUND - 84), X(x0) + 128.48 * s, Y(GROUND - 84)],
                fill=(220, 80, 80), width=2)
        dr.line([(X(x), Y(y)) for x, y in zip(xs, ys)], fill=(0, 0, 180), width=1)
        for x, y in zip(xs, ys):
            dr.point((X(x), Y(y)), fill=(255, 0, 0))
        dr.ellipse([X(xs[0]) - 3, Y(ys[0]) - 3, X(xs[0]) + 3, Y(ys[0]) + 3], outline=(0, 150, 0))
        lb = labels[n]
        g = " ".join(f"{x['kind'][:5]}{'>' if x['direction'] == 'right' else '<'}"
                     f"{x['loops'] or ''}" for x in lb["gestures"])
        m = " ".join(f"{x['kind']}{x['loops'] or ''}" for x in lb["motions"])
        head = f"{n} {lb['device']} {lb.get('drawer','')} {pts[-1][2]:.2f}s {len(pts)}pt"
        dr.text((ox + 4, oy + 3), head, fill=(0, 0, 0))
        dr.text((ox + 4, oy + 16), g, fill=(0, 0, 120))
        dr.text((ox + 4, oy + 29), m, fill=(120, 0, 0))
    img.save(a.out)


if __name__ == "__main__":
    main()
