"""The drawing screen's buttons: what each one looks like and what it does.

The main row holds what a child uses most, large and first: undo, redo, clear, replay,
slow motion (and, in 3D, the camera's orbit), then "more". "More" opens a second row with
the rest: character, level, 3D, jump paths, trail, save, export, open, sound, help. A
button that does nothing in this mode (the orbit in 2D) is not shown at all.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .exporter import export_now
from .widgets import Button, Toolbar

if TYPE_CHECKING:
    from .draw_screen import DrawScreen


def make_toolbar(screen: DrawScreen) -> Toolbar:
    app = screen.app
    work = lambda: screen.work  # noqa: E731 - the stage changes when a level is chosen
    opts = screen.options
    has_strokes = lambda: bool(work().drawing.strokes)  # noqa: E731
    made: list[Toolbar] = []        # the toolbar, once made (its "more" button's own)

    def more() -> None:
        made[0].toggle_more()

    buttons = [
        Button("undo", lambda: "undo", screen.undo, enabled=lambda: work().drawing.can_undo),
        Button("redo", lambda: "redo", screen.redo, enabled=lambda: work().drawing.can_redo),
        Button("clear", lambda: "clear", screen.clear, enabled=has_strokes),
        Button("replay", lambda: "replay", screen.replay, enabled=has_strokes),
        Button("slow", lambda: "slow", lambda: screen.toggle("slow"), is_on=lambda: opts.slow),
        Button("orbit", lambda: "orbit", screen.orbit, shown=lambda: screen.is_3d),
        Button("more", lambda: "more", more, is_on=lambda: made[0].expanded),
        Button("character", lambda: "character", lambda: app.switch("characters"), more=True),
        Button("level", lambda: "level", lambda: app.switch("level"), more=True),
        Button("3d", lambda: "3d", screen.toggle_3d, is_on=lambda: screen.is_3d, more=True),
        Button("parabola", lambda: "parabola", lambda: screen.toggle("parabolae"),
               is_on=lambda: opts.parabolae, more=True),
        Button("trail", lambda: "trail", lambda: screen.toggle("trail"),
               is_on=lambda: opts.trail, more=True),
        Button("save", lambda: "save", lambda: app.save_now(screen.work), more=True),
        Button("export", lambda: "export", lambda: export_now(app, screen.work),
               enabled=has_strokes, more=True),
        Button("open", lambda: "open", lambda: app.switch("open"), more=True),
        Button("sound", lambda: "muted" if app.sound.muted else "sound", app.toggle_mute,
               is_on=lambda: app.sound.muted, more=True),
        Button("help", lambda: "help", lambda: app.switch("help"), more=True),
    ]
    made.append(Toolbar(buttons, app.config.app.button_px, app.config.app.button_gap_px))
    return made[0]
