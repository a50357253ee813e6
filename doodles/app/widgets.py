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


@dataclass
class Button:
    """A square icon button. icon may change with state (sound / muted)."""

    name: str
    icon: Callable[[], str]
    action: Callable[[], None]
    is_on: Callable[[], bool] = lambda: False
    enabled: Callable[[], bool] = lambda: True
    rect: pygame.Rect = field(default_factory=lambda: pygame.Rect(0, 0, 0, 0))

    def look(self) -> tuple:
        return self.icon(), self.is_on(), self.enabled()


def paint_button(
    surface: pygame.Surface, rect: pygame.Rect, icon: str, on: bool, enabled: bool
) -> None:
    """Face, edge and icon of one button (used by the toolbar and the sheets)."""
    face = palette.PRESSED if on else palette.PANEL
    pygame.draw.rect(surface, (*palette.PANEL_EDGE, 90), rect.move(0, 4), border_radius=16)
    pygame.draw.rect(surface, face, rect, border_radius=16)
    pygame.draw.rect(surface, palette.PANEL_EDGE, rect, 3, border_radius=16)
    ink = palette.INK if enabled else palette.faded(palette.INK, 0.7)
    inner = rect.inflate(-rect.w // 6, -rect.h // 6)
    ICONS[icon](surface, inner, ink)


class Toolbar:
    """A row (or rows) of buttons along the top of the window."""

    def __init__(self, buttons: Sequence[Button], size_px: int, gap_px: int) -> None:
        self.buttons = list(buttons)
        self.size, self.gap = size_px, gap_px
        self.surface: pygame.Surface | None = None
        self._looks: list[tuple] = []
        self._flash: tuple[Button, float] | None = None
        self.layout((size_px * 16, size_px))

    def layout(self, window: tuple[int, int]) -> None:
        """Place the buttons left to right, wrapping when the window is narrow."""
        step = self.size + self.gap
        per_row = max(1, (window[0] - self.gap) // step)
        used = min(per_row, len(self.buttons))
        left = (window[0] - used * step + self.gap) // 2
        for i, button in enumerate(self.buttons):
            row, col = divmod(i, per_row)
            button.rect = pygame.Rect(
                left + col * step, self.gap + row * step, self.size, self.size
            )
        rows = (len(self.buttons) + per_row - 1) // per_row
        self.height = self.gap + rows * step
        self.surface = pygame.Surface((window[0], self.height + 6), pygame.SRCALPHA)
        self._looks = []

    def hit(self, x: float, y: float) -> Button | None:
        for button in self.buttons:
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

    def draw(self, target: pygame.Surface, now: float) -> None:
        looks = [b.look() for b in self.buttons]
        if looks != self._looks:
            self._paint(looks)
        target.blit(self.surface, (0, 0))
        if self._flash is not None:
            button, since = self._flash
            if now - since > FLASH_S:
                self._flash = None
            else:
                pygame.draw.rect(
                    target, palette.ORANGE, button.rect.inflate(8, 8), 5, border_radius=18
                )

    def _paint(self, looks: list[tuple]) -> None:
        self._looks = looks
        self.surface.fill((0, 0, 0, 0))
        for button, (icon, on, enabled) in zip(self.buttons, looks):
            paint_button(self.surface, button.rect, icon, on, enabled)


class Toast:
    """One message at a time near the bottom: an icon a child understands, words for adults."""

    def __init__(self, duration_s: float) -> None:
        self.duration_s = duration_s
        self.surface: pygame.Surface | None = None
        self.icon = ""
        self.text = ""
        self.until = 0.0

    def show(self, icon: str, text: str, now: float) -> None:
        self.icon, self.text, self.until = icon, text, now + self.duration_s
        self.surface = None

    def hide(self) -> None:
        self.until = 0.0

    def visible(self, now: float) -> bool:
        return now < self.until

    def draw(self, target: pygame.Surface, now: float) -> None:
        if not self.visible(now):
            return
        if self.surface is None:
            self.surface = self._paint(min(target.get_width() - 40, 900))
        rect = self.surface.get_rect(midbottom=(target.get_width() // 2, target.get_height() - 24))
        target.blit(self.surface, rect)

    def _paint(self, width: int) -> pygame.Surface:
        font = get_font(26)
        lines = wrap(self.text, font, width - 150)
        height = max(110, 30 + 30 * len(lines))
        surface = pygame.Surface((width, height), pygame.SRCALPHA)
        pygame.draw.rect(surface, (*palette.PANEL, 245), surface.get_rect(), border_radius=20)
        pygame.draw.rect(surface, palette.PANEL_EDGE, surface.get_rect(), 3, border_radius=20)
        ICONS[self.icon](surface, pygame.Rect(15, (height - 90) // 2, 90, 90), palette.INK)
        for i, line in enumerate(lines):
            surface.blit(font.render(line, True, palette.INK), (125, 18 + 30 * i))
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
