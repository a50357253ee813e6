"""The export button (issue 7): the drawing as a GIF to share and a BVH for animators.

Both files go beside the saved sessions, named like a save (`doodle-DATE-TIME.gif` and
`.bvh`). The export runs in the frame that pressed the button (a 10-second doodle takes
well under a second); meanwhile the window shows the screen as it was with a progress bar
over it, redrawn from the exporters' progress(fraction) callback, and events are pumped so
the window stays responsive.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING

import pygame

from doodles.errors import DataError
from doodles.render.export import ExportProblem, character_paths, export_session

from . import palette

if TYPE_CHECKING:
    from .app import App
    from .stage import Stage
    from .stage3d import Stage3D

GIF_FPS = 25
GIF_SIZE = (960, 540)
BVH_FPS = 30
GIF_SHARE = 0.9            # of the bar: the GIF is most of the work, the BVH the rest
BAR_W, BAR_H = 520, 36     # px
REDRAW_STEP = 0.02         # redraw the bar when it has grown by this much


class WindowBar:
    """A progress bar over a snapshot of the window, drawn and flipped on each call."""

    def __init__(self, window: pygame.Surface) -> None:
        self.window = window
        self.snapshot = window.copy()
        self.shown = -1.0

    def __call__(self, fraction: float) -> None:
        fraction = min(max(fraction, 0.0), 1.0)
        if fraction - self.shown < REDRAW_STEP and fraction < 1.0:
            return
        self.shown = fraction
        pygame.event.pump()                    # keep the window answering the system
        self.window.blit(self.snapshot, (0, 0))
        w, h = self.window.get_size()
        outer = pygame.Rect(0, 0, min(BAR_W, w - 40), BAR_H)
        outer.center = (w // 2, h // 2)
        pygame.draw.rect(self.window, palette.PANEL, outer.inflate(16, 16), border_radius=14)
        pygame.draw.rect(self.window, palette.PANEL_EDGE, outer.inflate(16, 16), 3,
                         border_radius=14)
        filled = outer.copy()
        filled.w = max(1, int(outer.w * fraction))
        pygame.draw.rect(self.window, palette.ORANGE, filled, border_radius=10)
        pygame.draw.rect(self.window, palette.INK, outer, 3, border_radius=10)
        pygame.display.flip()


def export_paths(sessions_dir: Path, characters: int = 1) -> tuple[Path, Path]:
    """doodle-DATE-TIME.gif and .bvh beside the saves, names no file has yet (a scene of
    several characters: no doodle-DATE-TIME-1.bvh ... either)."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    base, n = sessions_dir / f"doodle-{stamp}", 2

    def taken(base: Path) -> bool:
        bvhs = character_paths(base.with_suffix(".bvh"), characters)
        return base.with_suffix(".gif").exists() or any(p.exists() for p in bvhs)

    while taken(base):
        base, n = sessions_dir / f"doodle-{stamp}-{n}", n + 1
    return base.with_suffix(".gif"), base.with_suffix(".bvh")


def export_now(app: App, stage: Stage | Stage3D) -> None:
    """Write the stage's drawing as GIF and BVH; a toast says where, or what went wrong."""
    if not stage.drawing.strokes:
        app.toast.show("hourglass", "Nothing to share yet: draw something first!", app.now)
        return
    session = stage.session()
    gif_path, bvh_path = export_paths(app.sessions_dir, len(session.cast))
    bar = WindowBar(app.window)
    try:
        gif_path.parent.mkdir(parents=True, exist_ok=True)
        # in 3D the GIF through the session's camera, the BVH with its heading (issue 18)
        export_session(session, gif_path, GIF_FPS, GIF_SIZE,
                       progress=lambda f: bar(f * GIF_SHARE))
        bvh = export_session(session, bvh_path, BVH_FPS,
                             progress=lambda f: bar(GIF_SHARE + f * (1 - GIF_SHARE)))
    except (ExportProblem, DataError, OSError) as exc:   # a full disk is a WriteProblem
        why = exc.problem if isinstance(exc, DataError) else str(exc)
        app.toast.show("sad", f"Could not export the animation: {why}. "
                              "Your drawing is still here.", app.now)
        return
    except Exception as exc:  # noqa: BLE001 - the child's page outlives any export bug
        app.toast.show("sad", "Could not export the animation (something went wrong "
                              f"inside: {type(exc).__name__}). Your drawing is still here.",
                       app.now)
        return
    finally:
        app.now = app.clock.now()
    folder = shown_folder(gif_path.parent)
    bvhs = " ".join(p.name for p in bvh.paths) or bvh_path.name   # one per character
    app.toast.show("happy", f"Made {gif_path.name} to share and {bvhs} "
                            f"for animators, in {folder}", app.now)


def shown_folder(folder: Path) -> str:
    """The folder as a grown-up would type it: the per-user folder is deep (places.py)."""
    try:
        return "~/" + str(folder.resolve().relative_to(Path.home().resolve())) + "/"
    except (ValueError, OSError, RuntimeError):
        return f"{folder}/"
