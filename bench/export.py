"""Export times (issue 7: a 10-second doodle exports to GIF in under 10 seconds).

    python bench/export.py [--size 960x540] [--fps 25]

The 10-second doodle: sessions/moves.yaml (every kind of move) with its stroke cut where
the animation first lasts 10 s (a move is performed only once its doodle is complete, so
the cut comes a little after 10 s of drawing). Times the whole in-process export
(analysis, synthesis, painting, writing) for GIF, MP4 (when imageio-ffmpeg is installed)
and BVH, then `python main.py export` as a child process (with Python's start-up and
imports), and the whole 12-second moves.yaml for comparison. One JSON line per run.
"""

from __future__ import annotations

import argparse
import json
import os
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--fps", type=int, default=25)
    args = parser.parse_args()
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
