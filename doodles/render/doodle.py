"""The doodle as the child sees it, for the app and the exports alike (issues 4, 16, 18).

Each recognised doodle is a thick line in its Okabe-Ito colour AND a marker shape repeated
along it (Okabe & Ito, "Color Universal Design", 2008: the colours stay distinct for the
common colour-vision deficiencies, and the shape says the same thing again for anyone who
cannot tell two colours apart); the rest of the stroke is plain dark ink. A line doodle
(drawn along the ground) has a white edge so it shows against the ground's own edge line.
A scene of several characters rings each one's feet and tags it with its number and name,
in its colour. The app paints these through its view (doodles/app/canvas.py, stage.py);
the GIF and MP4 painter (doodles/render/frames.py) at the export's scale. Every colour
drawn here is in doodle_colours(), so the GIF's fixed palette holds them all.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pygame

from doodles.config import default_config

Colour = tuple[int, int, int]

# Okabe-Ito
ORANGE: Colour = (230, 159, 0)
SKY_BLUE: Colour = (86, 180, 233)
BLUISH_GREEN: Colour = (0, 158, 115)
YELLOW: Colour = (240, 228, 66)
BLUE: Colour = (0, 114, 178)
VERMILLION: Colour = (213, 94, 0)
REDDISH_PURPLE: Colour = (204, 121, 167)
BLACK: Colour = (0, 0, 0)
WHITE: Colour = (255, 255, 255)
DOODLE_INK: Colour = (60, 60, 72)   # the stroke before a doodle is recognised in it
TAG_EDGE: Colour = (90, 96, 110)

EDGED = ("line",)          # doodles along the ground: drawn with a white edge


@dataclass(frozen=True)
class GestureStyle:
    """How one kind of doodle is shown: its colour and the marker repeated along it."""

    colour: Colour
    marker: str  # circle, triangle, triangle_down, diamond, square, bar


GESTURE_STYLES: dict[str, GestureStyle] = {
    "arc": GestureStyle(BLUE, "circle"),
    "up-loop": GestureStyle(VERMILLION, "triangle"),
    "down-loop": GestureStyle(REDDISH_PURPLE, "triangle_down"),
    "spike": GestureStyle(ORANGE, "diamond"),
    "hat": GestureStyle(BLUISH_GREEN, "square"),
    "line": GestureStyle(SKY_BLUE, "bar"),
}

# Who is who in a scene of several characters: a ring at the feet and a tag with the name
CAST_COLOURS: tuple[Colour, ...] = (ORANGE, SKY_BLUE, BLUISH_GREEN, REDDISH_PURPLE)


def style_for(kind: str) -> GestureStyle:
    """The style of a gesture kind; an unknown kind (a later gesture) gets black circles."""
    return GESTURE_STYLES.get(kind, GestureStyle(BLACK, "circle"))


def doodle_colours() -> list[Colour]:
    """Every colour the doodle, the rings and the tags are drawn in."""
    colours = [DOODLE_INK, WHITE, BLACK, TAG_EDGE, *CAST_COLOURS,
               *(s.colour for s in GESTURE_STYLES.values())]
    return list(dict.fromkeys(colours))


# --- markers ------------------------------------------------------------------------------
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


def draw_marker(surface: pygame.Surface, shape: str, centre: tuple[int, int], size: float,
                colour: Colour) -> None:
    """A white marker outlined in the doodle's colour, so the shape reads on the line."""
    edge = max(2, int(size * 0.35))
    if shape == "circle":
        pygame.draw.circle(surface, WHITE, centre, int(size))
        pygame.draw.circle(surface, colour, centre, int(size), edge)
        return
    if shape == "bar":
        rect = pygame.Rect(0, 0, int(size * 2.2), int(size * 1.1))
        rect.center = centre
        pygame.draw.rect(surface, WHITE, rect, border_radius=2)
        pygame.draw.rect(surface, colour, rect, edge, border_radius=2)
        return
    pts = marker_points(shape, centre, size * 1.15)
    pygame.draw.polygon(surface, WHITE, pts)
    pygame.draw.polygon(surface, colour, pts, edge)


def marker_indices(points: np.ndarray, spacing_px: float) -> list[int]:
    """Indices of points every spacing_px of pen path, starting half a spacing in.

    Point i carries a marker when a mark (half a spacing in, then every spacing) falls on
    the pen path between point i-1 and point i: at most one per point, so the work and the
    memory follow the points, not the path's length (a point at x = 1e9 is one marker, not
    thirty million).
    """
    if len(points) < 2:
        return [0] if len(points) else []
    with np.errstate(invalid="ignore", over="ignore"):
        steps = np.hypot(np.diff(points[:, 0]), np.diff(points[:, 1]))
        steps = np.nan_to_num(steps, nan=0.0, posinf=np.inf)
        along = np.concatenate(([0.0], np.cumsum(steps)))
        if along[-1] < spacing_px * 0.5:
            return [len(points) // 2]
        # marks passed up to each point (a float: the count may exceed any int)
        passed = np.floor((along - spacing_px * 0.5) / spacing_px) + 1.0
    passed = np.maximum(passed, 0.0)
    if np.isfinite(along[-1]) and (along[-1] - spacing_px * 0.5) % spacing_px == 0.0:
        passed[-1] -= 1.0  # a mark exactly at the end of the path is not drawn
    return (np.flatnonzero(passed[1:] > passed[:-1]) + 1).tolist()


# --- lines --------------------------------------------------------------------------------
def polyline(surface: pygame.Surface, pts: Sequence[tuple[int, int]], colour: Colour,
             width: int) -> None:
    """A line through pts with round joins and ends (one point: a dot)."""
    if len(pts) == 1:
        pygame.draw.circle(surface, colour, pts[0], max(1, width // 2))
        return
    if len(pts) >= 2:
        pygame.draw.lines(surface, colour, False, pts, width)
        radius = max(1, width // 2)
        for p in pts[::2]:  # round joins: lines() leaves notches
            pygame.draw.circle(surface, colour, p, radius)
        pygame.draw.circle(surface, colour, pts[-1], radius)


def paint_gesture(surface: pygame.Surface, pts: Sequence[tuple[int, int]], part: np.ndarray,
                  kind: str, width: int, spacing_px: float) -> None:
    """One recognised doodle: `pts` its points on the surface, `part` the same points in
    scene px (where the markers fall along the pen's path)."""
    style = style_for(kind)
    if kind in EDGED:
        polyline(surface, pts, WHITE, width + max(2, width * 2 // 3))
    polyline(surface, pts, style.colour, width)
    size = max(1, int(round(width * 0.95)))
    for i in marker_indices(part, spacing_px):
        draw_marker(surface, style.marker, pts[i], size, style.colour)


def draw_doodle(surface: pygame.Surface, points: Sequence[Sequence[float]],
                gestures: Sequence, scale: float = 1.0) -> None:
    """A stroke as the app shows it: plain ink, each of its doodles (gestures: start, end
    point indices and kind) in its colour with its marker."""
    arr = np.asarray(points, dtype=float).reshape(-1, 3)[:, :2] if len(points) else \
        np.zeros((0, 2))
    if not len(arr):
        return
    with np.errstate(invalid="ignore", over="ignore"):
        px = np.rint(np.clip(np.nan_to_num(arr * scale), -(1 << 20), 1 << 20)).astype(int)
    pts = list(map(tuple, px.tolist()))
    params = default_config().app     # the app's sizes: the same doodle in the film
    polyline(surface, pts, DOODLE_INK, max(1, int(round(params.ink_width_px * scale))))
    for gesture in gestures:
        lo, hi = max(0, gesture.start), min(len(pts) - 1, gesture.end)
        if hi > lo:
            paint_gesture(surface, pts[lo:hi + 1], arr[lo:hi + 1], gesture.kind,
                          max(1, int(round(params.gesture_width_px * scale))),
                          params.marker_spacing_px)


# --- who is who ---------------------------------------------------------------------------
def draw_ring(surface: pygame.Surface, feet: Sequence[float], colour: Colour,
              scale: float) -> None:
    """A flat ring on the ground round a character's feet, in its colour."""
    rect = pygame.Rect(0, 0, max(4, round(70.0 * scale)), max(2, round(18.0 * scale)))
    rect.center = (round(feet[0] * scale), round(feet[1] * scale))
    pygame.draw.ellipse(surface, colour, rect, max(2, round(4 * scale)))


def draw_tag(surface: pygame.Surface, joints: Mapping[str, Sequence[float]], text: str,
             colour: Colour, scale: float, font: pygame.font.Font,
             smooth: bool = True) -> None:
    """A name tag over the character's head: white words on its colour (smooth: the
    words anti-aliased; a GIF's fixed palette takes them plain)."""
    top = min(p[1] for p in joints.values())
    x = sum(p[0] for p in joints.values()) / len(joints)
    label = font.render(text, smooth, WHITE)
    pad = max(3, round(6 * scale))
    rect = label.get_rect().inflate(2 * pad, pad)
    rect.midbottom = (round(x * scale), round((top - 34) * scale))
    radius = max(3, rect.h // 3)
    pygame.draw.rect(surface, colour, rect, border_radius=radius)
    pygame.draw.rect(surface, TAG_EDGE, rect, max(1, round(2 * scale)), border_radius=radius)
    surface.blit(label, label.get_rect(center=rect.center))


def feet_of(joints: Mapping[str, Sequence[float]]) -> tuple[float, float]:
    """Where a figure's feet are (scene px, y down): between the ankles, on the lowest toe."""
    x = (joints["ankle_l"][0] + joints["ankle_r"][0]) / 2.0
    y = max(joints["toe_l"][1], joints["toe_r"][1], joints["heel_l"][1])
    return float(x), float(y)
