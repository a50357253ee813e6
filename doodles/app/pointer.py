"""Mouse, touch and pen events to one pen: down, move, up (window pixels, stamped).

A tablet pen reaches SDL 2 as mouse events; a finger as FINGER events with coordinates
from 0 to 1 across the window. SDL also makes mouse events from touches (event.touch is
True): those are ignored, or every touch would draw twice. Only one pointer draws at a
time (the first to go down); a lost button-up (the pointer let go outside the window, the
window lost focus) ends the stroke rather than leaving the pen stuck down.
"""

from __future__ import annotations

from dataclasses import dataclass

import pygame

MOUSE = "mouse"


@dataclass(frozen=True)
class PenEvent:
    kind: str  # "down", "move" or "up"
    x: float  # window pixels
    y: float
    t: float  # the clock's time when the event was read (s)


class PointerInput:
    """Turns pygame events into PenEvents; keeps its own idea of the pen (no polling)."""

    def __init__(self) -> None:
        self.active: str | None = None  # MOUSE or "finger:<id>" while drawing
        self.last: tuple[float, float] | None = None

    @property
    def down(self) -> bool:
        return self.active is not None

    def handle(
        self, event: pygame.event.Event, t: float, window: tuple[int, int]
    ) -> list[PenEvent]:
        """The pen events one pygame event makes (often none)."""
        kind = event.type
        if kind in (pygame.MOUSEBUTTONDOWN, pygame.MOUSEBUTTONUP, pygame.MOUSEMOTION):
            if getattr(event, "touch", False):
                return []  # SDL's copy of a touch: the FINGER event counts
            return self._mouse(event, t)
        if kind in (pygame.FINGERDOWN, pygame.FINGERMOTION, pygame.FINGERUP):
            return self._finger(event, t, window)
        if kind in (pygame.WINDOWFOCUSLOST, pygame.WINDOWMINIMIZED):
            return self.cancel(t)
        return []

    def cancel(self, t: float) -> list[PenEvent]:
        """End a stroke in progress where the pen was last seen."""
        if self.active is None or self.last is None:
            self.active = None
            return []
        self.active = None
        return [PenEvent("up", self.last[0], self.last[1], t)]

    def _mouse(self, event: pygame.event.Event, t: float) -> list[PenEvent]:
        x, y = float(event.pos[0]), float(event.pos[1])
        if event.type == pygame.MOUSEBUTTONDOWN:
            if event.button != 1 or self.active is not None:
                return []
            return self._start(MOUSE, x, y, t)
        if self.active != MOUSE:
            return []
        if event.type == pygame.MOUSEBUTTONUP:
            if event.button != 1:
                return []
            self.active = None
            return [PenEvent("up", x, y, t)]
        if not event.buttons[0]:  # the button went up where we could not see it
            return self.cancel(t)
        self.last = (x, y)
        return [PenEvent("move", x, y, t)]

    def _finger(
        self, event: pygame.event.Event, t: float, window: tuple[int, int]
    ) -> list[PenEvent]:
        name = f"finger:{event.finger_id}"
        x, y = float(event.x) * window[0], float(event.y) * window[1]
        if event.type == pygame.FINGERDOWN:
            return self._start(name, x, y, t) if self.active is None else []
        if self.active != name:
            return []
        if event.type == pygame.FINGERUP:
            self.active = None
            return [PenEvent("up", x, y, t)]
        self.last = (x, y)
        return [PenEvent("move", x, y, t)]

    def _start(self, name: str, x: float, y: float, t: float) -> list[PenEvent]:
        self.active = name
        self.last = (x, y)
        return [PenEvent("down", x, y, t)]
