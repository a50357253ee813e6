"""Mouse, touch and pen events to one pen: down, move, up (window pixels, stamped).

A finger reaches SDL 2 as FINGER events with coordinates from 0 to 1 across the window
(mapped to window pixels here); each finger is one stroke, named by its touch device and
finger id. SDL also makes mouse events from touches (event.touch is True, or event.which
is SDL_TOUCH_MOUSEID): those are dropped, or every touch would draw twice.

Pens: pygame-ce 2.5 is built on SDL 2, which has no pen events (SDL_EVENT_PEN_* are
SDL 3's): a tablet pen reaches it as mouse events (X11, macOS) or as a finger (Windows
Ink), and draws as those do; no pressure is read (nothing here uses it).

Several pointers draw at once (issue 18: two children, two fingers): up to `limit` of
them (the screen sets it to the scene's number of characters; 1 in 3D), each its own
stroke, every PenEvent naming its pointer, so the strokes are read apart and nothing of
one gets into the other. A finger put down while `limit` pointers draw waits: if it is
still down when one lifts, its stroke starts there and then. A lost button-up (the
pointer let go outside the window, the window lost focus) ends the strokes rather than
leaving a pen stuck down.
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
    pointer: str = MOUSE  # who draws it: MOUSE or "finger:<touch>:<id>"


def from_touch(event: pygame.event.Event) -> bool:
    """Is this mouse event SDL's copy of a touch?"""
    return bool(getattr(event, "touch", False)) or getattr(event, "which", None) == TOUCH_MOUSEID


class PointerInput:
    """Turns pygame events into PenEvents; keeps its own idea of the pens (no polling)."""

    def __init__(self, limit: int = 1) -> None:
        self.limit = max(1, limit)   # pointers that may draw at the same time
        self.drawing: dict[str, tuple[float, float]] = {}  # pointer -> where last seen
        self.waiting: dict[str, tuple[float, float]] = {}  # other fingers down, in order

    @property
    def down(self) -> bool:
        return bool(self.drawing)

    @property
    def active(self) -> str | None:
        """The first pointer drawing now (None: none is)."""
        return next(iter(self.drawing), None)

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
        """End every stroke in progress where its pen was last seen."""
        ups = [PenEvent("up", x, y, t, name) for name, (x, y) in self.drawing.items()]
        self.drawing.clear()
        return ups

    def _mouse(self, event: pygame.event.Event, t: float) -> list[PenEvent]:
        x, y = float(event.pos[0]), float(event.pos[1])
        if event.type == pygame.MOUSEBUTTONDOWN:
            if event.button != 1 or MOUSE in self.drawing or len(self.drawing) >= self.limit:
                return []
            return self._start(MOUSE, x, y, t)
        if MOUSE not in self.drawing:
            return []
        if event.type == pygame.MOUSEBUTTONUP:
            if event.button != 1:
                return []
            del self.drawing[MOUSE]
            return [PenEvent("up", x, y, t, MOUSE)] + self._next_waiting(t)
        if not event.buttons[0]:  # the button went up where we could not see it
            bx, by = self.drawing.pop(MOUSE)
            return [PenEvent("up", bx, by, t, MOUSE)] + self._next_waiting(t)
        self.drawing[MOUSE] = (x, y)
        return [PenEvent("move", x, y, t, MOUSE)]

    def _finger(
        self, event: pygame.event.Event, t: float, window: tuple[int, int]
    ) -> list[PenEvent]:
        name = f"finger:{getattr(event, 'touch_id', 0)}:{event.finger_id}"
        x, y = float(event.x) * window[0], float(event.y) * window[1]
        if event.type == pygame.FINGERDOWN:
            if name in self.drawing:
                return []
            if len(self.drawing) < self.limit:
                return self._start(name, x, y, t)
            self.waiting[name] = (x, y)      # it waits for a drawing finger to lift
            return []
        if name not in self.drawing:
            if event.type == pygame.FINGERUP:
                self.waiting.pop(name, None)
            elif name in self.waiting:
                self.waiting[name] = (x, y)
            return []
        if event.type == pygame.FINGERUP:
            del self.drawing[name]
            return [PenEvent("up", x, y, t, name)] + self._next_waiting(t)
        self.drawing[name] = (x, y)
        return [PenEvent("move", x, y, t, name)]

    def _next_waiting(self, t: float) -> list[PenEvent]:
        """A pointer lifted: the finger that waited longest draws now."""
        if not self.waiting or len(self.drawing) >= self.limit:
            return []
        other = next(iter(self.waiting))
        return self._start(other, *self.waiting.pop(other), t)

    def _start(self, name: str, x: float, y: float, t: float) -> list[PenEvent]:
        self.drawing[name] = (x, y)
        return [PenEvent("down", x, y, t, name)]
