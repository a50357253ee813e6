"""Does a landing's sink flow (issue 16, the sixth outside review's F2 and F3)? After
touch-down the CoM should keep its fall and slow it down smoothly to a stop (thesis A.1
LANDING keeps the ground-contact velocity and absorbs it): not lose it in a frame, not
slow and speed up again, not drop onto a floor in one frame, not stop dead from speed.

    python bench/landing_flow.py [--split tuning] [--kinds leap hop ...] [--before REV]
                                 [--worst N]

Every corpus session of the splits (tests/corpus/<split>/*.json) is analysed and performed
as the app does (recovery to standing after each stroke, 60 fps). Per landing (a motion
with a flight, from its touch-down frame: the last one before its landing state), the
CoM's fall v (px per 60 fps frame, y down; v[0] the touch-down frame's), the definitions
of the review's corpus2.py:

- kept1:  v[1] / v[0], the fall kept in the first ground frame (1 keeps it, 0 stops dead)
- reacc:  the largest frame-to-frame increase of the fall during the sink (the sink: from
          touch-down until the fall first is <= SINK_END_PX a frame, on into the next
          move if it runs on); > REACC_PX counts as a stutter (slowed, sped up again)
- slump:  the largest one-frame drop v[j] (j >= 2) after the fall had slowed below half of
          it (min v[1:j] < v[j] / 2), within the landing's motion and its recovery;
          >= SLUMP_PX counts
- ends:   the fall in the sink's last frame, before it stops; >= ENDS_PX counts as ending
          still falling (stopped dead on a floor, or at the seam with the next move)

per kind and direction: how many, kept1 median and worst, how many stutter / slump / end
falling, the worst of each and where. --before REV runs the same on revision REV's
synthesis (its doodles/ exported with `git archive`) on the same data in the same run.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if "--root" in sys.argv:                       # a revision's doodles/ package (--before)
    sys.path.insert(0, sys.argv[sys.argv.index("--root") + 1])
elif str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")   # (--json: stdout is the figures)

import numpy as np  # noqa: E402

FALLING_PX = 2.0     # a touch-down falling slower than this a frame is not measured
SINK_END_PX = 0.5    # the sink ends at the first frame falling no more than this
REACC_PX = 2.0       # the fall growing by more than this a frame during the sink: a stutter
SLUMP_PX = 6.0       # a one-frame drop of this after the give had slowed: a slump
ENDS_PX = 5.0        # the sink's last frame falling this fast: it stopped dead
WINDOW = 90          # frames after touch-down looked at, at most


def flow(y: list[float], own: int) -> dict | None:
    """The figures of one landing from the CoM's heights y[0] (the frame before the
    touch-down frame) on, y[own] the last of its motion (and recovery); None if it
    touched down falling slower than FALLING_PX. The sink may run on into the next move
    (a hop into a hop): stopping dead at the seam is stopping dead; a slump is looked
    for only within the landing's own motion (the next one's landing is its own)."""
    v = np.diff(np.asarray(y, float))
    if v.size < 4 or v[0] <= FALLING_PX:
        return None
    stop = next((j for j in range(1, v.size) if v[j] <= SINK_END_PX), v.size)
    reacc = max([float(v[j] - v[j - 1]) for j in range(2, min(stop + 1, v.size))] or [0.0])
    slump = 0.0
    for j in range(2, min(own, v.size)):
        if v[j] > slump and float(v[1:j].min()) < 0.5 * v[j]:
            slump = float(v[j])
    return {"v_in": float(v[0]), "kept1": float(v[1] / v[0]), "reacc": reacc,
            "slump": slump, "ends": float(v[stop - 1]),
            "frames": [round(float(x), 1) for x in v[:stop + 2]]}


def measure(motions, frames) -> list[dict]:
    from bench.landing_check import touchdown_states
    into = touchdown_states()
    index = [f.motion_index for f in frames]
    rows = []
    for i, m in enumerate(motions):
        name = into.get(m.kind)
        own = [k for k, x in enumerate(index) if x == i]
        if name is None or not own:
            continue
        d = next((k for k in own if (frames[k].state or "").startswith(name)), None)
        if d is None or d < 2:
            continue
        end = own[-1]
        while end + 1 < len(frames) and index[end + 1] is None:   # ... and its recovery
            end += 1
        last = min(len(frames) - 1, d + WINDOW)
        fig = flow([frames[k].com[1] for k in range(d - 1, last + 1)], min(end, last) - d + 1)
        if fig is not None:
            fig.update(kind=m.kind, dir="right" if m.end[0] >= m.start[0] else "left",
                       t=round(frames[d - 1].t, 3))
            rows.append(fig)
    return rows


def corpus_rows(splits, kinds) -> tuple[list[dict], list[str]]:
    from bench.contact_sheet import from_session
    from bench.synthesis_check import session_files
    from doodles.motion.simulate import perform
    rows, errors = [], []
    for path in session_files(splits):
        if path.suffix != ".json":
            continue
        if kinds and not any(f"_{k}" in path.name or "chain" in path.name for k in kinds):
            continue
        try:
            _, scene, character, motions = from_session(path)
            if not motions:
                continue
            frames, _ = perform(motions, character, scene, 60.0, recover=True)
            for row in measure(motions, frames):
                if not kinds or row["kind"] in kinds:
                    row["where"] = f"{path.parent.name} {path.stem} {row['t']:.3f}s"
                    rows.append(row)
        except Exception as exc:              # a crash is a failure to report, not to hide
            errors.append(f"{path.name}: {type(exc).__name__}: {exc}")
    return rows, errors


def _worst(rs: list[dict], what: str, lowest: bool = False) -> dict:
    r = (min if lowest else max)(rs, key=lambda r: r[what])
    return {"value": r[what], "where": r["where"]}


def summary(rows: list[dict]) -> dict:
    groups: dict = defaultdict(list)
    for r in rows:
        groups[f"{r['kind']} {r['dir']}"].append(r)
        groups["all"].append(r)
    return {key: {"n": len(rs), "kept1_median": float(np.median([r["kept1"] for r in rs])),
                  "kept1_min": _worst(rs, "kept1", lowest=True),
                  "stutter": sum(r["reacc"] > REACC_PX for r in rs),
                  "reacc_max": _worst(rs, "reacc"),
                  "slumps": sum(r["slump"] >= SLUMP_PX for r in rs),
                  "slump_max": _worst(rs, "slump"),
                  "ends_falling": sum(r["ends"] >= ENDS_PX for r in rs),
                  "ends_max": _worst(rs, "ends")}
            for key, rs in sorted(groups.items())}


def print_table(title: str, fig: dict) -> None:
    print(title)
    print(f"  {'motion dir':16s} {'n':>4s} | {'kept1 med':>9s} {'min':>5s} | "
          f"{'reacc>2':>7s} {'max':>5s} | {'slump>=6':>8s} {'max':>5s} | "
          f"{'ends>=5':>7s} {'max':>5s} | worst reacc / slump / ends")
    for key, f in fig.items():
        worst = " / ".join(f[w]["where"] for w in ("reacc_max", "slump_max", "ends_max"))
        print(f"  {key:16s} {f['n']:4d} | {f['kept1_median']:9.2f} "
              f"{f['kept1_min']['value']:5.2f} | {f['stutter']:7d} "
              f"{f['reacc_max']['value']:5.1f} | {f['slumps']:8d} {f['slump_max']['value']:5.1f}"
              f" | {f['ends_falling']:7d} {f['ends_max']['value']:5.1f} | {worst}")


def before(rev: str, args) -> dict:
    """The same figures for revision `rev`'s synthesis (its doodles/ and bench/), same data."""
    from bench.revision import figures_at  # (here: a revision may not have it)
    return figures_at(rev, Path(__file__).resolve(),
                      ["--split", *args.split] + (["--kinds", *args.kinds] if args.kinds else []))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--split", nargs="*", default=["tuning"],
                        choices=["tuning", "stress", "heldout"])
    parser.add_argument("--kinds", nargs="*", default=[], help="only these motion kinds")
    parser.add_argument("--before", metavar="REV", help="also the synthesis of git REV")
    parser.add_argument("--worst", type=int, default=0, help="list the N worst by each figure")
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--root", help=argparse.SUPPRESS)
    args = parser.parse_args()
    rows, errors = corpus_rows(args.split, args.kinds)
    if args.json:
        print(json.dumps({"summary": summary(rows), "rows": rows, "errors": errors}))
        return
    if args.before:
        old = before(args.before, args)
        print_table(f"before ({args.before}):", old["summary"])
        for line in old["errors"]:
            print("  CRASH", line)
    print_table("now:", summary(rows))
    for line in errors:
        print("  CRASH", line)
    for what in ("reacc", "slump", "ends"):
        for r in sorted(rows, key=lambda r: -r[what])[:args.worst]:
            print(f"  {what} {r[what]:5.1f}  {r['where']} {r['kind']} {r['dir']}: "
                  f"kept1 {r['kept1']:.2f}, fall {r['frames']}")


if __name__ == "__main__":
    main()
