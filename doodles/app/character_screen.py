"""The character screen: the child draws seven strokes and they become the character.

Thesis 3.2, "Character Sketching": seven strokes (head, body, upper arm, lower arm, upper
leg, lower leg, foot) in any order. After every stroke recognise_parts says which stroke
is which part; each stroke is tinted in its part's colour and the silhouette hint
(doodles/app/silhouette.py) fills that part in, so what is still missing shows without
reading. Any part can be drawn again: undo takes back the last change, a tap on a drawn
part of the silhouette clears it. The big tick builds the character, saves it as
characters/<name>.yaml (atomically), and goes back to the drawing screen with it standing
on the ground; a drawing that cannot be a character is a friendly message, strokes kept.
The cross leaves without changes.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pygame

from doodles.character.sketch import SketchProblem, build_character, recognise_parts
from doodles.io.character import new_character_path, save_character
from doodles.io.names import character_dirs, known_names

from . import palette
from .canvas import InkLayer, View
from .pointer import PenEvent, PointerInput
from .screen import Screen
from .silhouette import PART_COLOURS, Silhouette
from .store import friendly
from .widgets import FLASH_S, Button, paint_button, ui_scale

Stroke = tuple[tuple[float, float, float], ...]
HINT_WIDTH_RATIO = 0.22  # the silhouette panel's share of the window's width
PARTS = 7  # thesis 3.2: seven strokes make a character


class CharacterScreen(Screen):
    name = "character"

    def __init__(self, app) -> None:
        super().__init__(app)
        self.buttons = [
            Button("undo", lambda: "undo", self.undo, enabled=lambda: bool(self.history)),
            Button("clear", lambda: "clear", self.clear, enabled=lambda: bool(self.strokes)),
            Button("back", lambda: "close", self.back),
            Button("done", lambda: "happy", self.done, is_on=lambda: self.result.ok),
        ]
        self.saved_path: Path | None = None  # the last character file this screen wrote
        self.reset()
        self.layout(app.size)

    def reset(self) -> None:
        self.pointer = PointerInput()
        self.strokes: tuple[Stroke, ...] = ()
        self.history: list[tuple[Stroke, ...]] = []
        self.live: list[tuple[float, float, float]] | None = None
        self.origin: float | None = None
        self.flash: tuple[Button, float] | None = None
        self.result = recognise_parts(())

    # --- screen ---------------------------------------------------------------------------
    def enter(self, **options: object) -> None:
        """A fresh page each time, over the current level's ground."""
        self.reset()
        self.layout(self.app.size)

    def layout(self, size: tuple[int, int]) -> None:
        self.scene = self.app.draw_screen.work.scene
        self.view = View((self.scene.width, self.scene.height), size)
        self.layer = InkLayer(self.scene, self.view, self.app.config.app)
        scale = ui_scale(size)        # buttons follow the window, as the toolbar's do
        button = max(56, round(self.app.config.app.button_px * scale))
        gap = max(4, round(self.app.config.app.button_gap_px * scale))
        undo, clear, back, done = self.buttons
        undo.rect = pygame.Rect(gap + 4, gap + 4, button, button)
        clear.rect = undo.rect.move(button + gap, 0)
        back.rect = pygame.Rect(size[0] - button - gap - 4, gap + 4, button, button)
        big = int(button * 1.9)
        width = max(int(size[0] * HINT_WIDTH_RATIO), big)
        top = back.rect.bottom + gap * 2
        hint_h = max(120, size[1] - top - big - gap * 4)
        hint = pygame.Rect(size[0] - width - gap * 2, top, width, hint_h)
        self.hint = Silhouette(hint)
        done.rect = pygame.Rect(0, 0, big, big)
        done.rect.topright = (hint.right, hint.bottom + gap * 2)  # clear of the toast
        self.repaint()

    def resize(self, size: tuple[int, int]) -> None:
        self.layout(size)

    # --- input ----------------------------------------------------------------------------
    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type == pygame.KEYDOWN:
            ctrl = bool(event.mod & pygame.KMOD_CTRL)
            if event.key == pygame.K_ESCAPE:
                self.back()
            elif ctrl and event.key == pygame.K_z:
                self.undo()
            elif event.key in (pygame.K_RETURN, pygame.K_KP_ENTER):
                self.done()
            return
        for pen in self.pointer.handle(event, stamp, self.app.size):
            self.pen(pen)
            if self.app.current is not self:
                return

    def pen(self, pen: PenEvent) -> None:
        if pen.kind == "down":
            if self.press(pen.x, pen.y):
                return
            if self.origin is None:
                self.origin = pen.t
            self.live = []
        if self.live is None:
            return
        x, y = self.view.to_scene(pen.x, pen.y)
        t = pen.t - (self.origin or 0.0)
        if not self.live or (x, y) != self.live[-1][:2]:
            self.live.append((round(x, 2), round(y, 2), round(t, 4)))
        if pen.kind == "up":
            stroke, self.live = tuple(self.live), None
            self.change(self.strokes + (stroke,))

    def press(self, x: float, y: float) -> bool:
        """A press on a button or on the silhouette acts (and draws nothing)."""
        for button in self.buttons:
            if button.rect.collidepoint(x, y):
                if button.enabled():
                    self.flash = (button, self.app.now)
                    button.action()
                return True
        if self.hint.rect.collidepoint(x, y):
            part = self.hint.part_at(x, y)
            if part is not None and part in self.result.parts:
                self.clear_part(part)
            return True
        return False

    # --- actions --------------------------------------------------------------------------
    def change(self, strokes: tuple[Stroke, ...]) -> None:
        """A new set of strokes (one undo step): recognise the parts again, repaint."""
        self.history.append(self.strokes)
        del self.history[: -self.app.config.app.undo_levels]
        self.strokes = strokes
        self.recognise()
        if len(strokes) >= PARTS and self.result.problems:
            self.say(self.result.problems[0])

    def recognise(self) -> None:
        self.result = recognise_parts(self.strokes)
        self.repaint()

    def undo(self) -> None:
        self.live = None
        if self.history:
            self.strokes = self.history.pop()
            self.recognise()

    def clear(self) -> None:
        self.live = None
        if self.strokes:
            self.change(())

    def clear_part(self, part: str) -> None:
        """Take away the stroke recognised as part, to draw it again."""
        index = self.result.parts[part]
        self.change(self.strokes[:index] + self.strokes[index + 1 :])

    def back(self) -> None:
        """Leave without changes."""
        self.app.switch("draw")

    def done(self) -> None:
        """Build, save and use the character; or say what is wrong and keep the strokes."""
        if self.live is not None:
            return
        if not self.result.ok:
            self.say(self.result.problems[0] if self.result.problems else "Draw all seven parts.")
            return
        name = new_character_name()
        try:
            mapping = build_character(self.strokes, name)
            path = new_character_path(name)
            save_character(mapping, path)
        except SketchProblem as exc:
            self.say(str(exc))
            return
        except Exception as exc:  # noqa: BLE001 - a full disk, a read-only folder, anything
            self.say(f"Your character could not be saved, so your drawing stays. "
                     f"({friendly(exc)})")
            return
        self.saved_path = path
        screen = self.app.draw_screen
        adding = getattr(self.app.screens.get("characters"), "mode", "") == "add"
        if not (screen.add_character(name) if adding and screen.can_add()
                else screen.choose_character(name)):
            return  # said why; the strokes stay here to be fixed
        self.app.toast.hide()  # no message over the new character's feet: it is the answer
        self.app.switch("draw")

    def say(self, text: str) -> None:
        self.app.toast.show("sad", text, self.app.now)

    # --- drawing --------------------------------------------------------------------------
    def repaint(self) -> None:
        """The cached page: the level's ground and every finished stroke, tinted by part."""
        self.layer.surface.blit(self.layer.background, (0, 0))
        params = self.app.config.app
        for i, stroke in enumerate(self.strokes):
            part = self.result.part_of(i)
            colour = PART_COLOURS[part] if part else palette.INK
            width = params.gesture_width_px if part else params.ink_width_px
            self.polyline(self.layer.surface, stroke, colour, self.layer.width(width))

    def polyline(self, surface: pygame.Surface, stroke, colour, width: int) -> None:
        if not len(stroke):
            return
        pts = self.view.px_many(np.asarray(stroke, dtype=float))
        if colour != palette.INK:  # a dark edge keeps pale part colours visible on the sky
            self._line(surface, pts, palette.PANEL_EDGE, width + 4)
        self._line(surface, pts, colour, width)

    @staticmethod
    def _line(surface: pygame.Surface, pts, colour, width: int) -> None:
        if len(pts) >= 2:
            pygame.draw.lines(surface, colour, False, pts, width)
        for p in pts[::2] + pts[-1:]:  # round joins
            pygame.draw.circle(surface, colour, p, max(1, width // 2))

    def draw(self, surface: pygame.Surface) -> None:
        surface.blit(self.layer.surface, (0, 0))
        if self.live:
            width = self.layer.width(self.app.config.app.ink_width_px)
            self.polyline(surface, self.live, palette.INK, width)
        now = self.app.now
        self.hint.draw(surface, set(self.result.parts), now)
        done = self.buttons[-1]
        # the tick looks ready only once all seven parts are there (pressed before, it
        # says what is missing)
        for button in self.buttons:
            ready = button.enabled() and (button is not done or self.result.ok)
            paint_button(surface, button.rect, button.icon(), button.is_on(), ready)
        if self.result.ok:  # ready: the tick invites a press
            grow = int(6 + 6 * (0.5 + 0.5 * math.sin(now * 2 * math.pi)))
            pygame.draw.rect(surface, palette.ORANGE, done.rect.inflate(grow, grow), 5, 22)
        if self.flash is not None:
            button, since = self.flash
            if now - since <= FLASH_S:
                pygame.draw.rect(surface, palette.ORANGE, button.rect.inflate(8, 8), 5, 18)


def new_character_name() -> str:
    """drawn-YYYYMMDD-HHMMSS, never the name of a character already there."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    name, n, taken = f"drawn-{stamp}", 2, set(known_names(character_dirs()))
    while name in taken:
        name, n = f"drawn-{stamp}-{n}", n + 1
    return name
