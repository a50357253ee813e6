"""The scene the analyser and the synthesis need: size, ground and the two thresholds.

jump_threshold is a height above the ground, max_step_length a horizontal distance (thesis
4.3.1, Figure 4.7); both come from the character's legs. Screen pixels, y down. The
ground is the level's solid ground (boxes included, doodles/world/ground.py); the
colours, props and goal are only drawn and checked, never analysed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from doodles.world.ground import height_at, heights_at
from doodles.world.parts import GROUND_COLOUR, SKY, Colour, Goal, Prop


@dataclass(frozen=True)
class Scene:
    width: int
    height: int
    ground: tuple[tuple[float, float], ...]   # polyline, screen px, x increasing
    start_x: float
    jump_threshold: float
    max_step_length: float
    sky: Colour = SKY
    ground_colour: Colour = GROUND_COLOUR
    props: tuple[Prop, ...] = ()
    goal: Goal | None = None

    def ground_at(self, x: float) -> float:
        """Screen y of the ground under x (clamped to the profile's ends)."""
        return height_at(self.ground, x)

    def grounds_at(self, xs: np.ndarray) -> np.ndarray:
        """ground_at for every x of xs at once (the same numbers)."""
        return heights_at(self.ground, xs)

    @property
    def ground_y(self) -> float:
        return self.ground_at(self.start_x)

    def to_json(self) -> dict:
        return {"width": self.width, "height": self.height, "ground_y": self.ground_y,
                "start_x": self.start_x, "jump_threshold": round(self.jump_threshold, 3),
                "max_step_length": round(self.max_step_length, 3),
                "ground": [[round(x, 3), round(y, 3)] for x, y in self.ground]}


def flat_scene(width: int = 1280, height: int = 720, ground_y: float = 620.0,
               start_x: float = 200.0, jump_threshold: float = 84.0,
               max_step_length: float = 128.5) -> Scene:
    """A flat scene for tests and tools that do not read a level."""
    return Scene(width, height, ((0.0, ground_y), (float(width), ground_y)), start_x,
                 jump_threshold, max_step_length)
