"""Icon buttons that act on press, the toolbar that holds them, and toast messages.

Buttons act the moment they are pressed (a child's tap is short and often slides), and
flash so the press is seen. The toolbar is painted once into a cached surface and again
only when a button's look changes (a toggle, a button becoming usable).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import pygame

from . import palette
from .icons import ICONS

FLASH_S = 0.18


REFERENCE_WINDOW = (1280, 720)  # the window the config's sizes are for (button_px...)
MIN_BUTTON_PX = 64               # a toolbar button is never smaller than this...
MIN_FIT_PX = 44                  # ...unless a row would not fit the window otherwise


def ui_scale(window: tuple[int, int]) -> float:
    """How much bigger than at 1280x720 the buttons, cards and words are drawn (issue 17:
    the toolbar and the sheets scale with the window, 800x600 to 3840x2160)."""
    return max(0.3, min(window[0] / REFERENCE_WINDOW[0], window[1] / REFERENCE_WINDOW[1]))


@dataclass
class Button:
    """A square icon button. icon may change with state (sound / muted).

    shown: False hides it (a button that does nothing in this mode is not there, rather
    than greyed); more: it sits in the second row, shown when the "more" button is on."""

    name: str
    icon: Callable[[], str]
    action: Callable[[], None]
    is_on: Callable[[], bool] = lambda: False
    enabled: Callable[[], bool] = lambda: True
    shown: Callable[[], bool] = lambda: True
    more: bool = False
    rect: pygame.Rect = field(default_factory=lambda: pygame.Rect(0, 0, 0, 0))

    def look(self) -> tuple:
        return self.icon(), self.is_on(), self.enabled()


def paint_button(
    surface: pygame.Surface, rect: pygame.Rect, icon: str, on: bool, enabled: bool
) -> None:
    """Face, edge and icon of one button (used by the toolbar and the sheets)."""
    face = palette.PRESSED if on else palette.PANEL
    radius = max(6, rect.w * 2 // 11)
    edge = max(2, rect.w // 29)
    pygame.draw.rect(surface, (*palette.PANEL_EDGE, 90), rect.move(0, max(2, rect.h // 22)),
                     border_radius=radius)
    pygame.draw.rect(surface, face, rect, border_radius=radius)
    pygame.draw.rect(surface, palette.PANEL_EDGE, rect, edge, border_radius=radius)
    ink = palette.INK if enabled else palette.faded(palette.INK, 0.7)
    inner = rect.inflate(-rect.w // 6, -rect.h // 6)
    ICONS[icon](surface, inner, ink)


def row_size(count: int, width: int, size: int, gap: int) -> tuple[int, int]:
    """(button side, buttons per row) for `count` buttons across `width` px: `size` if they
    fit, else smaller to fit one row, else rows of MIN_FIT_PX (nothing is cut off)."""
    if count <= 0:
        return size, 1
    fit = (width - gap) // count - gap
    if fit >= size:
        return size, count
    if fit >= MIN_FIT_PX:
        return fit, count
    return MIN_FIT_PX, max(1, (width - gap) // (MIN_FIT_PX + gap))


class Toolbar:
    """The buttons along the top of the window: the main row, and a second row of the
    buttons marked `more` while the "more" button is on. Sizes follow the window."""

    def __init__(self, buttons: Sequence[Button], size_px: int, gap_px: int) -> None:
        self.buttons = list(buttons)
        self.base_size, self.base_gap = size_px, gap_px
        self.expanded = False
        self.surface = pygame.Surface((1, 1), pygame.SRCALPHA)
        self._looks: list[object] = []
        self._shown: tuple = ()
        self._flash: tuple[Button, float] | None = None
        self.window = (size_px * 16, size_px)
        self.layout(self.window)

    def toggle_more(self) -> None:
        self.expanded = not self.expanded
        self.layout(self.window)

    def visible(self) -> list[Button]:
        """The buttons on screen now, in order."""
        return [b for b in self.buttons if b.rect.w and (self.expanded or not b.more)]

    def layout(self, window: tuple[int, int]) -> None:
        """Place the shown buttons: the main row, then the second row below it."""
        self.window = window
        scale = ui_scale(window)
        size = max(MIN_BUTTON_PX, round(self.base_size * scale))
        self.gap = gap = max(4, round(self.base_gap * scale))
        self._shown = tuple(b.shown() for b in self.buttons)
        for button in self.buttons:
            button.rect = pygame.Rect(0, 0, 0, 0)
        top = gap
        self.size = size
        for more in (False, True):
            row = [b for b, shown in zip(self.buttons, self._shown) if shown and b.more == more]
            side, per_row = row_size(len(row), window[0], size, gap)
            step = side + gap
            for i, button in enumerate(row):
                line, col = divmod(i, per_row)
                used = min(per_row, len(row) - line * per_row)
                left = (window[0] - used * step + gap) // 2
                button.rect = pygame.Rect(left + col * step, top + line * step, side, side)
            lines = (len(row) + per_row - 1) // per_row
            if not more:
                self.main_height = top + lines * step
            top += lines * step
            if more:
                self.full_height = top
        self.height = self.full_height if self.expanded else self.main_height
        self.surface = pygame.Surface((window[0], self.full_height + 8), pygame.SRCALPHA)
        self._looks = []

    def hit(self, x: float, y: float) -> Button | None:
        for button in self.visible():
            if button.rect.collidepoint(x, y):
                return button
        return None

    def press(self, x: float, y: float, now: float) -> bool:
        """Act on a press at (x, y); True if it was on a button (so it draws nothing)."""
        button = self.hit(x, y)
        if button is None:
            return False
        if button.enabled():
            self._flash = (button, now)
            button.action()
        return True

    def flash_left(self, now: float) -> float:
        """Seconds the pressed button still flashes (0: none)."""
        if self._flash is None:
            return 0.0
        return max(0.0, FLASH_S - (now - self._flash[1]))

    def draw(self, target: pygame.Surface, now: float) -> None:
        if tuple(b.shown() for b in self.buttons) != self._shown:
            self.layout(self.window)     # a button came or went (the 3D-only ones)
        looks: list[object] = [b.look() for b in self.buttons]
        looks.append(self.expanded)
        if looks != self._looks:
            self._paint(looks)
        target.blit(self.surface, (0, 0))
        if self._flash is not None:
            button, since = self._flash
            if now - since > FLASH_S:
                self._flash = None
            else:
                pad = max(4, button.rect.w // 11)
                pygame.draw.rect(target, palette.ORANGE, button.rect.inflate(pad, pad),
                                 max(3, button.rect.w // 18),
                                 border_radius=max(8, button.rect.w // 5))

    def _paint(self, looks: list[object]) -> None:
        self._looks = looks
        self.surface.fill((0, 0, 0, 0))
        for button in self.buttons:
            icon, on, enabled = button.look()
            if button.rect.w and (self.expanded or not button.more):
                paint_button(self.surface, button.rect, icon, on, enabled)


class Toast:
    """One message at a time (near the bottom, or where the screen says): an icon a child
    understands, words for adults."""

    def __init__(self, duration_s: float) -> None:
        self.duration_s = duration_s
        self.surface: pygame.Surface | None = None
        self.icon = ""
        self.text = ""
        self.until = 0.0
        self._scale = 1.0
        self.drawn = False  # on the screen since the last frame

    def show(self, icon: str, text: str, now: float) -> None:
        self.icon, self.text, self.until = icon, text, now + self.duration_s
        self.surface = None

    def hide(self) -> None:
        self.until = 0.0

    def visible(self, now: float) -> bool:
        return now < self.until

    def draw(self, target: pygame.Surface, now: float, top: int | None = None) -> None:
        """Near the bottom, or with its top at `top` (the drawing page: under the toolbar,
        where it covered the character's feet and the ground line before)."""
        self.drawn = self.visible(now)
        if not self.drawn:
            return
        scale = ui_scale(target.get_size())
        if self.surface is None or self._scale != scale:
            self._scale = scale
            self.surface = self._paint(min(target.get_width() - 20, round(900 * scale)), scale)
        if top is None:
            rect = self.surface.get_rect(midbottom=(target.get_width() // 2,
                                                    target.get_height() - round(24 * scale)))
        else:
            rect = self.surface.get_rect(midtop=(target.get_width() // 2, top))
        target.blit(self.surface, rect)

    def _paint(self, width: int, scale: float = 1.0) -> pygame.Surface:
        """The picture first and big (a child reads it), the words beside it."""
        font = get_font(max(16, round(30 * scale)))
        line_h = font.get_linesize()
        picture = max(48, round(110 * scale))
        pad = max(8, round(16 * scale))
        lines = wrap(self.text, font, width - picture - 3 * pad)
        height = max(picture + 2 * pad, 2 * pad + line_h * len(lines))
        surface = pygame.Surface((width, height), pygame.SRCALPHA)
        radius = max(8, round(20 * scale))
        pygame.draw.rect(surface, (*palette.PANEL, 245), surface.get_rect(), border_radius=radius)
        pygame.draw.rect(surface, palette.PANEL_EDGE, surface.get_rect(), max(2, round(3 * scale)),
                         border_radius=radius)
        ICONS[self.icon](surface, pygame.Rect(pad, (height - picture) // 2, picture, picture),
                         palette.INK)
        top = (height - line_h * len(lines)) // 2
        for i, line in enumerate(lines):
            surface.blit(font.render(line, True, palette.INK),
                         (picture + 2 * pad, top + line_h * i))
        return surface


_FONTS: dict[int, pygame.font.Font] = {}


def get_font(size: int) -> pygame.font.Font:
    if not pygame.font.get_init():
        pygame.font.init()
    if size not in _FONTS:
        _FONTS[size] = pygame.font.Font(None, size)
    return _FONTS[size]


def wrap(text: str, font: pygame.font.Font, width: int) -> list[str]:
    """Greedy word wrap to a pixel width."""
    lines, line = [], ""
    for word in text.split():
        trial = f"{line} {word}".strip()
        if line and font.size(trial)[0] > width:
            lines.append(line)
            line = word
        else:
            line = trial
    return [*lines, line] if line else lines
