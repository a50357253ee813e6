"""The character list: draw a new character, or pick one of those in characters/.

The first card (a figure and a pencil) opens the character screen; every other card shows
that character standing, drawn as it will move (its own strokes for a drawn one).
"""

from __future__ import annotations

import pygame

from doodles.character.model import load as load_character
from doodles.io.names import character_dirs, known_names
from doodles.motion.simulate import simulate_motions
from doodles.render.draw import draw_character
from doodles.world.build import scene_for

from .sheets import Sheet, caption
from .widgets import paint_button


class CharacterSheet(Sheet):
    """Card 0: draw a new character; then one card per character file."""

    name = "characters"
    icon = "character"
    columns = 4
    animated = False
    names: list[str] = []  # until first entered (a resize may come before: laid out empty)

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
        self.app.draw_screen.choose_character(self.names[index - 1])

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
        if self.names[index - 1] == self.app.draw_screen.work.character_name:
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
