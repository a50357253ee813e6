"""Starting the app from the command line: the window, or a headless replay.

Nothing happens at import; main.py calls run_window or run_play.
"""

from __future__ import annotations

import json
import os
import sys

from doodles.config import Config
from doodles.io.session import Session

DEMO_NAMES = ("demo", "walk", "flips", "moves")
EXIT_NO_DISPLAY = 1
HEADLESS_SLACK_S = 30.0  # a headless replay stops this long after its last stroke at most
NO_DISPLAY = (
    "Motion Doodles needs a display and found none ({why}); without one, make a GIF: "
    "motion-doodles render demo --out demo.gif"
)


def demo_files() -> list:
    from doodles.places import BUNDLED_SESSIONS

    return [p for p in (BUNDLED_SESSIONS / f"{n}.yaml" for n in DEMO_NAMES) if p.is_file()]


def display_problem() -> str | None:
    """Why no window can open, or None when one can."""
    import pygame

    try:
        pygame.display.init()
    except pygame.error as exc:
        return str(exc) or "no video device"
    if pygame.display.get_driver() in ("offscreen", "dummy") and os.environ.get(
        "SDL_VIDEODRIVER"
    ) not in ("offscreen", "dummy"):
        return "only an off-screen driver"
    return None


def run_window(config: Config) -> int:
    """`python main.py`: the window, with the page the app last closed with back on it;
    the demo plays at once when that page is empty, else after the usual idle time."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    problem = display_problem()
    if problem is not None:
        print(NO_DISPLAY.format(why=problem), file=sys.stderr)
        return EXIT_NO_DISPLAY
    from .app import App, AppOptions

    app = App(config, AppOptions(demo_files=demo_files()))
    if not app.restore_last():
        app.draw_screen.start_demo()
    try:
        app.run()
    finally:
        app.close()
    return 0


def run_play(
    config: Config, session: Session, headless: bool = False, uncapped: bool = False
) -> int:
    """`python main.py play FILE`: replay the strokes with their timing.

    Headless: the same loop with no window, ending when the character is done; prints
    {"frames", "frame_ms_p50", "frame_ms_p99"}.
    """
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    if headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
        os.environ["SDL_AUDIODRIVER"] = "dummy"
    else:
        problem = display_problem()
        if problem is not None:
            print(NO_DISPLAY.format(why=problem), file=sys.stderr)
            return EXIT_NO_DISPLAY
    from .app import App, AppOptions

    app = App(
        config,
        AppOptions(
            headless=headless,
            uncapped=uncapped,
            sound=not headless,
            demo_files=[] if headless else demo_files(),
        ),
    )
    app.play(session)
    try:
        if headless:
            stats = app.run(
                until=lambda: app.draw_screen.finished, max_frames=max_frames(session, config)
            )
            print(json.dumps(stats.summary()), flush=True)
        else:
            app.run()
    finally:
        app.close()
    return 0


def max_frames(session: Session, config: Config) -> int:
    """A bound on a headless replay: the strokes' own time, capped gaps, and some slack."""
    drawing_s = sum(s[-1][2] - s[0][2] for s in session.strokes if s)
    gaps_s = config.app.stroke_gap_max_s * len(session.strokes)
    return int((drawing_s * 2 + gaps_s + HEADLESS_SLACK_S) * config.app.fps_cap)
