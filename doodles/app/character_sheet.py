"""The character list: draw a new character, or pick one of those in characters/.

The first card (a figure and a pencil) opens the character screen; every other card shows
that character standing, drawn as it will move (its own strokes for a drawn one).

Two buttons beside the sheet's own say what a card does (issue 18): "replace" (two
arrows round a figure: the character on the page, or in a scene of several the one the
newest stroke drove, becomes this one) and "add" (a second figure and a plus: this one
joins the scene, up to four, in 2D). A drawn new character is added too in "add".
"""

from __future__ import annotations

import pygame

from doodles.io.character import read_character as load_character
from doodles.io.names import character_dirs, known_names
from doodles.motion.simulate import simulate_motions
from doodles.render.draw import draw_character
from doodles.services.scene import scene_for

from .sheets import Sheet, caption
from .widgets import paint_button

REPLACE, ADD = "replace", "add"
NO_ROOM = "A scene holds four characters at most, in 2D."


class CharacterSheet(Sheet):
    """Card 0: draw a new character; then one card per character file."""

    name = "characters"
    icon = "character"
    columns = 4
    animated = False
    names: list[str] = []  # until first entered (a resize may come before: laid out empty)
    mode = REPLACE         # what a card does; "add" only while there is room (2D, < 4)

    def layout(self, size: tuple[int, int]) -> None:
        super().layout(size)
        side, margin = self.close_rect.w, self.close_rect.y
        self.replace_rect = pygame.Rect(margin + side + 3 * margin, margin, side, side)
        self.add_rect = self.replace_rect.move(side + margin, 0)

    def enter(self, **options: object) -> None:
        self.mode = REPLACE
        super().enter(**options)

    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type in (pygame.MOUSEBUTTONDOWN, pygame.FINGERDOWN):
            x, y = self._where(event)
            if self.replace_rect.collidepoint(x, y):
                self.mode = REPLACE
                return
            if self.add_rect.collidepoint(x, y):
                if self.app.draw_screen.can_add():
                    self.mode = ADD
                else:
                    self.app.toast.show("sad", NO_ROOM, self.app.now)
                return
        super().handle(event, stamp)

    def _where(self, event: pygame.event.Event) -> tuple[float, float]:
        if event.type == pygame.FINGERDOWN:
            return event.x * self.app.size[0], event.y * self.app.size[1]
        return event.pos

    def load(self) -> None:
        self.names = known_names(character_dirs())
        self.pictures: list[pygame.Surface | None] = []
        for name in self.names:
            try:
                self.pictures.append(standing_picture(name))
            except Exception:  # noqa: BLE001 - a broken file, whatever is wrong: an empty card
                self.pictures.append(None)

    def count(self) -> int:
        return len(self.names) + 1

    def choose(self, index: int) -> None:
        if index == 0:
            self.app.switch("character")
            return
        self.app.switch("draw")   # first: a character that cannot be used says so over the page
        if self.mode == ADD:
            self.app.draw_screen.add_character(self.names[index - 1])
        else:
            self.app.draw_screen.choose_character(self.names[index - 1])

    def draw(self, surface: pygame.Surface) -> None:
        super().draw(surface)
        room = self.app.draw_screen.can_add()
        paint_button(surface, self.replace_rect, "replace_character", self.mode == REPLACE, True)
        paint_button(surface, self.add_rect, "add_character", self.mode == ADD, room)

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        box = rect.inflate(-16, -40).move(0, -10)
        if index == 0:
            side = min(box.w, box.h, 120)
            paint_button(surface, pygame.Rect(0, 0, side, side).move(
                box.centerx - side // 2, box.centery - side // 2), "character", False, True)
            return
        picture = self.pictures[index - 1]
        if picture is not None:
            scale = min(box.w / picture.get_width(), box.h / picture.get_height(), 1.0)
            size = (max(1, int(picture.get_width() * scale)),
                    max(1, int(picture.get_height() * scale)))
            scaled = pygame.transform.smoothscale(picture, size)
            surface.blit(scaled, scaled.get_rect(center=box.center))
        if self.names[index - 1] in getattr(self.app.draw_screen.work, "cast",
                                            (self.app.draw_screen.work.character_name,)):
            pygame.draw.rect(surface, (230, 159, 0), rect.inflate(6, 6), 6, border_radius=16)
        caption(surface, rect, self.names[index - 1])


def standing_picture(name: str) -> pygame.Surface:
    """The character standing, cut out around its figure on a transparent surface."""
    character = load_character(name)
    scene = scene_for("default", name)
    (frame,) = simulate_motions([], character, scene)
    xs = [p[0] for p in frame.joints.values()]
    ys = [p[1] for p in frame.joints.values()]
    margin = 80                 # drawn heads and hands reach past the joints
    left, top = min(xs) - margin, min(ys) - margin
    width, height = int(max(xs) - left + margin), int(max(ys) - top + margin)
    surface = pygame.Surface((max(1, width), max(1, height)), pygame.SRCALPHA)
    shifted = {k: (x - left, y - top) for k, (x, y) in frame.joints.items()}
    draw_character(surface, shifted, character)
    return surface
