"""How long after the pen finishes a doodle its motion reaches the character (issue 14).

    python bench/latency.py [--analyser rules|parse] [--sets tuning,heldout,...]
                            [--no-likely] [--play N] [--per-point]

Each doodle of the sets is read live, point by point, as the app reads it
(doodles.pipeline.commit_times). For each motion, the delay is the pen time at which the
right motion was handed to the character minus the pen time at which its doodle ended
(the motion's end_time: both on the session's one clock). The right motion is handed
over either as the likely move (pipeline.LIKELY_AFTER_S: the stroke read as if the pen
lifted, while the certain reading waits) that the certain reading then confirms, or at
a switch: when a likely move handed before turned out otherwise and was taken back for
the right one (by a newer likely reading, or by the certain one). --no-likely reads as
before the likely moves (the certain reading alone), for comparison.

Prints the median, 95th percentile and worst delay per set and over all, the share of
motions only handed over at pen-up, how many right motions came at a switch (and how
many likely moves were taken back in all), and "over 0.6 s" (issue 14's p95 bar): how
many were later than that, and why: the right one came at a switch, or no likely move
was offered for it in time (the doodle's end still open, or the pen up first).
It counts the doodles whose motions, handed over live, differ from the batch reading of
the whole session (pipeline.analyze): that must stay 0, and each one is named. For the
parse analyser it also prints how many doodles the live reading (committing early) reads
otherwise than the exact best parse of the whole stroke would (the price of committing
early).

--play N plays every N-th doodle's first stroke through the app's Performer at 60 fps
(read by --analyser's analyser, as are --per-point's strokes),
the pen's points fed as their time comes (as the app does): how many likely moves were
replaced before they started and how many were cut after, the largest joint move in a
frame (issue 3: at most 40 px) over the whole live playback, and whether the character
ends where the batch reading's playback ends. --per-point times StrokeReader.add (the
analyser, the motion parser and the likely reading together) on bench/analysis.py's
chain and scribble and the chain with glitches, at 1,000, 10,000 and 100,000 points: the
mean and the worst single point (at 10,000 also without the likely reading).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.recognition import CORPUS, OUTSIDE, with_analyser  # noqa: E402

DEFAULT_SETS = ("tuning", "heldout", *OUTSIDE)
BAR_S = 0.6     # issue 14: p95 at most 0.6 s
FPS = 60.0


@dataclass
class Delays:
    delay: list[float] = field(default_factory=list)      # per motion (s)
    switched: list[bool] = field(default_factory=list)    # ... the right one at a switch
    exact: list[float] = field(default_factory=list)      # ... to that exact motion (s)
    grown_px: list[float] = field(default_factory=list)   # per growth: how much further
    grown_s: list[float] = field(default_factory=list)    # ... and how much longer
    at_pen_up: int = 0
    doodles: int = 0
    withdrawn: int = 0          # likely moves taken back (switches)
    differ: int = 0             # parse analyser: live != exact
    not_batch: list[str] = field(default_factory=list)

    def __iadd__(self, other: Delays) -> Delays:
        self.delay += other.delay
        self.switched += other.switched
        self.exact += other.exact
        self.grown_px += other.grown_px
        self.grown_s += other.grown_s
        self.at_pen_up += other.at_pen_up
        self.doodles += other.doodles
        self.withdrawn += other.withdrawn
        self.differ += other.differ
        self.not_batch += other.not_batch
        return self


FOLDERS: dict[str, Path] = {}     # --folder NAME=PATH: a set outside the repository


def doodle_files(split: str) -> list[Path]:
    folder = FOLDERS.get(split) or OUTSIDE.get(split, CORPUS / split)
    labels = json.loads((folder / "labels.json").read_text())
    return [folder / name for name in sorted(labels) if not labels[name].get("unlabelled")]


def delays(split: str, analyser: str | None, likely: bool = True) -> Delays:
    from doodles.pipeline import LIKELY_AFTER_S, analyze, commit_times
    from doodles.sketch.clock import session_strokes
    from doodles.sketch.model import MODEL_PATH, load_model
    from doodles.sketch.span_parse import parse_stroke
    from doodles.world.scene import flat_scene

    scene, config = flat_scene(), with_analyser(analyser)
    out = Delays()
    for path in doodle_files(split):
        strokes = json.loads(path.read_text())["strokes"]
        switches: list = []
        switched: list[bool] = []
        growths: list = []
        exact: list[float] = []
        timed = commit_times(strokes, scene, config, switches=switches, switched=switched,
                             growths=growths, exact=exact,
                             likely_after_s=LIKELY_AFTER_S if likely else None)
        pen_up = max((p[2] for p in strokes[-1]), default=0.0) if strokes else 0.0
        for motion, t in timed:
            out.delay.append(max(0.0, t - motion.end_time))
            out.at_pen_up += t >= pen_up
        out.switched += switched
        out.exact += [max(0.0, t - m.end_time) for (m, _), t in zip(timed, exact)]
        for g in growths:
            sign = 1.0 if g.long.direction == "right" else -1.0
            out.grown_px.append(sign * (g.long.end[0] - g.short.end[0]))
            out.grown_s.append(g.long.end_time - g.short.end_time)
        out.withdrawn += len(switches)
        out.doodles += 1
        if [m for m, _ in timed] != list(analyze(strokes, scene, config).motions):
            out.not_batch.append(path.name)
        if config.sketch.analyser == "parse":
            model = load_model(MODEL_PATH)
            for stroke in session_strokes(strokes, config.sketch):
                live = parse_stroke(stroke, config.sketch, model, config.sketch.parse_commit_margin)
                exact = parse_stroke(stroke, config.sketch, model, None)
                if [(g.kind, g.direction, g.loops) for g in live] != \
                        [(g.kind, g.direction, g.loops) for g in exact]:
                    out.differ += 1
                    break
    return out


def line(name: str, d: Delays, extra: str = "") -> str:
    if not d.delay:
        return f"{name:12s} no motions"
    v = np.asarray(d.delay)
    switched = np.asarray(d.switched, dtype=bool)
    late = v > BAR_S
    grown = ""
    if d.grown_px:
        e = np.asarray(d.exact)
        grown = (f"\n{'':12s} grown (the same line drawn further, handed on; its time is "
                 f"its first version's): {len(d.grown_px)}, by median "
                 f"{np.median(d.grown_px):.1f} px / {np.median(d.grown_s):.2f} s, most "
                 f"{max(d.grown_px):.1f} px / {max(d.grown_s):.2f} s, least "
                 f"{min(d.grown_px):+.1f} px; to the exact motion: median {np.median(e):.3f} s"
                 f"  p95 {np.percentile(e, 95):.3f} s  worst {e.max():.3f} s")
    return (f"{name:12s} {len(v):5d} motions  median {np.median(v):.3f} s  "
            f"p95 {np.percentile(v, 95):.3f} s  worst {v.max():.3f} s  "
            f"at pen-up {100 * d.at_pen_up / len(v):4.1f} %{extra}\n"
            f"{'':12s} right one at a switch: {int(switched.sum())} "
            f"({100 * switched.mean():.1f} %; likely moves taken back: {d.withdrawn}); "
            f"over {BAR_S} s: {int(late.sum())} ({int((late & switched).sum())} at a switch, "
            f"{int((late & ~switched).sum())} with no likely move in time)" + grown)


def play(split: str, every: int, analyser: str | None = None) -> dict:
    """Every `every`-th doodle's first stroke played live through the app's Performer,
    read by `analyser` (None: as config.yaml says)."""
    from doodles.app.live import Drawing
    from doodles.app.performer import Performer
    from doodles.io.character import read_character
    from doodles.pipeline import analyze
    from doodles.sketch.clock import session_strokes
    from doodles.world.scene import flat_scene

    scene, config = flat_scene(), with_analyser(analyser)
    character = read_character("default")
    out = {"doodles": 0, "replaced": 0, "cut": 0, "worst_px": 0.0, "worst_at": "",
           "ends_apart": 0, "apart": []}
    for path in doodle_files(split)[::every]:
        strokes = json.loads(path.read_text())["strokes"]
        stroke = session_strokes(strokes, config.sketch)[0]
        motions = list(analyze([stroke], scene, config).motions)
        if len(stroke) < 2 or not motions:
            continue
        # standing where the first move starts: no placement pop (Flat.begin) at the start
        x = motions[0].start[0]
        drawing, performer = Drawing(scene, config), Performer(character, scene, config.app)
        performer.rest_at(x, fresh=True)
        frames = live_frames(stroke, drawing, performer)
        assert list(drawing.strokes[-1].motions) == motions
        batch = Performer(character, scene, config.app)
        batch.rest_at(x, fresh=True)
        batch.add(motions)
        last = batch.joints
        while batch.busy:
            batch.update(1.0 / FPS)
            last = batch.joints
        out["doodles"] += 1
        for kind in ("replaced", "cut"):
            out[kind] += performer.switches[kind]
        step = np.sqrt(((frames[1:] - frames[:-1]) ** 2).sum(axis=2)).max(axis=1)
        if len(step) and step.max() > out["worst_px"]:
            out["worst_px"], out["worst_at"] = float(step.max()), path.name
        apart = float(np.abs(frames[-1] - last).max())
        if apart > 1e-6:
            out["ends_apart"] += 1
            out["apart"].append(f"{path.name} ({apart:.1f} px)")
    return out


def live_frames(stroke, drawing, performer) -> np.ndarray:
    """The character's joints every 1/FPS s, the stroke's points fed as their time comes
    (pen-up after the last), until the character has done everything."""
    dt = 1.0 / FPS
    x, y, t = stroke[0]
    performer.add(drawing.begin(x, y, t).motions)
    clock, k, frames = t, 1, []
    while drawing.live is not None or performer.busy:
        clock += dt
        fed = False
        while k < len(stroke) and stroke[k][2] <= clock:
            x, y, t = stroke[k]
            performer.add(drawing.add(x, y, t).motions)
            k += 1
            fed = True
        if not fed and k < len(stroke) and drawing.live is not None:
            performer.add(drawing.wait(clock).motions)     # a frame with no point (the app)
        if k >= len(stroke) and drawing.live is not None:
            performer.add(drawing.end().motions)
        performer.update(dt)
        frames.append(performer.joints.copy())
    return np.asarray(frames)


def glitches(n: int, seed: int = 21) -> list[list[float]]:
    """bench/analysis.py's chain of corpus doodles with a touchscreen's stray reports: one
    point in 40 (at random) thrown 500-5000 px away for that one report."""
    from bench.analysis import corpus_doodles, stroke_of
    out = [list(p) for p in stroke_of(n, corpus_doodles())]
    rng = np.random.default_rng(seed)
    for k in rng.choice(np.arange(1, n - 1), size=n // 40, replace=False):
        x, y, t = out[k]
        far, angle = rng.uniform(500, 5000), rng.uniform(0, 2 * np.pi)
        out[k] = [x + far * np.cos(angle), y + far * np.sin(angle), t]
    return out


def per_point(sizes: tuple[int, ...] = (1_000, 10_000, 100_000),
              analyser: str | None = None) -> None:
    """StrokeReader.add per point (CPU) on bench/analysis.py's chain and scribble and on
    the chain with glitches, at each size: the mean and the worst single point (best of
    two runs per point, as bench/analysis.py times them; one run at 100,000 points),
    with the likely reading (and at 10,000 points without it, for comparison); read by
    `analyser` (None: as config.yaml says)."""
    from bench.analysis import corpus_doodles, scribble, stroke_of
    from doodles.motion.parse import ParseState
    from doodles.pipeline import LIKELY_AFTER_S, StrokeReader
    from doodles.world.scene import flat_scene

    config, scene = with_analyser(analyser), flat_scene()
    source = corpus_doodles()
    kinds = {"chain": lambda n: stroke_of(n, source), "scribble": scribble,
             "glitches": glitches}
    for n in sizes:
        for kind, make in kinds.items():
            points = make(n)
            for likely in ((None, LIKELY_AFTER_S) if n == 10_000 else (LIKELY_AFTER_S,)):
                each = np.full(len(points), np.inf)
                total = np.inf
                for _ in range(1 if n >= 100_000 else 2):
                    reader = StrokeReader(0, ParseState(scene, config.motion,
                                                        clock=config.sketch), config, likely)
                    times = np.empty(len(points))
                    start = time.process_time()
                    for k, (x, y, t) in enumerate(points):
                        before = time.process_time()
                        reader.add(x, y, t)
                        times[k] = time.process_time() - before
                    reader.finish()
                    total = min(total, time.process_time() - start)
                    each = np.minimum(each, times)
                print(f"StrokeReader {kind:9s} {n:7,d} points likely "
                      f"{'on ' if likely else 'off'}: {total / len(points) * 1e6:6.1f} us per "
                      f"point (CPU), worst point {each.max() * 1e3:5.2f} ms", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--analyser", choices=["rules", "parse"], default=None)
    ap.add_argument("--sets", default=",".join(DEFAULT_SETS))
    ap.add_argument("--no-likely", action="store_true",
                    help="the certain reading alone (no likely moves), for comparison")
    ap.add_argument("--play", type=int, default=0, metavar="N",
                    help="also play every N-th doodle through the app's Performer")
    ap.add_argument("--folder", action="append", default=[], metavar="NAME=PATH",
                    help="also a set of doodles outside the repository (a labels.json "
                         "folder), named NAME in --sets")
    ap.add_argument("--per-point", action="store_true",
                    help="only time StrokeReader.add per point")
    args = ap.parse_args(argv)
    if args.per_point:
        per_point(analyser=args.analyser)
        return 0
    for spec in args.folder:
        label, _, folder = spec.partition("=")
        if not folder or not (Path(folder) / "labels.json").is_file():
            ap.error(f"--folder {spec!r}: expected NAME=PATH to a folder with labels.json")
        FOLDERS[label] = Path(folder)
    name = args.analyser or with_analyser(None).sketch.analyser
    print(f"analyser: {name}; likely moves {'off' if args.no_likely else 'on'}")
    every = Delays()
    for split in args.sets.split(","):
        d = delays(split, args.analyser, likely=not args.no_likely)
        extra = f"  live != exact: {d.differ} of {d.doodles} doodles" if name == "parse" else ""
        print(line(split, d, f"  live != batch: {len(d.not_batch)}" + extra), flush=True)
        for doodle in d.not_batch:
            print(f"  live != batch: {split}/{doodle}")
        every += d
    extra = f"  live != exact: {every.differ} of {every.doodles} doodles" if name == "parse" else ""
    print(line("all", every, f"  live != batch: {len(every.not_batch)}" + extra))
    if args.play:
        total: dict = {}
        for split in args.sets.split(","):
            got = play(split, args.play, args.analyser)
            print(f"{split:12s} played {got['doodles']} doodles: likely moves replaced before "
                  f"they started {got['replaced']}, cut after {got['cut']}; largest joint move "
                  f"in a frame {got['worst_px']:.1f} px ({got['worst_at']}); ending elsewhere "
                  f"than the batch playback: {got['ends_apart']}"
                  + "".join(f"\n  ends elsewhere: {split}/{a}" for a in got["apart"]), flush=True)
            for key in ("doodles", "replaced", "cut", "ends_apart"):
                total[key] = total.get(key, 0) + got[key]
            if got["worst_px"] >= total.get("worst_px", 0.0):
                total["worst_px"], total["worst_at"] = got["worst_px"], f"{split}/{got['worst_at']}"
        print(f"{'all':12s} played {total['doodles']} doodles: replaced {total['replaced']}, "
              f"cut {total['cut']}; largest joint move {total['worst_px']:.1f} px "
              f"({total['worst_at']}); ending elsewhere: {total['ends_apart']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
