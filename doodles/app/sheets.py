"""Sheets over the drawing: the "?" cheat sheet, the file list and the level list.

Each is a screen that shows a still, dimmed picture of the drawing behind a grid of big
cards; a press on a card acts at once, the cross (or Escape) goes back.
"""

from __future__ import annotations

from collections.abc import Sequence

import pygame

from doodles.io.level import load_level
from doodles.io.names import known_names, level_dirs
from doodles.io.session import load_session
from doodles.render.draw import draw_scene, draw_stroke
from doodles.world.build import scene_for

from . import palette
from .pointer import PointerInput
from .screen import Screen
from .store import list_sessions
from .widgets import get_font, paint_button

CARD_GAP = 14


class Sheet(Screen):
    """A grid of cards over a still of the drawing screen."""

    icon = "help"
    columns = 5
    rows = 3

    def __init__(self, app) -> None:
        super().__init__(app)
        self.pointer = PointerInput()
        self.backdrop: pygame.Surface | None = None
        self.cards: list[pygame.Rect] = []
        self.close_rect = pygame.Rect(0, 0, 0, 0)

    def enter(self, **options: object) -> None:
        self.pointer = PointerInput()
        self.backdrop = self.app.window.copy()
        dim = pygame.Surface(self.backdrop.get_size(), pygame.SRCALPHA)
        dim.fill((30, 34, 44, 170))
        self.backdrop.blit(dim, (0, 0))
        self.load()
        self.layout(self.app.size)

    def load(self) -> None:
        """Read what the cards show (on entering)."""

    def count(self) -> int:
        return 0

    def layout(self, size: tuple[int, int]) -> None:
        button = self.app.config.app.button_px
        self.close_rect = pygame.Rect(size[0] - button - 12, 12, button, button)
        top = button + 24
        n = max(1, self.count())
        cols = self.columns
        rows = max(self.rows, (n + cols - 1) // cols)
        w = (size[0] - CARD_GAP * (cols + 1)) // cols
        h = min(int(w * 0.78), (size[1] - top - CARD_GAP * rows) // rows)
        self.cards = [
            pygame.Rect(
                CARD_GAP + (i % cols) * (w + CARD_GAP), top + (i // cols) * (h + CARD_GAP), w, h
            )
            for i in range(n)
        ]

    def resize(self, size: tuple[int, int]) -> None:
        self.layout(size)

    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type == pygame.KEYDOWN and event.key in (pygame.K_ESCAPE, pygame.K_F1):
            self.app.switch("draw")
            return
        for pen in self.pointer.handle(event, stamp, self.app.size):
            if pen.kind != "down":
                continue
            if self.close_rect.collidepoint(pen.x, pen.y):
                self.app.switch("draw")
                return
            for i, rect in enumerate(self.cards):
                if rect.collidepoint(pen.x, pen.y):
                    self.choose(i)
                    return

    def choose(self, index: int) -> None:
        """A card was pressed."""

    def draw(self, surface: pygame.Surface) -> None:
        if self.backdrop is not None and self.backdrop.get_size() == surface.get_size():
            surface.blit(self.backdrop, (0, 0))
        else:
            surface.fill(palette.LETTERBOX)
        pygame.draw.rect(
            surface, palette.LETTERBOX, (0, 0, surface.get_width(), self.close_rect.bottom + 12)
        )
        paint_button(
            surface,
            pygame.Rect(12, 12, self.close_rect.w, self.close_rect.h),
            self.icon,
            True,
            True,
        )
        paint_button(surface, self.close_rect, "close", False, True)
        for i, rect in enumerate(self.cards):
            pygame.draw.rect(surface, palette.PANEL, rect, border_radius=14)
            self.draw_card(surface, i, rect)
            pygame.draw.rect(surface, palette.PANEL_EDGE, rect, 3, border_radius=14)

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        """Paint card `index` inside rect."""


def caption(surface: pygame.Surface, rect: pygame.Rect, text: str) -> None:
    """Small words under a card's picture, for grown-ups."""
    label = get_font(22).render(text, True, palette.INK)
    surface.blit(label, label.get_rect(midbottom=(rect.centerx, rect.bottom - 6)))


def thumbnail(
    size: tuple[int, int], level: str, character: str, strokes: Sequence[Sequence[Sequence[float]]]
) -> pygame.Surface:
    """A small picture of a level with strokes on it."""
    scene = scene_for(level, character)
    scale = min(size[0] / scene.width, size[1] / scene.height)
    surface = pygame.Surface((max(1, int(scene.width * scale)), max(1, int(scene.height * scale))))
    draw_scene(surface, scene, scale)
    for stroke in strokes:
        draw_stroke(surface, stroke, scale, palette.INK, 6)
    return surface


class FileSheet(Sheet):
    """The sessions folder as picture cards; a file that will not load shows a sad face."""

    icon = "open"
    columns = 4
    entries: list = []  # until first entered (a resize may come before: laid out empty)

    def load(self) -> None:
        self.entries = list_sessions(self.app.sessions_dir, limit=12)
        self.pictures: list[pygame.Surface | None] = []
        for entry in self.entries:
            try:
                session = load_session(entry.path)
                self.pictures.append(
                    thumbnail((300, 170), session.level, session.character, session.strokes)
                )
            except Exception:  # noqa: BLE001 - whatever is wrong in a file: a sad card
                self.pictures.append(None)

    def count(self) -> int:
        return len(self.entries)

    def choose(self, index: int) -> None:
        self.app.switch("draw")
        self.app.open_file(self.entries[index].path)

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        if not self.entries:
            return
        picture = self.pictures[index]
        box = rect.inflate(-16, -40).move(0, -10)
        if picture is None:
            paint_button(
                surface, pygame.Rect(box.centerx - 44, box.centery - 44, 88, 88), "sad", False, True
            )
        else:
            scaled = pygame.transform.smoothscale(picture, fit(picture.get_size(), box.size))
            surface.blit(scaled, scaled.get_rect(center=box.center))
        caption(surface, rect, self.entries[index].path.stem[:28])


class LevelSheet(Sheet):
    """Every level in levels/, as a picture of its ground."""

    icon = "level"
    columns = 3
    levels: list[str] = []  # until first entered

    def load(self) -> None:
        self.levels = known_names(level_dirs())
        self.pictures = []
        for name in self.levels:
            try:
                self.pictures.append(
                    (thumbnail((400, 225), name, "default", ()), load_level(name).name)
                )
            except Exception:  # noqa: BLE001 - whatever is wrong in a file: an empty card
                self.pictures.append((None, name))

    def count(self) -> int:
        return len(self.levels)

    def choose(self, index: int) -> None:
        self.app.switch("draw")   # first: a level that cannot be used says so over the page
        self.app.draw_screen.choose_level(self.levels[index])

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        picture, title = self.pictures[index]
        box = rect.inflate(-16, -40).move(0, -10)
        if picture is not None:
            scaled = pygame.transform.smoothscale(picture, fit(picture.get_size(), box.size))
            surface.blit(scaled, scaled.get_rect(center=box.center))
        if self.levels[index] == self.app.screens["draw"].work.level:
            pygame.draw.rect(surface, palette.ORANGE, rect.inflate(6, 6), 6, border_radius=16)
        caption(surface, rect, title)


def fit(size: tuple[int, int], box: tuple[int, int]) -> tuple[int, int]:
    scale = min(box[0] / size[0], box[1] / size[1])
    return max(1, int(size[0] * scale)), max(1, int(size[1] * scale))
