"""Mouse, touch and pen events to one pen: down, move, up (window pixels, stamped).

A finger reaches SDL 2 as FINGER events with coordinates from 0 to 1 across the window
(mapped to window pixels here); each finger is one stroke, named by its touch device and
finger id. SDL also makes mouse events from touches (event.touch is True, or event.which
is SDL_TOUCH_MOUSEID): those are dropped, or every touch would draw twice.

Pens: pygame-ce 2.5 is built on SDL 2, which has no pen events (SDL_EVENT_PEN_* are
SDL 3's): a tablet pen reaches it as mouse events (X11, macOS) or as a finger (Windows
Ink), and draws as those do; no pressure is read (nothing here uses it).

Only one pointer draws at a time (the first to go down). A second finger put down while
one draws waits: if it is still down when the first lifts, its stroke starts there and
then (issue 18 gives it a character of its own). A lost button-up (the pointer let go
outside the window, the window lost focus) ends the stroke rather than leaving the pen
stuck down.
"""

from __future__ import annotations

from dataclasses import dataclass

import pygame

MOUSE = "mouse"
TOUCH_MOUSEID = getattr(pygame, "TOUCH_MOUSEID", 0xFFFFFFFF)  # SDL_TOUCH_MOUSEID


@dataclass(frozen=True)
class PenEvent:
    kind: str  # "down", "move" or "up"
    x: float  # window pixels
    y: float
    t: float  # the clock's time when the event was read (s)


def from_touch(event: pygame.event.Event) -> bool:
    """Is this mouse event SDL's copy of a touch?"""
    return bool(getattr(event, "touch", False)) or getattr(event, "which", None) == TOUCH_MOUSEID


class PointerInput:
    """Turns pygame events into PenEvents; keeps its own idea of the pen (no polling)."""

    def __init__(self) -> None:
        self.active: str | None = None  # MOUSE or "finger:<touch>:<id>" while drawing
        self.last: tuple[float, float] | None = None
        self.waiting: dict[str, tuple[float, float]] = {}  # other fingers down, in order

    @property
    def down(self) -> bool:
        return self.active is not None

    def handle(
        self, event: pygame.event.Event, t: float, window: tuple[int, int]
    ) -> list[PenEvent]:
        """The pen events one pygame event makes (often none)."""
        kind = event.type
        if kind in (pygame.MOUSEBUTTONDOWN, pygame.MOUSEBUTTONUP, pygame.MOUSEMOTION):
            if from_touch(event):
                return []  # SDL's copy of a touch: the FINGER event counts
            return self._mouse(event, t)
        if kind in (pygame.FINGERDOWN, pygame.FINGERMOTION, pygame.FINGERUP):
            return self._finger(event, t, window)
        if kind in (pygame.WINDOWFOCUSLOST, pygame.WINDOWMINIMIZED):
            self.waiting.clear()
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
        name = f"finger:{getattr(event, 'touch_id', 0)}:{event.finger_id}"
        x, y = float(event.x) * window[0], float(event.y) * window[1]
        if event.type == pygame.FINGERDOWN:
            if self.active is None:
                return self._start(name, x, y, t)
            if name != self.active:
                self.waiting[name] = (x, y)      # it waits for the drawing finger to lift
            return []
        if self.active != name:
            if event.type == pygame.FINGERUP:
                self.waiting.pop(name, None)
            elif name in self.waiting:
                self.waiting[name] = (x, y)
            return []
        if event.type == pygame.FINGERUP:
            self.active = None
            up = [PenEvent("up", x, y, t)]
            if self.waiting:                      # the finger that waited longest draws now
                other = next(iter(self.waiting))
                return up + self._start(other, *self.waiting.pop(other), t)
            return up
        self.last = (x, y)
        return [PenEvent("move", x, y, t)]

    def _start(self, name: str, x: float, y: float, t: float) -> list[PenEvent]:
        self.active = name
        self.last = (x, y)
        return [PenEvent("down", x, y, t)]
