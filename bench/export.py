"""Export times (issue 7: a 10-second doodle exports to GIF in under 10 seconds).

    python bench/export.py [--size 960x540] [--fps 25]
    python bench/export.py --memory [--minutes 1] [--size 960x540]

The 10-second doodle: sessions/moves.yaml (every kind of move) with its stroke cut where
the animation first lasts 10 s (a move is performed only once its doodle is complete, so
the cut comes a little after 10 s of drawing). Times the whole in-process export
(analysis, synthesis, painting, writing) for GIF, MP4 (when imageio-ffmpeg is installed)
and BVH, then `python main.py export` as a child process (with Python's start-up and
imports), and the whole 12-second moves.yaml for comparison. One JSON line per run.

--memory (issue 13): the peak resident memory of a GIF export of a long doodle (moves.yaml's
strokes drawn over and over, each round 20 s later, until the animation lasts --minutes),
each in a fresh process so that the peak is that export's alone. The frames are streamed
to the file, so the peak does not grow with the length or the size (before the streaming
writer: 1559 MB for the 60 s doodle at 960x540, 55 MB after).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

from doodles.io.session import Session, load_session, save_session  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402
from doodles.render.export import export_session, session_frames  # noqa: E402

ANIMATION_S = 10.0
CUT_STEP_S = 0.25


def cut(session: Session, drawing_s: float) -> Session:
    strokes = tuple(tuple(p for p in stroke if p[2] <= drawing_s) for stroke in session.strokes)
    return replace(session, strokes=tuple(s for s in strokes if s))


def ten_second_doodle(fps: int) -> Session:
    """moves.yaml cut at the first drawing time whose animation lasts ANIMATION_S."""
    session = load_session(BUNDLED_SESSIONS / "moves.yaml")
    drawing_s = ANIMATION_S
    while True:
        doodle = cut(session, drawing_s)
        if len(session_frames(doodle, fps)[0]) > ANIMATION_S * fps:
            return doodle
        drawing_s += CUT_STEP_S


def timed(session: Session, out: Path, fps: int, size: tuple[int, int]) -> dict:
    start = time.perf_counter()
    result = export_session(session, out, fps, size)
    seconds = time.perf_counter() - start
    return {"format": result.format, "frames": result.frames, "fps": fps,
            "animation_s": round(result.frames / fps, 2), "export_s": round(seconds, 3),
            "bytes": out.stat().st_size}


ROUND_S = 20.0          # moves.yaml is drawn in about 19 s; each round starts 20 s later


def long_doodle(animation_s: float, fps: int) -> Session:
    """moves.yaml's strokes repeated until the animation lasts at least animation_s."""
    moves = load_session(BUNDLED_SESSIONS / "moves.yaml")
    rounds = 1
    while True:
        strokes = tuple(tuple((x, y, t + k * ROUND_S) for x, y, t in stroke)
                        for k in range(rounds) for stroke in moves.strokes)
        doodle = replace(moves, strokes=strokes)
        if len(session_frames(doodle, fps)[0]) >= animation_s * fps:
            return doodle
        rounds += 1


def peak_memory(seconds: float, fps: int, size: str) -> dict:
    """Export the long doodle's GIF in a child process; its peak resident memory."""
    code = (f"import sys, time, json, resource; sys.path.insert(0, {str(ROOT)!r}); "
            "import bench.export as b; from doodles.render.export import export_session; "
            f"d = b.long_doodle({seconds}, {fps}); "
            "before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss; "
            "t = time.perf_counter(); "
            f"r = export_session(d, sys.argv[1], {fps}, {tuple(int(v) for v in size.split('x'))}); "
            "print(json.dumps({'frames': r.frames, 'export_s': round(time.perf_counter() - t, 1), "
            "'rss_before_export_mb': before // 1024}))")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "long.gif"
        done = subprocess.run([sys.executable, "-c", code, str(out)], capture_output=True,
                              text=True, check=True, cwd=ROOT)
        size_bytes = out.stat().st_size
    child = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024   # Linux: KiB
    return {"doodle": f"moves.yaml repeated, {seconds:g} s animation", "format": "gif",
            "size": size, "fps": fps, **json.loads(done.stdout), "peak_rss_mb": child,
            "bytes": size_bytes}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--fps", type=int, default=25)
    parser.add_argument("--memory", action="store_true",
                        help="peak memory of a GIF export of a long doodle")
    parser.add_argument("--minutes", type=float, default=1.0)
    args = parser.parse_args()
    if args.memory:
        print(json.dumps(peak_memory(args.minutes * 60, args.fps, args.size)), flush=True)
        return 0
    size = tuple(int(v) for v in args.size.split("x"))
    doodle = ten_second_doodle(args.fps)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        formats = ["gif", "bvh"]
        try:
            import imageio_ffmpeg  # noqa: F401
            formats.insert(1, "mp4")
        except ModuleNotFoundError:
            print(json.dumps({"mp4": "skipped: imageio-ffmpeg is not installed"}))
        for kind in formats:
            print(json.dumps({"doodle": "10 s animation (moves.yaml, cut)", **timed(
                doodle, tmp / f"ten.{kind}", args.fps, size)}), flush=True)
        session_file = tmp / "ten.yaml"
        save_session(doodle, session_file)
        start = time.perf_counter()
        subprocess.run([sys.executable, str(ROOT / "main.py"), "export", str(session_file),
                        "--out", str(tmp / "cli.gif"), "--fps", str(args.fps),
                        "--size", args.size], check=True, capture_output=True)
        print(json.dumps({"doodle": "10 s animation (moves.yaml, cut)", "format": "gif",
                          "command": "main.py export",
                          "wall_s": round(time.perf_counter() - start, 3)}), flush=True)
        full = load_session(BUNDLED_SESSIONS / "moves.yaml")
        print(json.dumps({"doodle": "moves.yaml (whole)",
                          **timed(full, tmp / "full.gif", args.fps, size)}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
