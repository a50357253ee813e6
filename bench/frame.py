"""Frame times of the app loop for a busy scene at 1280x720 (issue 4: p99 under 8 ms).

    python bench/frame.py [--repeat 2] [--cli] [--3d] [--runs N] [--cpu]
    python bench/frame.py --idle 30 [--display]

The busy scene: every bundled session's strokes drawn one after another into one stage
(hundreds of doodles of ink), motion trail and parabolae on, the character performing all
the while. The same loop as `python main.py play FILE --headless --uncapped`, with no
window and a virtual clock; --cli runs exactly that command on the busy session instead.
--3d plays the same strokes as a `mode: 3d` session (issue 6): the 3D stage, its ground
grid, shadow and depth-sorted limbs, each stroke performed in 3D at pen-up.
Prints one JSON line: {"frames", "frame_ms_p50", "frame_ms_p99", "frame_ms_p99_9",
"frame_ms_max", "frames_over_8ms", "frames_over_16ms", ...}: the tail and the count of
long frames show hitches that a p99 would hide.

--runs N plays the scene N times in-process, a line each, and then one line of the same
figures for each frame's least time over the N runs (the replay is deterministic, so
frame k is the same work every time: what a pause of the machine itself added to one
run, a virtual machine's stolen time, say, is taken out; a hitch of our own stays).
Each line also has "drawing": the same figures over only the frames in which a stroke
is being drawn live (the pen down: its doodles read and coloured, the character starting
each move as it is certain; issue 17).

--cpu times each frame in the process's CPU time, not the wall clock: on a machine shared
with other work (the VM's other engineers, a test run) the wall clock counts the time the
process waited for a core; CPU time counts what the frame itself cost, so old and new code
can be compared in the same minutes (the app's own loop still paces by the wall clock).

--idle S (issue 17): the app on the real clock with a drawn page and nothing moving, for
S seconds: the process's CPU time over that time, as % of one core ("idle_cpu_pct"), and
how many frames it drew and how often it slept (a page with nothing to move draws no
frame at all until the event that ends the measurement). With --display it uses the display in
$DISPLAY (an X server: SDL waits for X events there) instead of SDL's dummy driver (which
polls its queue every millisecond while waiting).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
if "--display" not in sys.argv:
    os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

from doodles.io.session import Session, load_session, save_session  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402

SOURCES = ("demo", "moves", "flips", "walk", "example")


def busy_session(repeat: int, three_d: bool = False) -> Session:
    """All bundled strokes, `repeat` times over, on one session clock."""
    strokes, clock = [], 0.0
    for _ in range(repeat):
        for name in SOURCES:
            for stroke in load_session(BUNDLED_SESSIONS / f"{name}.yaml").strokes:
                if not stroke:
                    continue
                t0 = stroke[0][2]
                strokes.append(tuple((x, y, clock + t - t0) for x, y, t in stroke))
                clock = strokes[-1][-1][2] + 0.6
    return Session(strokes=tuple(strokes), mode="3d" if three_d else "2d")


def figures(ms: np.ndarray) -> dict:
    """The frame-time figures of a run (ms per frame): percentiles, max, long frames."""
    if not len(ms):
        return {}
    return {"frame_ms_p50": round(float(np.percentile(ms, 50)), 3),
            "frame_ms_p99": round(float(np.percentile(ms, 99)), 3),
            "frame_ms_p99_9": round(float(np.percentile(ms, 99.9)), 3),
            "frame_ms_max": round(float(ms.max()), 3),
            "frames_over_8ms": int((ms > 8.0).sum()),
            "frames_over_16ms": int((ms > 16.0).sum())}


def run_in_process(session: Session, times: list | None = None, cpu: bool = False) -> dict:
    """Play the session headless; its figures (and each frame's ms appended to times);
    cpu: each frame timed in CPU time (module doc)."""
    from doodles.app.app import App, AppOptions
    from doodles.config import default_config

    with tempfile.TemporaryDirectory() as folder:
        app = App(
            default_config(),
            AppOptions(headless=True, uncapped=True, sound=False, sessions_dir=Path(folder)),
        )
        app.draw_screen.options.trail = True
        app.draw_screen.options.parabolae = True
        app.play(session)
        drawing: list[bool] = []
        cpu_ms: list[float] = []
        if cpu:
            loop_frame = app.frame

            def cpu_frame() -> None:
                began = time.process_time()
                loop_frame()
                cpu_ms.append(1000.0 * (time.process_time() - began))

            app.frame = cpu_frame  # type: ignore[method-assign]

        def done() -> bool:
            drawing.append(app.draw_screen.work.drawing_now)
            return app.draw_screen.finished

        stats = app.run(until=done)
        work = app.draw_screen.work
        ms = np.asarray(cpu_ms) if cpu else stats.ms().copy()
        pen_down = np.asarray(drawing, dtype=bool)
        result = {
            "mode": session.mode,
            "frames": int(len(ms)),
            **figures(ms),
            "drawing": {"frames": int(pen_down.sum()), **figures(ms[pen_down])},
            "strokes": len(work.drawing.strokes),
            "gestures": sum(len(s.plan.mapped.gesture_ends) if session.mode == "3d"
                            else len(s.gestures) for s in work.drawing.strokes),
            "motions": len(work.drawing.motions()),
            "size": list(app.size),
            "clock": "cpu" if cpu else "wall",
        }
        app.close()
    if times is not None:
        times.append(ms)
        masks.append(pen_down)
    return result


masks: list[np.ndarray] = []   # each in-process run's pen-down frames


def run_idle(seconds: float) -> dict:
    """A drawn page, nothing moving, the real clock: CPU time over `seconds`."""
    from doodles.app.app import App, AppOptions
    from doodles.config import default_config

    with tempfile.TemporaryDirectory() as folder:
        app = App(default_config(), AppOptions(headless="--display" not in sys.argv,
                                               sound=False, sessions_dir=Path(folder)))
        app.draw_screen.restore(load_session(BUNDLED_SESSIONS / "demo.yaml"))
        app.run(until=lambda: app.draw_screen.wake_in(app.now) != 0.0, max_frames=600)
        frames, rests = app.stats.count, app.rests
        import threading

        import pygame

        from doodles.app.app import WAKE
        wall0, cpu0 = time.perf_counter(), time.process_time()
        bell = threading.Timer(seconds, lambda: pygame.event.post(pygame.event.Event(WAKE)))
        bell.start()                        # the quiet loop draws nothing until an event
        app.run(until=lambda: time.perf_counter() - wall0 >= seconds)
        bell.join()
        wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
        result = {"idle_s": round(wall, 2), "idle_cpu_pct": round(100.0 * cpu / wall, 2),
                  "frames": app.stats.count - frames, "rests": app.rests - rests,
                  "driver": __import__("pygame").display.get_driver()}
        app.close()
    return result


def run_cli(session: Session) -> dict:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "busy.yaml"
        save_session(session, path)
        done = subprocess.run(
            [sys.executable, str(ROOT / "main.py"), "play", str(path), "--headless", "--uncapped"],
            capture_output=True,
            text=True,
        )
        return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=2, help="bundled strokes this many times")
    parser.add_argument("--cli", action="store_true", help="run main.py play --headless --uncapped")
    parser.add_argument("--3d", dest="three_d", action="store_true",
                        help="the same strokes as a mode: 3d session")
    parser.add_argument("--runs", type=int, default=1,
                        help="play it this many times; then each frame's least time too")
    parser.add_argument("--cpu", action="store_true",
                        help="time each frame in CPU time (a shared machine), not wall")
    parser.add_argument("--idle", type=float, default=0.0,
                        help="seconds of a quiet app on the real clock: its CPU use")
    parser.add_argument("--display", action="store_true",
                        help="--idle in the window of $DISPLAY, not SDL's dummy driver")
    args = parser.parse_args()
    if args.idle:
        for _ in range(max(1, args.runs)):
            print(json.dumps(run_idle(args.idle)), flush=True)
        return
    session = busy_session(args.repeat, args.three_d)
    points = sum(len(s) for s in session.strokes)
    times: list[np.ndarray] = []
    for _ in range(max(1, args.runs)):
        result = run_cli(session) if args.cli else run_in_process(session, times, args.cpu)
        print(json.dumps({**result, "points": points}), flush=True)
    if len(times) > 1 and len({len(t) for t in times}) == 1:
        least = np.min(np.stack(times), axis=0)
        pen_down = np.all(np.stack(masks), axis=0)
        print(json.dumps({"mode": session.mode, "frames": int(len(least)),
                          "least_of_runs": len(times), **figures(least),
                          "drawing": {"frames": int(pen_down.sum()),
                                      **figures(least[pen_down])}}), flush=True)


if __name__ == "__main__":
    main()
