"""Non-stop drawing for a long time: is memory flat and are frame times steady? (issue 4)

    python bench/soak.py [--minutes 30] [--warmup 2]

A scripted child draws into the app without a pause, through posted mouse events, on the
virtual clock (so 30 minutes of drawing run faster than real time): steps, jumps, flips,
lines, scribbles, taps, strokes off the edge; an undo now and then, and a clear whenever
the screen is full (every 12 strokes), as a child would. Every minute of drawing it notes
the process's memory (RSS) and that minute's frame times. Prints one JSON line with
the memory drift after warm-up (%) and the p50/p99 frame times of the first and last
minutes after warm-up.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np  # noqa: E402
import pygame  # noqa: E402
import shapes  # noqa: E402
from app_helpers import draw_stroke, make_app, post_mouse  # noqa: E402

STROKES_PER_SCREEN = 12


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def doodle(rng: np.random.Generator) -> list:
    """One stroke a child might draw: mostly doodles, sometimes a mistake."""
    x0 = float(rng.uniform(120, 700))
    kind = rng.choice(["steps", "jump", "flip", "line", "scribble", "tap", "edge", "hat"])
    if kind == "steps":
        return shapes.stroke(*[shapes.arc_path(x0 + 90 * i, 90, 30) for i in range(4)])
    if kind == "jump":
        return shapes.stroke(shapes.arc_path(x0, 90, 30), shapes.arc_path(x0 + 90, 220, 160))
    if kind == "flip":
        return shapes.stroke(
            shapes.loop_path(x0, int(rng.integers(1, 3)), 60, 130, bool(rng.random() < 0.5))
        )
    if kind == "line":
        return shapes.stroke(shapes.polyline_path([(x0, 620), (x0 + 300, 620)]))
    if kind == "hat":
        return shapes.stroke(
            shapes.polyline_path([(x0, 620), (x0 + 20, 520), (x0 + 120, 520), (x0 + 140, 620)])
        )
    if kind == "tap":
        return [[x0, 400.0, 0.0]]
    if kind == "edge":
        return [[1150 + 3 * i, 500 - 2 * i, i * 0.01] for i in range(120)]
    return [
        [x0 + 150 * math.sin(i * 1.3), 350 + 120 * math.cos(i * 2.1), i * 0.01] for i in range(300)
    ]


def press(app, name: str) -> None:
    button = next(b for b in app.draw_screen.toolbar.buttons if b.name == name)
    post_mouse("down", *button.rect.center)
    post_mouse("up", *button.rect.center)
    app.frame()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0, help="minutes of drawing (virtual)")
    parser.add_argument("--warmup", type=float, default=2.0, help="minutes not counted")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as folder:
        app = make_app(Path(folder))
        app.draw_screen.options.trail = True
        app.draw_screen.options.parabolae = True
        minutes, strokes, next_minute, frames_at = [], 0, 60.0, 0
        while app.clock.now() < args.minutes * 60:
            draw_stroke(app, doodle(rng))
            strokes += 1
            if rng.random() < 0.1:
                press(app, "undo")
            if strokes % STROKES_PER_SCREEN == 0:
                press(app, "clear")
            if app.clock.now() >= next_minute:
                ms = app.stats.ms(frames_at)
                minutes.append(
                    {
                        "rss_mb": rss_mb(),
                        "p50": float(np.percentile(ms, 50)),
                        "p99": float(np.percentile(ms, 99)),
                        "frames": len(ms),
                    }
                )
                frames_at, next_minute = app.stats.count, next_minute + 60.0
                print(
                    f"minute {len(minutes)}: {minutes[-1]['rss_mb']:.1f} MB, "
                    f"p50 {minutes[-1]['p50']:.2f} ms, p99 {minutes[-1]['p99']:.2f} ms",
                    file=sys.stderr,
                )
        app.close()
    pygame.quit()
    counted = minutes[int(args.warmup) :] or minutes
    first, last = counted[0], counted[-1]
    print(
        json.dumps(
            {
                "minutes": len(minutes),
                "strokes": strokes,
                "rss_mb_after_warmup": round(first["rss_mb"], 1),
                "rss_mb_end": round(last["rss_mb"], 1),
                "rss_drift_pct": round(100 * (last["rss_mb"] / first["rss_mb"] - 1), 2),
                "rss_max_mb": round(max(m["rss_mb"] for m in counted), 1),
                "frame_ms_p50_first": round(first["p50"], 3),
                "frame_ms_p50_last": round(last["p50"], 3),
                "frame_ms_p99_first": round(first["p99"], 3),
                "frame_ms_p99_last": round(last["p99"], 3),
            }
        )
    )


if __name__ == "__main__":
    main()
