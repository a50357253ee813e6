"""How the character gets to a far stroke's start (timeline.Flat.travel): figures per travel.

    python bench/travel_check.py [--levels] [--sessions] [--fps 60]

For hand-made pairs of strokes (a step, then a step drawn 300, 600, 900 or 1200 px away,
each way, on flat ground) and, with --sessions, the bundled 2D sessions (doodles/data/sessions),
every travel (frames of no motion that are not at rest: Frame.at_rest) is measured:
- px, s: how far the feet went and how long it took, first frame to the move's start;
- bounds: how many times it left the ground; longest: the longest bound (feet x, px);
- spread: over each flight (both feet up), how far each joint's offset from the CoM
  strays from its mean over the flight, the median over joints (px; ~0: one held shape,
  a cut-out thrown); the worst (smallest) over the travel's flights;
- shape/px: over the flights, the mean joint's change of offset per frame over the CoM's
  movement per frame (how much the body moves itself while it flies; a held shape ~0);
  shape/f: the same change per 60 fps frame (px; a drawn jump's: 5.9 and 6.4, tuning 018
  and 021; the one jump thrown across the screen, fifth review F8: ~1), the worst flight;
- drop: the pelvis's fall within the 0.2 s before each lift-off (px; <= 0: it only rises
  there, the crouch long over, no wind-up right before the push), the worst over bounds;
- step: the most any joint moves in a 60 fps frame (the joint-speed limit is 40 px);
- slowed: the speed governor's largest factor over the bounds (1.00: every bound is planned
  within the joint-speed limit, none had to be slowed to it);
- still: the longest run of frames in which no joint moves 0.5 px (a freeze);
- off: the feet's distance from the stroke's start when its move begins (px);
- keep: between two bounds (from the frame before touch-down to the frame after lift-off)
  the least CoM x speed per frame over the mean x speed of the slower flight (seventh
  outside review, F4: 0, a landing to a stop then a take-off); the worst contact; nan
  with one bound;
- stop: at the last landing, the frames from touch-down until the CoM's x speed is down
  to a fifth of what it was in the flight's last frame (F4: 4, a dead stop; a drawn
  jump's 6-8);
- rise: each flight's CoM rise over standing (the higher end's) over its length (feet
  x, px): the worst (lowest) bound (F4: 0.075; drawn jumps 0.21-1.56).
Prints one line per travel; never part of the pass/fail suite.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from doodles.character.skeleton import JOINT_NAMES  # noqa: E402
from doodles.io.character import default_character  # noqa: E402
from doodles.motion.simulate import Frame, frame_of, timeline_2d  # noqa: E402
from doodles.motion.types import Motion  # noqa: E402
from doodles.world.scene import flat_scene  # noqa: E402

GROUND_Y = 620.0
DISTANCES = (300, 600, 900, 1200)
STILL_PX = 0.5
PRE_LIFT_S = 0.2


def step_pair(d: float, way: int) -> list[Motion]:
    """A 70 px step, then (another stroke) a step d px away from where it ended."""
    x0 = 40.0 if way > 0 else 1240.0
    x1 = x0 + 70 * way
    x2 = x1 + d * way
    first = Motion("walk", 0, 0.0, 0.5, (x0, GROUND_Y), (x1, GROUND_Y),
                   ((x0 + x1) / 2, GROUND_Y - 30), "right" if way > 0 else "left", stroke=0)
    second = Motion("walk", 0, 1.0, 1.5, (x2, GROUND_Y), (x2 + 70 * way, GROUND_Y),
                    (x2 + 35 * way, GROUND_Y - 30), "right" if way > 0 else "left",
                    stroke=1)
    return [first, second]


def feet_x(f: Frame) -> float:
    return (f.joints["ankle_l"][0] + f.joints["ankle_r"][0]) / 2


def travels(frames: list[Frame]) -> list[tuple[int, int]]:
    """[start, end) frame ranges of the travels."""
    out, start = [], None
    for k, f in enumerate(frames):
        moving = f.motion is None and not f.at_rest
        if moving and start is None:
            start = k
        if not moving and start is not None:
            out.append((start, k))
            start = None
    if start is not None:
        out.append((start, len(frames)))
    return out


def flights(frames: list[Frame], a: int, b: int) -> list[tuple[int, int]]:
    out, start = [], None
    for k in range(a, b):
        up = not frames[k].planted
        if up and start is None:
            start = k
        if not up and start is not None:
            out.append((start, k))
            start = None
    if start is not None:
        out.append((start, b))
    return [(s, e) for s, e in out if e - s >= 3]


def offsets(frames: list[Frame]) -> np.ndarray:
    """frames x joints x 2: each joint less the CoM."""
    return np.array([[np.subtract(f.joints[n], f.com) for n in JOINT_NAMES] for f in frames])


def measure(frames: list[Frame], a: int, b: int, fps: float, start_x: float | None,
            slowed: float = float("nan")) -> dict:
    seg = frames[a:b]
    ups = flights(frames, a, b)
    spreads: list[float] = []
    shapes: list[float] = []
    per_frame: list[float] = []
    drops: list[float] = []
    for s, e in ups:
        off = offsets(frames[s:e])
        stray = np.hypot(*(off - off.mean(axis=0)).transpose(2, 0, 1)).max(axis=0)
        spreads.append(float(np.median(stray)))
        change = np.hypot(*np.diff(off, axis=0).transpose(2, 0, 1)).mean(axis=1).sum()
        com = np.array([f.com for f in frames[s:e]])
        moved = np.hypot(*np.diff(com, axis=0).T).sum()
        shapes.append(float(change / max(moved, 1e-9)))
        per_frame.append(float(change / max(e - s - 1, 1)) * fps / 60.0)
        w = max(a, s - int(round(PRE_LIFT_S * fps)))
        pelvis = [frames[k].joints["pelvis"][1] for k in range(w, s + 1)]   # y down
        drops.append(max(pelvis) - pelvis[0])
    stops = [feet_x(frames[a])] + [feet_x(frames[min(e, b - 1)]) for _, e in ups]
    lengths = [abs(stops[i + 1] - stops[i]) for i in range(len(stops) - 1)]
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames[max(a - 1, 0):b + 1]])
    moves = np.hypot(*np.diff(pts, axis=0).transpose(2, 0, 1)).max(axis=1)
    step = float(moves.max()) * fps / 60.0
    still = longest_run(moves[1:-1] < STILL_PX * 60.0 / fps)      # (within the travel)
    end = frames[min(b, len(frames) - 1)]
    keep, stop, rise = contact_figures(frames, a, b, ups, lengths, fps)
    return {"keep": keep, "stop": stop, "rise": rise,
            "px": abs(feet_x(end) - feet_x(seg[0])), "s": seg[-1].t - seg[0].t + 1 / fps,
            "bounds": len(ups), "longest": max(lengths, default=0.0),
            "spread": min(spreads, default=0.0),
            "spread_med": statistics.median(spreads) if spreads else 0.0,
            "shape": min(shapes, default=0.0), "shape_f": min(per_frame, default=0.0),
            "drop": min(drops, default=0.0), "step": step, "slowed": slowed, "still": still,
            "off": abs(feet_x(end) - start_x) if start_x is not None else float("nan")}


def contact_figures(frames: list[Frame], a: int, b: int, ups: list[tuple[int, int]],
                    lengths: list[float], fps: float) -> tuple[float, float, float]:
    """keep, stop and rise (module doc) of one travel."""
    x = np.array([f.com[0] for f in frames])
    speed = np.abs(np.diff(x)) * fps / 60.0            # px per 60 fps frame, frame k -> k+1
    keeps = []
    for (s0, e0), (s1, e1) in zip(ups, ups[1:]):
        # (over the slower of the two flights: a short bound off a box after a long one)
        flown = min(float(speed[s0:e0 - 1].mean()), float(speed[s1:e1 - 1].mean()))
        keeps.append(float(speed[e0 - 1:s1 + 1].min()) / max(flown, 1e-9))
    stop = float("nan")
    if ups:
        e = ups[-1][1]
        v0 = speed[e - 2]                               # the flight's last frame
        slow = [k for k in range(e - 1, min(b, len(speed))) if speed[k] <= 0.2 * v0]
        stop = float(slow[0] - (e - 2)) * 60.0 / fps if slow else float("nan")   # (as F4 counts)
    # standing CoM height over the ankles, from the body at rest before the travel
    stand = frames[a].com[1] - (frames[a].joints["ankle_l"][1] + frames[a].joints["ankle_r"][1]) / 2
    rises = []
    for (s, e), length in zip(ups, lengths):
        ends = [(frames[k].joints["ankle_l"][1] + frames[k].joints["ankle_r"][1]) / 2 + stand
                for k in (s - 1, min(e, len(frames) - 1))]
        top = min(f.com[1] for f in frames[s:e])
        rises.append((min(ends) - top) / max(length, 1e-9))
    return (min(keeps, default=float("nan")), stop, min(rises, default=float("nan")))


def longest_run(flags: np.ndarray) -> int:
    best = run = 0
    for flag in flags:
        run = run + 1 if flag else 0
        best = max(best, run)
    return best


def line(name: str, m: dict) -> str:
    return (f"{name:20s} {m['px']:5.0f} px {m['s']:4.2f} s  bounds {m['bounds']}"
            f"  longest {m['longest']:4.0f}  spread {m['spread']:4.1f} (median "
            f"{m['spread_med']:4.1f})  shape/px {m['shape']:4.2f} /f {m['shape_f']:4.1f}"
            f"  drop {m['drop']:5.1f}  step {m['step']:4.1f}  slowed {m['slowed']:4.2f}"
            f"  still {m['still']}  off {m['off']:4.1f}  keep {m['keep']:4.2f}"
            f"  stop {m['stop']:3.0f}  rise {m['rise']:5.3f}")


def performed(motions: list[Motion], character, scene, fps: float
              ) -> tuple[list[Frame], list[float]]:
    """perform()'s frames (recovering after each stroke, as the app does), and for each
    frame the governor's factor of the run it comes from (1.0 at rest)."""
    timeline = timeline_2d(character, scene, motions[0].start[0], recover=True)
    timeline.add(motions)
    shown = timeline.run_to_end(fps)
    return ([frame_of(s) for s in shown],
            [s.act.run.stretch if s.act is not None else 1.0 for s in shown])


def slowed_over(factors: list[float], a: int, b: int) -> float:
    return max(factors[a:b], default=1.0)


def pairs(fps: float) -> list[tuple[str, dict]]:
    character, scene = default_character(), flat_scene()
    out = []
    for d in DISTANCES:
        for way in (1, -1):
            motions = step_pair(d, way)
            frames, factors = performed(motions, character, scene, fps)
            for a, b in travels(frames):
                name = f"{d} px {'right' if way > 0 else 'left'}"
                out.append((name, measure(frames, a, b, fps, motions[1].start[0],
                                          slowed_over(factors, a, b))))
    return out


def levels(fps: float) -> list[tuple[str, dict]]:
    """Two 70 px steps on levels/park.yaml and levels/steps.yaml (their box, platform and
    stairs on the way: tuned on), hills.yaml and gap.yaml (its pit), each way, as
    tests/test_travel_bounds.py's."""
    from doodles.services.scene import scene_for
    character, out = default_character(), []
    for level in ("park", "steps", "hills", "gap"):
        scene = scene_for(level, "default")
        g = scene.ground_at
        for x0, x2 in ((100, 1000), (1100, 150)):
            way = 1 if x2 > x0 else -1
            x1, x3 = x0 + 70 * way, x2 + 70 * way
            side = "right" if way > 0 else "left"
            motions = [Motion("walk", 0, 0.0, 0.5, (x0, g(x0)), (x1, g(x1)),
                              ((x0 + x1) / 2, g(x0) - 30), side, stroke=0),
                       Motion("walk", 0, 1.0, 1.5, (x2, g(x2)), (x3, g(x3)),
                              ((x2 + x3) / 2, g(x2) - 30), side, stroke=1)]
            frames, factors = performed(motions, character, scene, fps)
            for a, b in travels(frames):
                out.append((f"{level} {side}", measure(frames, a, b, fps, x2,
                                                       slowed_over(factors, a, b))))
    return out


def sessions(fps: float) -> list[tuple[str, dict]]:
    from doodles.io.session import load_session
    from doodles.pipeline import analyze
    from doodles.services.scene import scene_for
    from doodles.services.simulate import character_of
    out = []
    for path in sorted((ROOT / "doodles" / "data" / "sessions").glob("*.yaml")):
        session = load_session(path)
        if getattr(session, "mode", "2d") != "2d" or len(session.cast) > 1:
            continue                 # (as services.simulate.perform_session, one character)
        scene = scene_for(session.level, session.character)
        motions = list(analyze(session.strokes, scene).motions)
        if not motions:
            continue
        frames, factors = performed(motions, character_of(session.character), scene, fps)
        for a, b in travels(frames):
            nxt = frames[b] if b < len(frames) else None
            index = nxt.motion_index if nxt is not None else None
            start = motions[index].start[0] if index is not None else None
            out.append((f"{path.stem} {frames[a].t:.2f} s",
                        measure(frames, a, b, fps, start, slowed_over(factors, a, b))))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sessions", action="store_true")
    parser.add_argument("--levels", action="store_true")
    parser.add_argument("--fps", type=float, default=60.0)
    args = parser.parse_args()
    rows = (pairs(args.fps) + (levels(args.fps) if args.levels else [])
            + (sessions(args.fps) if args.sessions else []))
    for name, m in rows:
        print(line(name, m))


if __name__ == "__main__":
    main()
