"""The drawing screen's buttons: what each one looks like and what it does."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .exporter import export_now
from .widgets import Button, Toolbar

if TYPE_CHECKING:
    from .draw_screen import DrawScreen


def make_toolbar(screen: DrawScreen) -> Toolbar:
    """Undo, redo, clear, replay, slow, parabolae, trail, save, export, open, character, level,
    3D, orbit (3D only), sound, help: big icons, acting on press."""
    app = screen.app
    work = lambda: screen.work  # noqa: E731 - the stage changes when a level is chosen
    opts = screen.options
    buttons = [
        Button("undo", lambda: "undo", screen.undo, enabled=lambda: work().drawing.can_undo),
        Button("redo", lambda: "redo", screen.redo, enabled=lambda: work().drawing.can_redo),
        Button(
            "clear", lambda: "clear", screen.clear, enabled=lambda: bool(work().drawing.strokes)
        ),
        Button(
            "replay", lambda: "replay", screen.replay, enabled=lambda: bool(work().drawing.strokes)
        ),
        Button("slow", lambda: "slow", lambda: screen.toggle("slow"), is_on=lambda: opts.slow),
        Button(
            "parabola",
            lambda: "parabola",
            lambda: screen.toggle("parabolae"),
            is_on=lambda: opts.parabolae,
        ),
        Button("trail", lambda: "trail", lambda: screen.toggle("trail"), is_on=lambda: opts.trail),
        Button("save", lambda: "save", lambda: app.save_now(screen.work)),
        Button("export", lambda: "export", lambda: export_now(app, screen.work),
               enabled=lambda: bool(work().drawing.strokes)),
        Button("open", lambda: "open", lambda: app.switch("open")),
        Button("character", lambda: "character", lambda: app.switch("characters")),
        Button("level", lambda: "level", lambda: app.switch("level")),
        Button("3d", lambda: "3d", screen.toggle_3d, is_on=lambda: screen.is_3d),
        Button("orbit", lambda: "orbit", screen.orbit, enabled=lambda: screen.is_3d),
        Button(
            "sound",
            lambda: "muted" if app.sound.muted else "sound",
            app.toggle_mute,
            is_on=lambda: app.sound.muted,
        ),
        Button("help", lambda: "help", lambda: app.switch("help")),
    ]
    return Toolbar(buttons, app.config.app.button_px, app.config.app.button_gap_px)
