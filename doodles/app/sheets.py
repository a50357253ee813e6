"""Sheets over the drawing: the "?" cheat sheet, the file list and the level list.

Each is a screen that shows a still, dimmed picture of the drawing behind a grid of big
cards; a press on a card acts at once, the cross (or Escape) goes back. Buttons, cards and
words scale with the window (widgets.ui_scale). A paged sheet (Open: every session,
newest first) shows a page of cards at a time, with big arrows to turn the pages (also
the Left / Right and Page Up / Page Down keys); its pictures are made a page at a time.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import pygame

from doodles.character.model import Character
from doodles.errors import DataError
from doodles.io.character import read_character
from doodles.io.level import load_level
from doodles.io.names import known_names, level_dirs
from doodles.io.session import load_session
from doodles.motion.simulate import simulate_motions
from doodles.render.draw import draw_character, draw_scene, draw_stroke
from doodles.services.scene import scene_for
from doodles.world.scene import Scene

from . import palette
from .pointer import PointerInput
from .screen import Screen
from .store import list_sessions
from .widgets import get_font, paint_button, ui_scale

CARD_GAP = 14


class Sheet(Screen):
    """A grid of cards over a still of the drawing screen."""

    icon = "help"
    columns = 5
    rows = 3
    paged = False     # True: `columns x rows` cards a page, arrows to turn the pages
    animated = True   # False: only a touch changes it (the loop may sleep, app.py)

    def __init__(self, app) -> None:
        super().__init__(app)
        self.pointer = PointerInput()
        self.backdrop: pygame.Surface | None = None
        self.cards: list[pygame.Rect] = []
        self.close_rect = pygame.Rect(0, 0, 0, 0)
        self.prev_rect = pygame.Rect(0, 0, 0, 0)
        self.next_rect = pygame.Rect(0, 0, 0, 0)
        self.page = 0
        self.scale = 1.0

    def wake_in(self, now: float) -> float | None:
        return 0.0 if self.animated else None

    @property
    def per_page(self) -> int:
        return self.columns * self.rows if self.paged else max(1, self.count())

    @property
    def pages(self) -> int:
        return max(1, -(-self.count() // self.per_page))

    @property
    def first(self) -> int:
        """The index of the first card on the page shown."""
        return self.page * self.per_page if self.paged else 0

    def turn(self, by: int) -> None:
        page = max(0, min(self.pages - 1, self.page + by))
        if page != self.page:
            self.page = page
            self.show_page()

    def show_page(self) -> None:
        """The page changed: make what its cards show (a paged sheet's pictures)."""

    def enter(self, **options: object) -> None:
        self.pointer = PointerInput()
        self.backdrop = self.app.window.copy()
        dim = pygame.Surface(self.backdrop.get_size(), pygame.SRCALPHA)
        dim.fill((30, 34, 44, 170))
        self.backdrop.blit(dim, (0, 0))
        self.page = 0
        self.load()
        self.layout(self.app.size)
        self.show_page()

    def load(self) -> None:
        """Read what the cards show (on entering)."""

    def count(self) -> int:
        return 0

    def layout(self, size: tuple[int, int]) -> None:
        self.scale = scale = ui_scale(size)
        button = max(48, round(self.app.config.app.button_px * scale))
        margin = max(8, round(12 * scale))
        gap = max(8, round(CARD_GAP * scale))
        self.close_rect = pygame.Rect(size[0] - button - margin, margin, button, button)
        if self.paged and self.pages > 1:
            self.next_rect = self.close_rect.move(-(button + 3 * margin), 0)
            self.prev_rect = self.next_rect.move(-(button + margin), 0)
        else:
            self.prev_rect = self.next_rect = pygame.Rect(0, 0, 0, 0)
        top = button + 2 * margin
        self.page = min(self.page, self.pages - 1)
        n = max(1, min(self.per_page, self.count() - self.first))
        cols = self.columns
        rows = self.rows if self.paged else max(self.rows, (n + cols - 1) // cols)
        w = (size[0] - gap * (cols + 1)) // cols
        h = min(int(w * 0.78), (size[1] - top - gap * rows) // rows)
        self.cards = [
            pygame.Rect(gap + (i % cols) * (w + gap), top + (i // cols) * (h + gap), w, h)
            for i in range(n)
        ]

    def resize(self, size: tuple[int, int]) -> None:
        self.layout(size)

    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type == pygame.KEYDOWN and event.key in (pygame.K_ESCAPE, pygame.K_F1):
            self.app.switch("draw")
            return
        if event.type == pygame.KEYDOWN and self.paged:
            by = {pygame.K_LEFT: -1, pygame.K_PAGEUP: -1,
                  pygame.K_RIGHT: 1, pygame.K_PAGEDOWN: 1}.get(event.key, 0)
            if by:
                self.turn(by)
                return
        for pen in self.pointer.handle(event, stamp, self.app.size):
            if pen.kind != "down":
                continue
            if self.close_rect.collidepoint(pen.x, pen.y):
                self.app.switch("draw")
                return
            if self.prev_rect.collidepoint(pen.x, pen.y):
                self.turn(-1)
                return
            if self.next_rect.collidepoint(pen.x, pen.y):
                self.turn(1)
                return
            for i, rect in enumerate(self.cards):
                if rect.collidepoint(pen.x, pen.y) and self.first + i < self.count():
                    self.choose(self.first + i)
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
        margin = self.close_rect.y
        paint_button(
            surface,
            pygame.Rect(margin, margin, self.close_rect.w, self.close_rect.h),
            self.icon,
            True,
            True,
        )
        paint_button(surface, self.close_rect, "close", False, True)
        if self.prev_rect.w:
            paint_button(surface, self.prev_rect, "page_back", False, self.page > 0)
            paint_button(surface, self.next_rect, "page_on", False,
                         self.page < self.pages - 1)
            label = get_font(max(14, round(26 * self.scale))).render(
                f"{self.page + 1} / {self.pages}", True, palette.PANEL)
            surface.blit(label, label.get_rect(midright=(self.prev_rect.x - margin,
                                                         self.prev_rect.centery)))
        radius = max(6, round(14 * self.scale))
        edge = max(2, round(3 * self.scale))
        for i, rect in enumerate(self.cards):
            if self.first + i >= self.count():
                continue
            pygame.draw.rect(surface, palette.PANEL, rect, border_radius=radius)
            self.draw_card(surface, self.first + i, rect)
            pygame.draw.rect(surface, palette.PANEL_EDGE, rect, edge, border_radius=radius)

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        """Paint card `index` inside rect."""


def caption(surface: pygame.Surface, rect: pygame.Rect, text: str) -> None:
    """Small words under a card's picture, for grown-ups (sized to the card)."""
    size = max(14, min(90, rect.w // 13))
    label = get_font(size).render(text, True, palette.INK)
    if label.get_width() > rect.w - 8:
        label = pygame.transform.smoothscale(label, (rect.w - 8, label.get_height()))
    surface.blit(label, label.get_rect(midbottom=(rect.centerx, rect.bottom - size // 4)))


def thumbnail(
    size: tuple[int, int],
    level: str,
    character: str,
    strokes: Sequence[Sequence[Sequence[float]]],
    cast: Sequence[str] = (),
    three_d: bool = False,
    standing: dict | None = None,
) -> pygame.Surface:
    """A small picture of a level with strokes on it; with `cast`, those characters standing
    where the page starts them, and a "3D" badge for a 3D page. Pages that differ only by
    their character or their mode looked the same on the open sheet (issue 16's third
    outside review: six autosaves, all alike). `standing` keeps the figures worked out
    (a sheet's page of cards: each character read and stood once)."""
    scene = scene_for(level, character)
    scale = min(size[0] / scene.width, size[1] / scene.height)
    surface = pygame.Surface((max(1, int(scene.width * scale)), max(1, int(scene.height * scale))))
    draw_scene(surface, scene, scale)
    if cast:
        starts = load_level(level).cast_starts(len(cast))
        figures = {} if standing is None else standing
        for name, x in zip(cast, starts, strict=False):
            key = (name, level, x)
            if key not in figures:
                figures[key] = stood(name, dataclasses.replace(scene, start_x=x))
            if figures[key] is not None:
                figure, joints = figures[key]
                draw_character(surface, joints, figure, scale)
    for stroke in strokes:
        draw_stroke(surface, stroke, scale, palette.INK, 6)
    if three_d:
        badge = get_font(max(12, surface.get_height() // 5)).render("3D", True, palette.PANEL)
        box = badge.get_rect(topright=(surface.get_width() - 6, 6)).inflate(10, 2)
        pygame.draw.rect(surface, palette.INK, box, border_radius=box.h // 3)
        surface.blit(badge, badge.get_rect(center=box.center))
    return surface


def stood(name: str, scene: Scene) -> tuple[Character, dict] | None:
    """Character `name` and its joints standing at the scene's start (None when it cannot
    be read: the picture still shows the page)."""
    try:
        character = read_character(name)
    except DataError:
        return None
    (frame,) = simulate_motions([], character, scene)
    return character, frame.joints


class FileSheet(Sheet):
    """Every session in the sessions folder, newest first, as picture cards a page at a
    time; a file that will not load shows a sad face."""

    icon = "open"
    columns = 4
    paged = True
    animated = False
    entries: list = []  # until first entered (a resize may come before: laid out empty)

    def load(self) -> None:
        self.entries = list_sessions(self.app.sessions_dir, limit=None)
        self.pictures: dict[int, pygame.Surface | None] = {}
        self.standing: dict = {}   # the figures on the cards, read once while it is up

    def picture_size(self) -> tuple[int, int]:
        """A card's picture at the size it is shown (sharp on a big window too)."""
        if not self.cards:
            return (300, 170)
        card = self.cards[0]
        return max(60, card.w - 16), max(40, card.h - card.w // 7)

    def show_page(self) -> None:
        """The pictures of the page's files (each file read once while the sheet is up)."""
        for index in range(self.first, min(self.count(), self.first + self.per_page)):
            if index in self.pictures:
                continue
            try:
                session = load_session(self.entries[index].path)
                self.pictures[index] = thumbnail(
                    self.picture_size(), session.level, session.character, session.strokes,
                    session.cast, session.mode == "3d", self.standing)
            except Exception:  # noqa: BLE001 - whatever is wrong in a file: a sad card
                self.pictures[index] = None

    def count(self) -> int:
        return len(self.entries)

    def choose(self, index: int) -> None:
        self.app.switch("draw")
        self.app.open_file(self.entries[index].path)

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        if not self.entries:
            return
        picture = self.pictures.get(index)
        box = rect.inflate(-16, -rect.w // 7).move(0, -rect.w // 28)
        if picture is None:
            side = max(24, min(box.w, box.h, round(88 * self.scale)))
            paint_button(surface, pygame.Rect(0, 0, side, side).move(
                box.centerx - side // 2, box.centery - side // 2), "sad", False, True)
        else:
            scaled = pygame.transform.smoothscale(picture, fit(picture.get_size(), box.size))
            surface.blit(scaled, scaled.get_rect(center=box.center))
        caption(surface, rect, self.entries[index].path.stem[:28])


class LevelSheet(Sheet):
    """Every level in levels/, as a picture of its ground."""

    icon = "level"
    columns = 3
    animated = False
    levels: list[str] = []  # until first entered

    def load(self) -> None:
        self.levels = known_names(level_dirs())
        self.pictures: list[tuple[pygame.Surface | None, str]] = []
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
        if self.levels[index] == self.app.draw_screen.work.level:
            pygame.draw.rect(surface, palette.ORANGE, rect.inflate(6, 6), 6, border_radius=16)
        caption(surface, rect, title)


def fit(size: tuple[int, int], box: tuple[int, int]) -> tuple[int, int]:
    scale = min(box[0] / size[0], box[1] / size[1])
    return max(1, int(size[0] * scale)), max(1, int(size[1] * scale))
