"""Landings (issue 16): after touch-down does the body keep going, slow down and stop, or
does it stop dead and spring back against the travel? And (--takeoff) before a take-off,
does the wind-up lurch against the travel?

    python bench/landing_check.py [--split tuning stress heldout sessions] [--before REV]
                                  [--hand] [--worst N] [--takeoff]

Every corpus session (tests/corpus/<split>/*.json, the bundled sessions) is analysed and
performed as the app does (recovery to standing after each stroke, doodles/motion/synth/
recover.py); --hand adds hand-made moves of every airborne kind in both directions. For
each motion with a flight and a landing (its state after the `until: contact` one), from
the last airborne frame to the end of the motion, and on through the recovery to standing
when the stroke ends there, the horizontal speed of the centre of mass and of the pelvis,
signed along the travel (+: the way the doodle goes), px per 60 fps frame:

- back/frame: the worst single-frame speed against the travel (0: never goes back)
- back px:    the most the body goes back against the travel in all (the largest fall of
              its position along the travel below the farthest it had got)
- kept 1, 2:  the speed in the first and second frame on the ground as a share of the
              speed in the last frame in the air (1: keeps it; 0: stops dead)
- drop px:    how far the body still travels after touch-down (the landing's stopping
              distance)

and vertically (the CoM's fall, px per 60 fps frame, y down; --vertical prints these; the
definitions of /tmp/review20's vert.py, the fifth outside review's F2):

- v kept1:    the fall speed in the first frame after the touch-down frame (the first in
              the landing state) as a share of the speed in the touch-down frame (1: keeps
              falling as fast; 0: stops dead)
- sink px:    how far the CoM goes on down after the touch-down frame, to its lowest
- stop frames: frames after the touch-down frame until the fall is below STOP_SHARE of
              its speed in the touch-down frame (the give's length)
- fold:       the least height of the hips over a planted ankle in the landing, a share of the
              leg (the legs' reach: how deep the knees give)

per motion kind and direction: how many, the worst (max) and the median. --before REV
runs the same check on the synthesis of git revision REV (its doodles/ package, exported
with `git archive` into a temporary folder) on the same data, in the same run, and prints
both. A benchmark prints figures; tests/test_landing.py asserts the bound on drawn strokes.

--takeoff: for each airborne motion (AIRBORNE_KINDS), from its first frame to its take-off
(the last frame with a foot planted before the first with none), the most the CoM and the
pelvis go back against the travel (the largest fall of their position along the travel
below the farthest they had got, the start included), px; per kind and direction the
worst, the median and how many go back more than TAKEOFF_BACK_PX. tests/test_takeoff.py
asserts the bound.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if "--root" in sys.argv:                       # a revision's doodles/ package (--before)
    sys.path.insert(0, sys.argv[sys.argv.index("--root") + 1])
elif str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

STOP_SHARE = 0.1              # a fall this much slower than at touch-down has stopped
FALLING_PX = 2.0              # landings falling slower than this a frame have no vertical figures
BACK_PX = 1.0                  # a landing going back more than this in all is counted
TAKEOFF_BACK_PX = 5.0          # a take-off's wind-up going back more than this is counted
HAND = [                       # (kind, x0, x1, apex height, seconds, loops): both ways
    ("jump", 300, 460, 100, 0.9, 0), ("jump", 300, 560, 160, 0.9, 0),
    ("jump-stomp", 300, 420, 200, 0.9, 0), ("hop", 300, 380, 60, 0.8, 0),
    ("leap", 300, 520, 150, 1.2, 0), ("front-flip", 300, 520, 220, 2.0, 1),
    ("back-flip", 380, 600, 240, 2.4, 2), ("cartwheel", 300, 520, 200, 2.0, 1),
    ("skip", 300, 400, 60, 0.8, 0)]


def touchdown_states() -> dict[str, str]:
    """motion kind -> the name of the state its flight touches down into (the state after
    its `until: contact` one, in a controller with a flight)."""
    from doodles.motion.synth.registry import default_controllers
    out = {}
    for spec in default_controllers().values():
        names = [s.name for s in spec.states]
        flies = any(b == "flight" for s in spec.states for b, _ in s.behaviours)
        for k, st in enumerate(spec.states[:-1]):
            if flies and st.until == "contact":
                out[spec.motion] = names[k + 1]
    return out


def at_rest(frame) -> bool:
    """Is a frame with no motion a recovery's (or standing), not the jump to a far
    stroke's start? A revision (--before) from before Frame.at_rest: its recover.resting
    read the state's name; one from before the jump to a far stroke: every such frame."""
    if hasattr(frame, "at_rest"):
        return frame.at_rest
    try:
        from doodles.motion.synth.recover import resting
    except ImportError:
        return True
    return resting(frame.state)


def measure(motions, frames, timings) -> list[dict]:
    """One row per landing in a performed chain (see the module doc)."""
    states = touchdown_states()
    com = np.array([f.com[0] for f in frames])
    pelvis = np.array([f.joints["pelvis"][0] for f in frames])
    index = np.array([-1 if f.motion_index is None else f.motion_index for f in frames])
    rows = []
    for i, m in enumerate(motions):
        name = states.get(m.kind)
        own = np.flatnonzero(index == i)
        if name is None or own.size == 0:
            continue
        down = [k for k in own if (frames[k].state or "").startswith(name)]
        if not down or down[0] < 2:
            continue
        k = down[0]
        end = int(own[-1])
        while end + 1 < len(frames) and index[end + 1] == -1 \
                and at_rest(frames[end + 1]):                 # ... and its recovery
            end += 1
        sign = 1.0 if m.end[0] >= m.start[0] else -1.0
        row = {"kind": m.kind, "dir": "right" if sign > 0 else "left"}
        for what, x in (("com", com), ("pelvis", pelvis)):
            along = sign * x[k - 1:end + 1]
            v = np.diff(along)
            v_in = sign * (x[k - 1] - x[k - 2])
            row[what] = {
                "back_frame": float(max(0.0, -v.min())) if v.size else 0.0,
                "back_px": float((np.maximum.accumulate(along) - along).max()),
                "kept1": float(v[0] / v_in) if abs(v_in) > 0.5 and v.size > 0 else None,
                "kept2": float(v[1] / v_in) if abs(v_in) > 0.5 and v.size > 1 else None,
                "drop_px": float(along.max() - along[0]),
                "v_in": float(v_in)}
        row["vert"] = _vertical(frames, k, end)
        rows.append(row)
    return rows


def _vertical(frames, k: int, end: int) -> dict | None:
    """The vertical figures of a landing whose touch-down frame is k (see the module doc);
    None if it was falling slower than FALLING_PX a frame (a flip coming out of its tuck)."""
    y = np.array([f.com[1] for f in frames[k - 1:end + 1]])
    v = np.diff(y)                           # v[0]: the touch-down frame's fall
    if v.size < 2 or v[0] <= FALLING_PX:
        return None
    slow = np.flatnonzero(v[1:] < STOP_SHARE * v[0])
    fold = min(_fold(f) for f in frames[k:end + 1])
    return {"kept1": float(v[1] / v[0]), "v_in": float(v[0]),
            "sink_px": float(y[1:].max() - y[1]),
            "stop_frames": int(slow[0] + 1) if slow.size else int(v.size - 1),
            "fold": float(fold)}


def _fold(frame) -> float:
    """The hips' height over the ankle of a planted foot (the higher one), a share of that
    leg (its bones' lengths); a foot swinging through folds its own leg as it comes."""
    j = {n: np.asarray(frame.joints[n], float) for n in ("pelvis", "knee_l", "ankle_l",
                                                         "knee_r", "ankle_r")}
    out = []
    for s in (frame.planted or "lr"):
        leg = (np.linalg.norm(j[f"knee_{s}"] - j["pelvis"])
               + np.linalg.norm(j[f"ankle_{s}"] - j[f"knee_{s}"]))
        out.append((j[f"ankle_{s}"][1] - j["pelvis"][1]) / max(leg, 1e-9))
    return float(min(out))


def measure_takeoff(motions, frames, timings) -> list[dict]:
    """One row per take-off in a performed chain: from the motion's first frame to its
    take-off (the last frame with a foot planted before the first with none), the most
    the CoM and the pelvis go against the travel (the largest fall of their position along
    the travel below the farthest they had got, the start included), px."""
    com = np.array([f.com[0] for f in frames])
    pelvis = np.array([f.joints["pelvis"][0] for f in frames])
    index = np.array([-1 if f.motion_index is None else f.motion_index for f in frames])
    rows = []
    for i, m in enumerate(motions):
        if m.kind not in AIRBORNE_KINDS:
            continue
        own = np.flatnonzero(index == i)
        air = [k for k in own if not frames[k].planted]
        if not air or air[0] <= own[0]:
            continue
        start, off = int(own[0]), int(air[0]) - 1
        sign = 1.0 if m.end[0] >= m.start[0] else -1.0
        row = {"kind": m.kind, "dir": "right" if sign > 0 else "left", "frames": off - start}
        for what, x in (("com", com), ("pelvis", pelvis)):
            along = sign * x[start:off + 1]
            row[what] = {"back_px": float((np.maximum.accumulate(along) - along).max()),
                         "behind_start_px": float(max(0.0, along[0] - along.min()))}
        rows.append(row)
    return rows


AIRBORNE_KINDS = ("jump", "jump-stomp", "hop", "leap", "skip", "cartwheel", "front-flip",
                  "back-flip")


def corpus_rows(splits, hand: bool, takeoff: bool = False) -> tuple[list[dict], list[str]]:
    from bench.synthesis_check import _CHARACTERS, session_files
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.io.session import load_session
    from doodles.motion.simulate import perform
    from doodles.pipeline import analyze
    from doodles.services.scene import scene_for
    rows, errors = [], []
    for path in session_files(splits):
        try:
            session = load_session(path)
            if session.mode == "3d":
                continue
            if session.character not in _CHARACTERS:
                _CHARACTERS[session.character] = character_from_dict(
                    load_character(session.character), f"characters/{session.character}.yaml")
            scene = scene_for(session.level, session.character)
            character = _CHARACTERS[session.character]
            motions = analyze(session.strokes, scene).motions
            if not motions:
                continue
            frames, timings = perform(motions, character, scene, 60.0, recover=True)
            for row in (measure_takeoff if takeoff else measure)(motions, frames, timings):
                row["where"] = path.name
                rows.append(row)
        except Exception as exc:              # a crash is a failure to report, not to hide
            errors.append(f"{path.name}: {type(exc).__name__}: {exc}")
    if hand:
        rows += hand_rows(takeoff)
    return rows, errors


def hand_rows(takeoff: bool = False) -> list[dict]:
    """The HAND moves, each alone as a stroke of its own, both ways."""
    from doodles.io.character import default_character
    from doodles.motion.simulate import perform
    from doodles.motion.types import Motion
    from doodles.world.scene import flat_scene
    ground = 620.0
    scene, character = flat_scene(ground_y=ground), default_character()
    rows = []
    for kind, x0, x1, h, secs, loops in HAND:
        for a, b in ((x0, x1), (x1, x0)):
            m = Motion(kind, loops, 0.0, secs, (a, ground), (b, ground),
                       ((a + b) / 2, ground - h), "right" if b >= a else "left")
            frames, timings = perform([m], character, scene, 60.0, recover=True)
            for row in (measure_takeoff if takeoff else measure)([m], frames, timings):
                row["where"] = f"hand {kind} {a}->{b}"
                rows.append(row)
    return rows


def _grouped(rows: list[dict]) -> list[tuple[str, list[dict]]]:
    """The rows by "kind dir", and all of them as "all"."""
    groups: dict = defaultdict(list)
    for r in rows:
        groups[f"{r['kind']} {r['dir']}"].append(r)
        groups["all"].append(r)
    return sorted(groups.items())


def _backs(rs: list[dict], what: str, bound: float) -> dict:
    """How far `what` (com, pelvis) went back: the most, the median, how many past bound,
    and where the most was."""
    back = [r[what]["back_px"] for r in rs]
    return {"back_px_max": max(back), "back_px_median": float(np.median(back)),
            "going_back": sum(b > bound for b in back),
            "worst": max(rs, key=lambda r: r[what]["back_px"])["where"]}


def summary(rows: list[dict]) -> dict:
    """(kind dir) -> figures, and 'all'."""
    out = {}
    for key, rs in _grouped(rows):
        fig: dict = {"n": len(rs)}
        for what in ("com", "pelvis"):
            fig[what] = {
                **_backs(rs, what, BACK_PX),
                "back_frame_max": max(r[what]["back_frame"] for r in rs),
                "kept1": _median([r[what]["kept1"] for r in rs]),
                "kept2": _median([r[what]["kept2"] for r in rs]),
                "drop_px": float(np.median([r[what]["drop_px"] for r in rs]))}
        vs = [r["vert"] for r in rs if r.get("vert")]
        if vs:
            worst = min(range(len(vs)), key=lambda n: vs[n]["kept1"])
            fig["vert"] = {"n": len(vs),
                           **{f"{w}_{how}": float(f([v[w] for v in vs]))
                              for w in ("kept1", "sink_px", "stop_frames", "fold", "v_in")
                              for how, f in (("median", np.median), ("min", np.min),
                                             ("max", np.max))},
                           "worst": [r for r in rs if r.get("vert")][worst]["where"]}
        out[key] = fig
    return out


def summary_takeoff(rows: list[dict]) -> dict:
    """(kind dir) -> take-off figures, and 'all'."""
    return {key: {"n": len(rs), **{what: _backs(rs, what, TAKEOFF_BACK_PX)
                                   for what in ("com", "pelvis")}}
            for key, rs in _grouped(rows)}


def print_takeoff(title: str, fig: dict) -> None:
    print(title)
    print(f"  {'motion dir':18s} {'n':>4s} | {'CoM back px: max':>16s} {'median':>7s} "
          f"{'>5px':>5s} | {'pelvis back px: max':>19s} {'median':>7s} {'>5px':>5s} | worst CoM")
    for key, f in fig.items():
        c, p = f["com"], f["pelvis"]
        print(f"  {key:18s} {f['n']:4d} | {c['back_px_max']:16.1f} {c['back_px_median']:7.1f} "
              f"{c['going_back']:5d} | {p['back_px_max']:19.1f} {p['back_px_median']:7.1f} "
              f"{p['going_back']:5d} | {c['worst']}")


def _median(xs) -> float | None:
    xs = [x for x in xs if x is not None]
    return float(np.median(xs)) if xs else None


def _fmt(x) -> str:
    return "   -" if x is None else f"{x:4.2f}"


def print_table(title: str, fig: dict) -> None:
    print(title)
    print(f"  {'motion dir':18s} {'n':>4s} | {'CoM: back/frame':>15s} {'back px':>8s} "
          f"{'(median)':>8s} {'>1px':>5s} {'kept 1, 2':>10s} {'drop px':>7s} | "
          f"{'pelvis: back/fr':>15s} {'back px':>8s} {'>1px':>5s} {'kept 1, 2':>10s}")
    for key, f in fig.items():
        c, p = f["com"], f["pelvis"]
        print(f"  {key:18s} {f['n']:4d} | {c['back_frame_max']:15.2f} {c['back_px_max']:8.1f} "
              f"{c['back_px_median']:8.1f} {c['going_back']:5d} "
              f"{_fmt(c['kept1'])}, {_fmt(c['kept2'])} {c['drop_px']:7.1f} | "
              f"{p['back_frame_max']:15.2f} {p['back_px_max']:8.1f} {p['going_back']:5d} "
              f"{_fmt(p['kept1'])}, {_fmt(p['kept2'])}")


def print_vertical(title: str, fig: dict) -> None:
    print(title)
    print(f"  {'motion dir':18s} {'n':>4s} | {'fall px/fr: med':>15s} {'max':>5s} | "
          f"{'v kept1: med':>12s} {'min':>5s} | {'sink px: med':>12s} {'min':>5s} "
          f"{'max':>5s} | {'stop fr: med':>12s} {'min':>4s} | {'fold: min':>9s} | worst kept1")
    for key, f in fig.items():
        v = f.get("vert")
        if not v:
            continue
        print(f"  {key:18s} {v['n']:4d} | {v['v_in_median']:15.1f} {v['v_in_max']:5.1f} | "
              f"{v['kept1_median']:12.2f} {v['kept1_min']:5.2f} | {v['sink_px_median']:12.1f} "
              f"{v['sink_px_min']:5.1f} {v['sink_px_max']:5.1f} | {v['stop_frames_median']:12.1f}"
              f" {v['stop_frames_min']:4.0f} | {v['fold_min']:9.2f} | {v['worst']}")


def before(rev: str, args) -> dict:
    """The same check on revision `rev`'s synthesis (its doodles/ and bench/), same data."""
    from bench.revision import figures_at  # (here: a revision may not have it)
    return figures_at(rev, Path(__file__).resolve(),
                      ["--split", *args.split] + (["--hand"] if args.hand else [])
                      + (["--takeoff"] if args.takeoff else []))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--split", nargs="*", default=["tuning", "stress", "heldout", "sessions"],
                        choices=["tuning", "stress", "heldout", "sessions"])
    parser.add_argument("--hand", action="store_true", help="and hand-made moves both ways")
    parser.add_argument("--before", metavar="REV", help="also the synthesis of git REV")
    parser.add_argument("--worst", type=int, default=0, help="list the N worst landings")
    parser.add_argument("--takeoff", action="store_true",
                        help="the take-offs instead: how far the wind-up goes against the travel")
    parser.add_argument("--vertical", action="store_true",
                        help="the landings' vertical figures (the fall's give) instead")
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--root", help=argparse.SUPPRESS)
    args = parser.parse_args()
    rows, errors = corpus_rows(args.split, args.hand, args.takeoff)
    summarise, table = (summary_takeoff, print_takeoff) if args.takeoff else (summary, print_table)
    if args.vertical and not args.takeoff:
        table = print_vertical
    if args.json:
        print(json.dumps({"summary": summarise(rows), "errors": errors}))
        return
    if args.before:
        old = before(args.before, args)
        table(f"before ({args.before}):", old["summary"])
        for line in old["errors"]:
            print("  CRASH", line)
    table("now:", summarise(rows))
    for line in errors:
        print("  CRASH", line)
    for r in sorted(rows, key=lambda r: -r["com"]["back_px"])[:args.worst]:
        com, pelvis = r["com"], r["pelvis"]
        if args.takeoff:
            print(f"  {r['where']} {r['kind']} {r['dir']}: CoM back {com['back_px']:.1f} px, "
                  f"pelvis back {pelvis['back_px']:.1f} px over {r['frames']} frames")
            continue
        print(f"  {r['where']} {r['kind']} {r['dir']}: CoM back {com['back_px']:.1f} px "
              f"(worst frame {com['back_frame']:.2f}), pelvis back {pelvis['back_px']:.1f}"
              f" px, v in {com['v_in']:.2f} px/frame")


if __name__ == "__main__":
    main()
