"""Small shapes drawn with pygame primitives: the doodles' markers and icon parts."""

from __future__ import annotations

import math

import pygame

from . import palette


def marker_points(shape: str, centre: tuple[int, int], size: float) -> list[tuple[float, float]]:
    """Corners of a polygon marker (triangle, triangle_down, diamond, square) of radius size."""
    cx, cy = centre
    r = float(size)
    if shape == "triangle":
        return [(cx, cy - r), (cx + r * 0.95, cy + r * 0.7), (cx - r * 0.95, cy + r * 0.7)]
    if shape == "triangle_down":
        return [(cx, cy + r), (cx + r * 0.95, cy - r * 0.7), (cx - r * 0.95, cy - r * 0.7)]
    if shape == "diamond":
        return [(cx, cy - r * 1.1), (cx + r * 0.8, cy), (cx, cy + r * 1.1), (cx - r * 0.8, cy)]
    q = r * 0.8
    return [(cx - q, cy - q), (cx + q, cy - q), (cx + q, cy + q), (cx - q, cy + q)]


def draw_marker(
    surface: pygame.Surface,
    shape: str,
    centre: tuple[int, int],
    size: float,
    colour: palette.Colour,
) -> None:
    """A white marker outlined in the doodle's colour, so the shape reads on the line."""
    edge = max(2, int(size * 0.35))
    if shape == "circle":
        pygame.draw.circle(surface, palette.WHITE, centre, int(size))
        pygame.draw.circle(surface, colour, centre, int(size), edge)
        return
    if shape == "bar":
        rect = pygame.Rect(0, 0, int(size * 2.2), int(size * 1.1))
        rect.center = centre
        pygame.draw.rect(surface, palette.WHITE, rect, border_radius=2)
        pygame.draw.rect(surface, colour, rect, edge, border_radius=2)
        return
    pts = marker_points(shape, centre, size * 1.15)
    pygame.draw.polygon(surface, palette.WHITE, pts)
    pygame.draw.polygon(surface, colour, pts, edge)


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
