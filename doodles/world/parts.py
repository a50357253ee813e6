"""What a level holds besides its ground: the colours, the props and the goal.

Types only, below the scene that carries them (doodles/world/scene.py) and everything
that draws or checks them (render/props.py, world/goals.py, app/cheer.py); the level
file's reader checks them (doodles/io/level_parts.py, levels/README.md).
"""

from __future__ import annotations

from dataclasses import dataclass

Colour = tuple[int, int, int]
SKY = (236, 244, 252)
GROUND_COLOUR = (120, 170, 90)


@dataclass(frozen=True)
class Prop:
    """A thing drawn in the scene. x is its middle; a box is also solid ground."""

    kind: str
    x: float
    y: float = 0.0          # clouds only: the middle's height (screen px)
    size: float = 1.0       # tree, cloud, flag: 1 is the usual size
    width: float = 0.0      # puddle, box (px)
    height: float = 0.0     # box (px)

    @property
    def span(self) -> tuple[float, float]:
        return self.x - self.width / 2, self.x + self.width / 2


@dataclass(frozen=True)
class Goal:
    """What to do in the level: reach x, jump over from_x..to_x, flip onto from_x..to_x."""

    kind: str
    x: float = 0.0
    from_x: float = 0.0
    to_x: float = 0.0
    loops: int = 1
