"""The "?" cheat sheet: every doodle and the move it makes, animated, no reading needed.

Each card draws its doodle as a pen would (in the doodle's colour, with its marker shape)
while the little character performs the move, then holds the picture and starts again.
The samples are simulated once, the first time the sheet opens.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.motion.simulate import Frame
from doodles.render.draw import draw_character

from . import palette
from .samples import GROUND_Y, Sample, all_samples, card_scale, frames_of
from .shapes import draw_marker
from .sheets import Sheet, caption

if TYPE_CHECKING:                 # the drawing page's type, for the checker only
    from .draw_screen import DrawScreen

HOLD_S = 1.3  # the finished picture stays this long before the card starts again
FPS = 30.0
CARD_SPAN = (360.0, 340.0)  # local scene width and height a card shows


class HelpSheet(Sheet):
    icon = "help"
    columns = 5

    def __init__(self, app) -> None:
        super().__init__(app)
        self.samples: list[Sample] = []
        self.frames: list[list[Frame]] = []
        self.posed_for: Character | None = None     # the character the frames are of
        self.size = 1.0                             # its doodles' size (samples.card_scale)
        self.t = 0.0

    def load(self) -> None:
        character = self._character()
        if not self.samples or character is not self.posed_for:
            # posed again for another character: its own bones, not the last one's poses
            # drawn with its strokes
            self.posed_for = character
            self.size = card_scale(character)       # the doodles drawn for its legs
            self.samples = all_samples(scale=self.size)
            self.frames = [frames_of(s, character, FPS) for s in self.samples]
            self.reach = [self._reach(s, f, character) for s, f in zip(self.samples, self.frames)]
        self.t = 0.0

    @staticmethod
    def _reach(sample: Sample, frames: list[Frame], character: Character
               ) -> tuple[float, float, float, float]:
        """The doodle's middle x, and how far the doodle and the character (its head's
        circle and a line's width around every joint, in every frame) reach left and right
        of it and above the ground (local px)."""
        xs = np.concatenate([p[1][:, 0] for p in sample.parts])
        mid_x = (float(xs.min()) + float(xs.max())) / 2
        pts = np.array([[p for p in f.joints.values()] for f in frames]).reshape(-1, 2)
        head = character.skeleton.length("head") * float(character.drawing["head_radius_ratio"])
        edge = 2.0 * head + float(character.drawing["width_px"])
        left = max(mid_x - float(xs.min()), mid_x - float(pts[:, 0].min()) + edge)
        right = max(float(xs.max()) - mid_x, float(pts[:, 0].max()) - mid_x + edge)
        ys = np.concatenate([p[1][:, 1] for p in sample.parts])
        up = max(GROUND_Y - float(ys.min()), GROUND_Y - float(pts[:, 1].min()) + edge)
        return mid_x, left, right, up

    def placement(self, index: int, rect: pygame.Rect) -> tuple[float, tuple[float, float]]:
        """A card's scale and where its local (0, 0) goes: CARD_SPAN (for the default
        character's size) around the doodle, more when the character reaches past it (a
        big-headed or tall one leaping or flipping went off the card's top and sides)."""
        mid_x, left, right, up = self.reach[index]
        width = max(CARD_SPAN[0] * self.size, 2.0 * max(left, right))
        height = max(CARD_SPAN[1] * self.size, up + 40.0 * self.size)
        scale = min(rect.w / width, (rect.h - 24) / height)
        return scale, (rect.centerx - mid_x * scale, rect.y + 8 - (GROUND_Y - height + 20) * scale)

    def _character(self) -> Character:
        """The character on the drawing page: the cards show the child's own."""
        return cast("DrawScreen", self.app.screens["draw"]).work.character

    def count(self) -> int:
        return len(self.samples)

    def update(self, dt: float) -> None:
        self.t += dt

    def choose(self, index: int) -> None:
        self.t = 0.0  # a tap starts every card again

    def draw_card(self, surface: pygame.Surface, index: int, rect: pygame.Rect) -> None:
        sample, frames = self.samples[index], self.frames[index]
        scale, origin = self.placement(index, rect)

        def px(x: float, y: float) -> tuple[int, int]:
            return int(origin[0] + x * scale), int(origin[1] + y * scale)

        ground_y = px(0, GROUND_Y)[1]
        pygame.draw.line(
            surface, (70, 120, 50), (rect.x + 6, ground_y), (rect.right - 6, ground_y), 3
        )
        period = sample.duration_s + HOLD_S
        t = self.t % period
        for kind, pts in sample.parts:
            self._doodle(surface, kind, pts, t, px, scale)
        k = min(len(frames) - 1, int(t * FPS))
        dx, dy = (origin[0] - rect.x) / scale, (origin[1] - rect.y) / scale
        joints = {name: (x + dx, y + dy) for name, (x, y) in frames[k].joints.items()}
        draw_character(surface.subsurface(rect), joints, self._character(), scale)
        caption(surface, rect, sample.move)

    @staticmethod
    def _doodle(surface, kind, pts, t, px, scale) -> None:
        shown = pts[pts[:, 2] <= t]
        if len(shown) < 2:
            return
        style = palette.style_for(kind)
        line = [px(x, y) for x, y, _ in shown]
        pygame.draw.lines(surface, style.colour, False, line, max(3, int(9 * scale)))
        for i in range(len(line) // 4, len(line), max(1, len(pts) // 3)):
            draw_marker(surface, style.marker, line[i], max(4, 9 * scale), style.colour)
