"""Driving the app headless with posted events, frame by frame on a virtual clock."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pygame
import shapes

from doodles.app.app import App, AppOptions
from doodles.config import default_config

# three steps and a leap, the stroke most app tests draw
STEPS = shapes.stroke(
    shapes.arc_path(200, 95, 32),
    shapes.arc_path(295, 95, 32),
    shapes.arc_path(390, 95, 32),
    shapes.arc_path(485, 220, 160),
)


def make_app(tmp_path: Path, **options) -> App:
    opts = AppOptions(headless=True, uncapped=True, sound=False, sessions_dir=tmp_path, **options)
    return App(default_config(), opts)


def tool(app: App, name: str):
    """A toolbar button by name, on screen: the "more" row is opened when it is there."""
    toolbar = app.draw_screen.toolbar
    button = next(b for b in toolbar.buttons if b.name == name)
    if button.more and not toolbar.expanded:
        more = next(b for b in toolbar.buttons if b.name == "more")
        post_mouse("down", *more.rect.center)
        app.frame()
        post_mouse("up", *more.rect.center)
        app.frame()
        assert toolbar.expanded
    assert button in toolbar.visible(), f"{name} is not on screen"
    return button


def tap_tool(app: App, name: str) -> None:
    """Press and release a toolbar button by name, a frame each."""
    button = tool(app, name)
    post_mouse("down", *button.rect.center)
    app.frame()
    post_mouse("up", *button.rect.center)
    app.frame()


def post_mouse(kind: str, x: float, y: float, touch: bool = False) -> None:
    pos = (int(round(x)), int(round(y)))
    if kind == "down":
        event = pygame.event.Event(pygame.MOUSEBUTTONDOWN, pos=pos, button=1, touch=touch)
    elif kind == "up":
        event = pygame.event.Event(pygame.MOUSEBUTTONUP, pos=pos, button=1, touch=touch)
    else:
        event = pygame.event.Event(
            pygame.MOUSEMOTION, pos=pos, rel=(0, 0), buttons=(1, 0, 0), touch=touch
        )
    pygame.event.post(event)


def draw_stroke(app: App, points, post=post_mouse) -> None:
    """Post a stroke's points, each in the frame its time falls in, then let go."""
    t0 = app.clock.now() - float(points[0][2])
    for i, (x, y, t) in enumerate(points):
        while app.clock.now() + app.clock.period_s < t0 + float(t):
            app.frame()
        post("down" if i == 0 else "move", x, y)
    post("up", points[-1][0], points[-1][1])
    app.frame()


def settle(app: App, max_frames: int = 2000) -> int:
    """Run frames until the character has nothing left to perform."""
    screen = app.draw_screen
    for n in range(max_frames):
        if not screen.work.performer.busy and not screen.work.drawing_now and screen.player is None:
            return n
        app.frame()
    raise AssertionError("the character never stopped")


def pixel(app: App, x: float, y: float) -> tuple[int, int, int]:
    return tuple(app.window.get_at((int(x), int(y))))[:3]


def joints_now(app: App) -> np.ndarray:
    return np.array(app.draw_screen.stage.performer.joints)
