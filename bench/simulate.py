"""How many times faster than real time a 10,000-point doodle simulates (issue 3).

    python bench/simulate.py [--points 10000] [--fps 60]

Prints one line of figures; never part of the pass/fail suite.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from doodles.io.character import default_character  # noqa: E402
from doodles.motion.simulate import simulate_motions  # noqa: E402
from doodles.pipeline import analyze  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402


def doodle(points: int, hz: float = 100.0) -> list[tuple[float, float, float]]:
    """Steps, hops and jumps back and forth across the scene, sampled at hz."""
    out = []
    for i in range(points):
        t = i / hz
        phase = (t % 0.6) / 0.6                              # one 0.6 s, 80 px arc
        lap = (t // 0.6) % 12
        x = 200 + 80 * ((lap if lap < 6 else 12 - lap) + (phase if lap < 6 else -phase))
        height = 30 if int(t // 0.6) % 5 else 110
        out.append((x, 620 - height * math.sin(math.pi * phase), t))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--points", type=int, default=10_000)
    parser.add_argument("--fps", type=float, default=60.0)
    args = parser.parse_args()
    scene, character = scene_for(), default_character()
    stroke = doodle(args.points)
    t0 = time.perf_counter()
    motions = analyze([stroke], scene).motions
    t1 = time.perf_counter()
    frames = simulate_motions(motions, character, scene, args.fps)
    t2 = time.perf_counter()
    played = frames[-1].t if frames else 0.0
    print(f"{args.points} points, {len(motions)} motions, {len(frames)} frames, {played:.1f} s of "
          f"animation: analyse {t1 - t0:.2f} s, synthesise {t2 - t1:.2f} s "
          f"= {played / max(t2 - t1, 1e-9):.0f}x real time (synthesis), "
          f"{played / max(t2 - t0, 1e-9):.0f}x (both)")


if __name__ == "__main__":
    main()
