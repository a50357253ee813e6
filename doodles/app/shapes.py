"""Small shapes drawn with pygame primitives: the doodles' markers and icon parts."""

from __future__ import annotations

import math

import pygame

from doodles.render.doodle import draw_marker, marker_points  # the doodles' markers: render's

__all__ = ["arc_points", "arrow_head", "draw_marker", "marker_points"]


def arrow_head(
    surface: pygame.Surface, colour, tip: tuple[float, float], angle_rad: float, size: float
) -> None:
    """A filled arrow head pointing along angle_rad (screen coordinates)."""
    back = angle_rad + math.pi
    left = (tip[0] + size * math.cos(back + 0.5), tip[1] + size * math.sin(back + 0.5))
    right = (tip[0] + size * math.cos(back - 0.5), tip[1] + size * math.sin(back - 0.5))
    pygame.draw.polygon(surface, colour, [tip, left, right])


def arc_points(
    centre: tuple[float, float], radius: float, start_rad: float, end_rad: float, n: int = 24
) -> list[tuple[float, float]]:
    """Points on a circular arc (screen coordinates, angles clockwise from +x)."""
    return [
        (
            centre[0] + radius * math.cos(start_rad + (end_rad - start_rad) * k / n),
            centre[1] + radius * math.sin(start_rad + (end_rad - start_rad) * k / n),
        )
        for k in range(n + 1)
    ]
