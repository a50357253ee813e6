"""Contact sheets for looking at the motions: one PNG per motion and direction.

    python bench/contact_sheet.py [--out DIR] [--frames N] [--split tuning] [--only KIND ...]
                                  [--landing | --takeoff]

For every motion the controllers know, the first corpus session (tests/corpus/<split>/)
named after it, drawn each way (NNN_<kind>_right_0.json, NNN_<kind>_left_0.json; a flip
is its up-loop-1 / down-loop-1 session, the leap step-leap), is analysed and performed as
the app would, the recovery to standing after each stroke included; its key frames (N,
evenly spaced over the performance, plus the end of every motion) are put side by side,
each cropped around the character, with the doodle behind it. A motion with no corpus
session (skip, cartwheel) is drawn from its cheat-sheet card (the controller file's
sample:, mirrored for leftwards). Under each frame: its time, motion and state, and the
x of the centre of mass and of the hips. --landing: the N frames are spread from just
before the first touch-down of a flight to the end of the recovery after it (does the
landing go on, slow down and stop, or spring back?); --takeoff: from the start of the
first airborne motion to its first frame in the air (does the wind-up lurch against the
travel?). The sheets are for people to look
at; the figures are bench/synthesis_check.py's and bench/landing_check.py's.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import pygame  # noqa: E402

from doodles.character.model import character_from_dict  # noqa: E402
from doodles.io.atomic import atomic_writer  # noqa: E402
from doodles.io.character import load_character  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.motion.simulate import perform  # noqa: E402
from doodles.pipeline import analyze  # noqa: E402
from doodles.render.gif import paste_cell  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402

CORPUS = ROOT / "tests" / "corpus"
SESSION_OF = {("front-flip", "right"): "down-loop-1", ("front-flip", "left"): "up-loop-1",
              ("back-flip", "right"): "up-loop-1", ("back-flip", "left"): "down-loop-1",
              ("leap", "right"): "step-leap", ("leap", "left"): "step-leap"}
CELL = (240, 380)


def session_for(kind: str, direction: str, split: str) -> Path | None:
    """The first corpus session of this motion drawn this way (None: there is none)."""
    name = SESSION_OF.get((kind, direction), kind)
    hits = sorted((CORPUS / split).glob(f"*_{name}_{direction}_0.json"))
    return hits[0] if hits else None


def key_frames(frames, timings, count: int) -> list:
    """count evenly spaced frames, the end of each motion, and the last frame."""
    picks = {round(i * (len(frames) - 1) / max(count - 1, 1)) for i in range(count)}
    for timing in timings:
        picks.add(min(range(len(frames)), key=lambda k: abs(frames[k].t - timing.t_end)))
    return [frames[k] for k in sorted(picks)]


def landing_frames(frames, count: int) -> list:
    """count frames from the last one in the air before the first touch-down of a flight
    to the end of the recovery after it (all frames evenly, if nothing lands)."""
    from bench.landing_check import touchdown_states
    into = touchdown_states()
    down = next((k for k, f in enumerate(frames)
                 if f.motion in into and (f.state or "").startswith(into[f.motion])), None)
    if down is None:
        return key_frames(frames, [], count)
    first, last = max(down - 1, 0), down
    while last + 1 < len(frames) and (frames[last + 1].motion_index == frames[down].motion_index
                                      or frames[last + 1].motion_index is None):
        last += 1
    picks = {first + round(i * (last - first) / max(count - 1, 1)) for i in range(count)}
    return [frames[k] for k in sorted(picks)]


def takeoff_frames(frames, count: int) -> list:
    """count frames from the first frame of the first airborne motion to its first frame
    with no foot planted (all frames evenly, if nothing takes off)."""
    from bench.landing_check import AIRBORNE_KINDS
    first = next((k for k, f in enumerate(frames) if f.motion in AIRBORNE_KINDS), None)
    if first is None:
        return key_frames(frames, [], count)
    own = frames[first].motion_index
    last = next((k for k in range(first, len(frames))
                 if frames[k].motion_index == own and not frames[k].planted), first)
    picks = {first + round(i * (last - first) / max(count - 1, 1)) for i in range(count)}
    return [frames[k] for k in sorted(picks)]


def from_session(path: Path):
    """(strokes, scene, character, motions) of a corpus session, analysed."""
    session = load_session(path)
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character),
                                    f"characters/{session.character}.yaml")
    return session.strokes, scene, character, analyze(session.strokes, scene).motions


def from_card(kind: str, direction: str):
    """(strokes, scene, character, motions) of a motion's cheat-sheet card."""
    from doodles.app import samples
    from doodles.motion.synth.registry import default_registry
    registry = default_registry()
    spec = registry.controllers[kind].sample
    sample = samples.sample_of(kind, spec, registry)
    parts = sample.parts
    if direction == "left":
        xs = [x for _, p in parts for x in p[:, 0]]
        mid = 0.5 * (min(xs) + max(xs))
        parts = tuple((g, p * [-1, 1, 1] + [2 * mid, 0, 0]) for g, p in parts)
    flips = kind in registry.tagged("flip")
    motions = [samples.motion_of(m.motion, parts, m.first, m.last,
                                 sum(p.gesture in samples.LOOPED
                                     for p in spec.parts[m.first:m.last + 1]) if flips else 0)
               for m in spec.moves]
    character = character_from_dict(load_character("default"), "characters/default.yaml")
    strokes = [[tuple(q) for p in parts for q in p[1]]]
    return strokes, samples.SCENE, character, motions


def sheet(source, out: Path, count: int, landing: bool = False, takeoff: bool = False) -> Path:
    strokes, scene, character, motions = source
    frames, timings = perform(motions, character, scene, recover=True)
    picks = (landing_frames(frames, count) if landing else takeoff_frames(frames, count)
             if takeoff else key_frames(frames, timings, count))
    w, h = CELL
    font = pygame.font.Font(None, 18)
    board = pygame.Surface((w * len(picks), h + 50))
    board.fill((255, 255, 255))
    full = pygame.Surface((scene.width, scene.height))
    for i, frame in enumerate(picks):
        paste_cell(board, full, i, CELL, frame, character, scene, strokes)
        label = f"{frame.t:.2f}s {frame.motion or 'rest'}"
        board.blit(font.render(label, True, (0, 0, 0)), (i * w + 4, h + 2))
        board.blit(font.render(frame.state or "", True, (60, 60, 60)), (i * w + 4, h + 18))
        where = f"CoM x {frame.com[0]:.0f}  hips x {frame.joints['pelvis'][0]:.0f}"
        board.blit(font.render(where, True, (60, 60, 60)), (i * w + 4, h + 34))
    with atomic_writer(out, binary=True) as stream:
        pygame.image.save(board, stream, "sheet.png")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="/tmp/contact_sheets")
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--split", default="tuning")
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--landing", action="store_true",
                    help="frames from the first touch-down to standing")
    ap.add_argument("--takeoff", action="store_true",
                    help="frames from the first airborne motion's start to its take-off")
    args = ap.parse_args(argv)
    pygame.font.init()
    from doodles.motion.synth.registry import default_registry
    kinds = [s.motion for s in default_registry().specs]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for kind in kinds:
        if args.only and kind not in args.only:
            continue
        for direction in ("right", "left"):
            path = session_for(kind, direction, args.split)
            source = from_session(path) if path is not None else from_card(kind, direction)
            made = sheet(source, out / f"{kind}_{direction}.png", args.frames, args.landing,
                         args.takeoff)
            print(f"{kind} {direction}: {path.name if path else 'card'} -> {made}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
