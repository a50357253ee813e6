"""Screens are objects with enter/exit, switched by name (STYLE habit 2, arcade's View).

update(dt) changes state, draw(surface) only reads it. A sheet (the cheat sheet, the file
list, the level list) is a screen drawn over a still picture of the drawing screen.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import pygame

if TYPE_CHECKING:
    from .app import App


class Screen:
    """The interface every screen implements; the defaults do nothing."""

    name = "screen"

    def __init__(self, app: App) -> None:
        self.app = app

    def enter(self, **options: object) -> None:
        """Become the current screen."""

    def exit(self) -> None:
        """Stop being the current screen."""

    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        """One input event, stamped with the clock's time when it was read."""

    def update(self, dt: float) -> None:
        """Advance by one fixed step of dt seconds."""

    def draw(self, surface: pygame.Surface) -> None:
        """Paint the current state (reads only)."""

    def resize(self, size: tuple[int, int]) -> None:
        """The window changed size."""

    def message_top(self) -> int | None:
        """Where a message's top goes on this screen (None: near the window's bottom)."""
        return None

    def wake_in(self, now: float) -> float | None:
        """Seconds until this screen has something new to show with no input: 0 while
        anything moves (the default: every frame is drawn), None when only input can
        change it. The loop sleeps that long when it is not 0 (doodles/app/app.py)."""
        return 0.0
