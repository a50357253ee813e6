"""Clean parametric doodles for unit tests (the human-like corpus is tests/corpus).

Every function returns points [x, y, t] in screen pixels (y down) and seconds, drawn at
a steady pace, rounded to whole pixels: the simplest stroke a gesture can be.
"""

from __future__ import annotations

import math

GROUND = 620.0


def _slowdown(path: list[tuple[float, float]]) -> list[float]:
    """Speed factor at each path point: a hand slows to a fifth of its pace at a corner."""
    factors = []
    for i in range(len(path)):
        a, b = path[max(0, i - 3)], path[min(len(path) - 1, i + 3)]
        p = path[i]
        ang_in = math.atan2(p[1] - a[1], p[0] - a[0]) if p != a else None
        ang_out = math.atan2(b[1] - p[1], b[0] - p[0]) if b != p else None
        if ang_in is None or ang_out is None:
            factors.append(1.0)
            continue
        turn = abs((ang_out - ang_in + math.pi) % (2 * math.pi) - math.pi)
        factors.append(1.0 - 0.8 * min(1.0, turn / math.radians(50)))
    return factors


def _timed(path: list[tuple[float, float]], speed_px_s: float = 400.0, t0: float = 0.0,
           hz: float = 100.0) -> list[list[float]]:
    """Sample a dense path at hz with the pen moving at speed_px_s, slower at corners."""
    out = [[round(path[0][0]), round(path[0][1]), t0]]
    slow = _slowdown(path)
    t, clock = t0, t0
    for k, ((ax, ay), (bx, by)) in enumerate(zip(path, path[1:])):
        d = math.hypot(bx - ax, by - ay)
        clock += d / (speed_px_s * slow[k])
        while t + 1.0 / hz <= clock:
            t += 1.0 / hz
            f = 1.0 - (clock - t) * speed_px_s * slow[k] / d if d else 1.0
            out.append([round(ax + f * (bx - ax)), round(ay + f * (by - ay)), round(t, 3)])
    t += 1.0 / hz
    out.append([round(path[-1][0]), round(path[-1][1]), round(t, 3)])
    return out


def arc_path(x0: float, width: float, height: float, apex: float = 0.5,
             n: int = 60) -> list[tuple[float, float]]:
    """A round bump (half an ellipse) from (x0, ground) to (x0 + width, ground), warped
    sideways so that its top is at fraction `apex` of the way. A negative width draws it
    right to left.
    """
    power = math.log(apex) / math.log(0.5)
    pts = []
    for i in range(n + 1):
        theta = math.pi * (1 - i / n)
        u = (1 + math.cos(theta)) / 2          # 0 .. 1 along the span
        pts.append((x0 + width * u ** power, GROUND - height * math.sin(theta)))
    return pts


def polyline_path(corners: list[tuple[float, float]],
                  n_per: int = 20) -> list[tuple[float, float]]:
    pts = [corners[0]]
    for (ax, ay), (bx, by) in zip(corners, corners[1:]):
        pts += [(ax + (bx - ax) * k / n_per, ay + (by - ay) * k / n_per)
                for k in range(1, n_per + 1)]
    return pts


def hat_path(x: float, w: float, h: float) -> list[tuple[float, float]]:
    """A hat (a hop's doodle): up, across and down, w wide and h high, from x."""
    return polyline_path([(x, GROUND), (x + 6, GROUND - h), (x + w - 6, GROUND - h),
                          (x + w, GROUND)])


def spike_path(x: float, w: float, h: float) -> list[tuple[float, float]]:
    """A spike (a stiff step's, a jump-stomp's doodle): up to a point and down."""
    return polyline_path([(x, GROUND), (x + w / 2, GROUND - h), (x + w, GROUND)])


def loop_path(x0: float, loops: int, radius: float, advance: float, down: bool,
              leftward: bool = False) -> list[tuple[float, float]]:
    """Trochoid loops. up-loop: counter-clockwise cursive l's (for rightward drawing), a
    prolate cycloid with its loops at the top; down-loop: a clockwise wheel rolling
    forward, entered and left through an arc."""
    n = 90 * loops
    sign = -1 if leftward else 1
    if not down:
        pts = []
        for i in range(n + 1):
            th = 2 * math.pi * loops * i / n
            x = advance * (i / n) * loops + radius * math.sin(th)
            pts.append((x0 + sign * x, GROUND - radius * 1.2 * (1 - math.cos(th))))
        return pts
    pts = []
    # down-loop: up and over (half turn), `loops` full clockwise turns, then down
    total = math.pi + 2 * math.pi * loops
    cx, cy = x0, GROUND - radius
    for i in range(n + 60 + 1):
        th = total * i / (n + 60)
        # angle measured clockwise from the leftmost point of the wheel
        ang = math.pi - th
        drift = advance * th / (2 * math.pi)
        x = cx + radius + radius * math.cos(ang) + drift
        y = cy - radius * math.sin(ang)
        pts.append((x0 + sign * (x - x0), y))
    pts.append((pts[-1][0], GROUND))
    return pts


def stroke(*paths: list[tuple[float, float]], speed_px_s: float = 400.0,
           hz: float = 100.0) -> list[list[float]]:
    """Join paths into one stroke, drawn at a steady speed."""
    joined: list[tuple[float, float]] = []
    for p in paths:
        joined += p if not joined else p[1:]
    return _timed(joined, speed_px_s, hz=hz)


def mirror(points: list[list[float]], axis_x: float = 640.0) -> list[list[float]]:
    return [[2 * axis_x - x, y, t] for x, y, t in points]


def fed(points):
    """Feed points one by one into a new incremental Analyzer, as the app does: the
    analyser, and every gesture it reported (while drawing, then at pen-up)."""
    from doodles.sketch.analyzer import Analyzer

    analyzer = Analyzer()
    seen = []
    for x, y, t in points:
        seen += analyzer.add(x, y, t)
    seen += analyzer.finish()
    return analyzer, seen


def screen_arc(x0, y0, x1, y1, height, t0, dur, n=30):
    """A bump from screen point (x0, y0) to (x1, y1), `height` px up, drawn in `dur` s."""
    return [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n - height * math.sin(math.pi * i / n),
             t0 + dur * i / n) for i in range(n + 1)]


def arc_chain(points, height, dur):
    """One stroke of bumps through the screen points, each `dur` seconds."""
    out: list = []
    for n, ((a, b), (c, d)) in enumerate(zip(points, points[1:])):
        seg = screen_arc(a, b, c, d, height, n * dur, dur)
        out += seg[1:] if out else seg
    return tuple(out)


def whole_pixel_scribble(n: int, seed: int = 5) -> list[list[float]]:
    """A random walk of n points at whole pixels, 120 Hz, inside the window: a scribble
    for the analyser's cost and bookkeeping (the same stroke for every seed)."""
    import numpy as np
    rng = np.random.default_rng(seed)
    x, y, out = 640.0, 400.0, []
    for k in range(n):
        x = min(1200.0, max(80.0, x + rng.normal(0, 9)))
        y = min(680.0, max(80.0, y + rng.normal(0, 9)))
        out.append([round(x), round(y), k / 120])
    return out
