"""The scene the analyser and the synthesis need: size, ground and the two thresholds.

jump_threshold is a height above the ground, max_step_length a horizontal distance (thesis
4.3.1, Figure 4.7); both come from the character's legs. Screen pixels, y down.
"""

from __future__ import annotations

from bisect import bisect_right
from dataclasses import dataclass


@dataclass(frozen=True)
class Scene:
    width: int
    height: int
    ground: tuple[tuple[float, float], ...]   # polyline, screen px, x increasing
    start_x: float
    jump_threshold: float
    max_step_length: float

    def ground_at(self, x: float) -> float:
        """Screen y of the ground under x (clamped to the profile's ends)."""
        pts = self.ground
        if x <= pts[0][0]:
            return pts[0][1]
        if x >= pts[-1][0]:
            return pts[-1][1]
        i = bisect_right([p[0] for p in pts], x) - 1
        (xa, ya), (xb, yb) = pts[i], pts[i + 1]
        if xb == xa:
            return min(ya, yb)
        return ya + (yb - ya) * (x - xa) / (xb - xa)

    @property
    def ground_y(self) -> float:
        return self.ground_at(self.start_x)

    def to_json(self) -> dict:
        return {"width": self.width, "height": self.height, "ground_y": self.ground_y,
                "start_x": self.start_x, "jump_threshold": round(self.jump_threshold, 3),
                "max_step_length": round(self.max_step_length, 3)}


def flat_scene(width: int = 1280, height: int = 720, ground_y: float = 620.0,
               start_x: float = 200.0, jump_threshold: float = 84.0,
               max_step_length: float = 128.5) -> Scene:
    """A flat scene for tests and tools that do not read a level."""
    return Scene(width, height, ((0.0, ground_y), (float(width), ground_y)), start_x,
                 jump_threshold, max_step_length)
