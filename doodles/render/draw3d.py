"""Drawing the 3D mode with pygame (issue 6 item 3; SPEC section 7).

World: metres, y up, the ground is y = 0 (doodles/world/camera.py); every world point
reaches the screen through Camera.project (here vectorised as `project_many`, the same
formula). Drawn in this order: sky, the ground below the horizon with a 1 m grid in
perspective, the doodle's 3D path, the character's shadow (its bones flattened straight
down onto the ground), then its bones depth-sorted, far first, thinner with distance, the
limbs of the side turned away from the eye in the far colour (as 2D draws its far
limbs), and the head. Segments that reach behind the eye are clipped at NEAR_M.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.world.camera import Camera

SKY = (236, 244, 252)
GROUND = (196, 222, 176)
GRID = (150, 186, 132)
GRID_AXIS = (110, 150, 96)
SHADOW = (150, 168, 140)
PATH = (230, 90, 60)
NEAR_M = 0.15                 # clip plane in front of the eye (m)
GRID_HALF_M = 30              # the grid spans -30..30 m in x and z
GRID_STEP_M = 1.0

# The 3D character's bones (SPEC section 6: the extra hip and shoulder links).
BONES_3D = (
    ("pelvis", "belly"), ("belly", "chest"), ("chest", "neck"),
    ("pelvis", "hip_l"), ("hip_l", "knee_l"), ("knee_l", "ankle_l"), ("ankle_l", "heel_l"),
    ("heel_l", "toe_l"),
    ("pelvis", "hip_r"), ("hip_r", "knee_r"), ("knee_r", "ankle_r"), ("ankle_r", "heel_r"),
    ("heel_r", "toe_r"),
    ("neck", "shoulder_l"), ("shoulder_l", "elbow_l"), ("elbow_l", "hand_l"),
    ("neck", "shoulder_r"), ("shoulder_r", "elbow_r"), ("elbow_r", "hand_r"),
)


def project_many(camera: Camera, points: np.ndarray) -> np.ndarray:
    """World points (n x 3) -> (n x 3) screen x, screen y, depth: Camera.project, batched."""
    right, up, forward = camera.basis()
    rel = np.asarray(points, dtype=float).reshape(-1, 3) - np.asarray(camera.eye, dtype=float)
    depth = rel @ forward
    d = np.where(np.abs(depth) > 1e-9, depth, 1e-9)
    f = camera.focal_px
    return np.column_stack((camera.width / 2.0 + f * (rel @ right) / d,
                            camera.height / 2.0 - f * (rel @ up) / d, depth))


def clip_segments(camera: Camera, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segments a[i]-b[i] (world) cut to the part in front of the NEAR_M plane."""
    forward = camera.basis()[2]
    eye = np.asarray(camera.eye, dtype=float)
    da, db = (a - eye) @ forward, (b - eye) @ forward
    keep = (da > NEAR_M) | (db > NEAR_M)
    a, b, da, db = a[keep], b[keep], da[keep], db[keep]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip((NEAR_M - da) / (db - da), 0.0, 1.0)[:, None]
    cut = a + (b - a) * t
    a = np.where((da <= NEAR_M)[:, None], cut, a)
    b = np.where((db <= NEAR_M)[:, None], cut, b)
    return a, b


def horizon_y(camera: Camera) -> float | None:
    """Screen y of the horizon (y up cameras), None when it is not level on the screen."""
    right, up, forward = camera.basis()
    flat = np.array([forward[0], 0.0, forward[2]])
    n = float(np.linalg.norm(flat))
    if n < 1e-6 or abs(right[1]) > 1e-6:
        return None
    flat /= n
    dz = float(flat @ forward)
    return camera.height / 2.0 - camera.focal_px * float(flat @ up) / dz


def _grid_segments() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    ticks = np.arange(-GRID_HALF_M, GRID_HALF_M + 1e-9, GRID_STEP_M)
    n = len(ticks)
    lo, hi = np.full(n, -GRID_HALF_M, float), np.full(n, GRID_HALF_M, float)
    zeros = np.zeros(n)
    a = np.concatenate([np.column_stack((ticks, zeros, lo)), np.column_stack((lo, zeros, ticks))])
    b = np.concatenate([np.column_stack((ticks, zeros, hi)), np.column_stack((hi, zeros, ticks))])
    axis = np.concatenate([np.abs(ticks) < 1e-9, np.abs(ticks) < 1e-9])
    return a, b, axis


_GRID = _grid_segments()


def draw_ground(surface: pygame.Surface, camera: Camera, scale: float = 1.0,
                sky=SKY, ground=GROUND) -> None:
    """Sky, the ground below the horizon, and the 1 m grid in perspective."""
    surface.fill(sky)
    h = horizon_y(camera)
    w, hh = surface.get_size()
    if h is not None:
        top = max(0, int(h * scale))
        if top < hh:
            pygame.draw.rect(surface, ground, (0, top, w, hh - top))
    a, b, axis = _GRID
    forward = camera.basis()[2]
    eye = np.asarray(camera.eye, dtype=float)
    front = ((a - eye) @ forward > NEAR_M) | ((b - eye) @ forward > NEAR_M)
    keep_axis = axis[front]
    ca, cb = clip_segments(camera, a, b)
    pa, pb = project_many(camera, ca)[:, :2] * scale, project_many(camera, cb)[:, :2] * scale
    limit = 4.0 * max(w, hh)
    pa, pb = np.clip(pa, -limit, limit), np.clip(pb, -limit, limit)
    width = max(1, int(round(scale)))
    for p, q, ax in zip(pa.tolist(), pb.tolist(), keep_axis.tolist(), strict=True):
        pygame.draw.line(surface, GRID_AXIS if ax else GRID, p, q, 2 * width if ax else width)


@dataclass(frozen=True)
class ScreenPath:
    """A world polyline as a camera sees it, ready to draw (window px): one polyline when
    all of it is in front of the eye, else its segments clipped at NEAR_M (dashed: every
    other one). Only the camera changes it, so a path drawn every frame is made once."""

    polyline: list[list[float]] | None
    segments: list[tuple[list[float], list[float]]]
    width: int

    def draw(self, surface: pygame.Surface, colour) -> None:
        if self.polyline is not None:
            pygame.draw.lines(surface, colour, False, self.polyline, self.width)
            return
        for p, q in self.segments:
            pygame.draw.line(surface, colour, p, q, self.width)


def screen_path(camera: Camera, points: np.ndarray, scale: float = 1.0, width: int = 3,
                dashed: bool = False) -> ScreenPath:
    """Project a world polyline (n x 3) for drawing (see ScreenPath)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    w = max(1, int(round(width * scale)))
    if len(pts) < 2:
        return ScreenPath(None, [], w)
    forward = camera.basis()[2]
    if not dashed and (((pts - np.asarray(camera.eye, dtype=float)) @ forward) > NEAR_M).all():
        return ScreenPath((project_many(camera, pts)[:, :2] * scale).tolist(), [], w)
    a, b = (pts[:-1:2], pts[1::2]) if dashed else (pts[:-1], pts[1:])
    a, b = clip_segments(camera, a, b)
    if not len(a):
        return ScreenPath(None, [], w)
    pa, pb = project_many(camera, a)[:, :2] * scale, project_many(camera, b)[:, :2] * scale
    return ScreenPath(None, list(zip(pa.tolist(), pb.tolist(), strict=True)), w)


def draw_path(surface: pygame.Surface, camera: Camera, points: np.ndarray,
              scale: float = 1.0, colour=PATH, width: int = 3, dashed: bool = False) -> None:
    """A polyline in the world (a doodle mapped into its planes Q); dashed: every other
    segment (a jump's planned path, as the 2D parabolae are drawn)."""
    screen_path(camera, points, scale, width, dashed).draw(surface, colour)


def ghost_of(character: Character, colour, far_colour) -> Character:
    """The character drawn in ghost colours (the motion trail)."""
    from dataclasses import replace
    return replace(character, drawing={**character.drawing, "colour": tuple(colour),
                                       "far_colour": tuple(far_colour)})


@dataclass(frozen=True)
class _Layout:
    """Which of a frame's joints the bones join (index arrays), made once per joint set."""

    names: tuple[str, ...]
    ia: np.ndarray                  # each bone's start and end joint
    ib: np.ndarray
    far: dict[str, list[bool]]      # "_l" / "_r": the bones of that side's limbs
    head: tuple[int, int] | None    # neck and head joints, when both are there
    hips: tuple[int, int] | None


_LAYOUTS: dict[tuple[str, ...], _Layout] = {}


def _layout(joints: Mapping[str, Sequence[float]]) -> _Layout:
    key = tuple(joints)
    layout = _LAYOUTS.get(key)
    if layout is None:
        wanted = {j for bone in BONES_3D for j in bone} | {"head"}
        names = tuple(n for n in key if n in wanted)
        index = {n: i for i, n in enumerate(names)}
        bones = [(index[a], index[b]) for a, b in BONES_3D if a in index and b in index]
        ends = [names[b] for _, b in bones]
        layout = _Layout(names, np.array([a for a, _ in bones], dtype=int),
                         np.array([b for _, b in bones], dtype=int),
                         {side: [n.endswith(side) for n in ends] for side in ("_l", "_r")},
                         (index["neck"], index["head"]) if {"neck", "head"} <= index.keys()
                         else None,
                         (index["hip_l"], index["hip_r"]) if {"hip_l", "hip_r"} <= index.keys()
                         else None)
        _LAYOUTS[key] = layout
    return layout


def draw_character_3d(surface: pygame.Surface, camera: Camera,
                      joints: Mapping[str, Sequence[float]], character: Character,
                      scale: float = 1.0, shadow: bool = True, colour=None) -> None:
    """Shadow on the ground, then the bones far first (painter's order), then the head.
    Every point is projected in one step (joints, their shadows, the head's centre)."""
    style = character.drawing
    near_colour = tuple(colour or style["colour"])
    far_colour = tuple(colour or style["far_colour"])
    layout = _layout(joints)
    ia, ib = layout.ia, layout.ib
    world = np.array([joints[n] for n in layout.names], dtype=float)
    n = len(world)
    parts = [world]
    if layout.head is not None:                   # the head's centre
        parts.append((world[layout.head[0]] + world[layout.head[1]])[None, :] / 2.0)
    if shadow:                                    # the joints flattened onto the ground
        flat = world.copy()
        flat[:, 1] = 0.0
        parts.append(flat)
    proj = project_many(camera, np.concatenate(parts))
    f = camera.focal_px * scale
    if shadow:
        _draw_shadow(surface, camera, flat, proj[-n:], ia, ib, scale, f)
    if (proj[:n, 2] <= NEAR_M).any():
        return                                    # the eye is inside the character
    xy = (proj[:n, :2] * scale).tolist()
    depth = (proj[ia, 2] + proj[ib, 2]) / 2.0
    far = layout.far[_far_side(proj, layout.hips)]
    base_w = float(style["width_px"]) / 130.0     # px at 130 px per metre -> metres
    widths = np.maximum(1, np.rint(f * base_w / depth)).astype(int).tolist()
    starts, ends = ia.tolist(), ib.tolist()
    for k in np.argsort(-depth).tolist():         # far first
        col = far_colour if far[k] else near_colour
        w, q = widths[k], xy[ends[k]]
        pygame.draw.line(surface, col, xy[starts[k]], q, w)
        pygame.draw.circle(surface, col, q, max(1, w // 2))
    if layout.head is not None:
        cx, cy, cd = proj[n].tolist()
        radius_m = character.skeleton.length("head") / 130.0 * float(style["head_radius_ratio"])
        pygame.draw.circle(surface, near_colour, (cx * scale, cy * scale),
                           max(2, int(f * radius_m / max(cd, NEAR_M))))


def _draw_shadow(surface: pygame.Surface, camera: Camera, flat: np.ndarray,
                 proj: np.ndarray, ia: np.ndarray, ib: np.ndarray, scale: float,
                 f: float) -> None:
    """The bones flattened onto the ground (proj: the flat joints projected), each as
    wide as its middle's distance makes it; clipped at NEAR_M if any reach behind it."""
    if (proj[:, 2] > NEAR_M).all():
        pa, pb = proj[ia, :2] * scale, proj[ib, :2] * scale
        mid = (proj[ia, 2] + proj[ib, 2]) / 2.0
    else:
        sa, sb = clip_segments(camera, flat[ia], flat[ib])
        if not len(sa):
            return
        pa = project_many(camera, sa)[:, :2] * scale
        pb = project_many(camera, sb)[:, :2] * scale
        mid = project_many(camera, (sa + sb) / 2.0)[:, 2]
    widths = np.maximum(2, (f * 0.07 / np.maximum(mid, NEAR_M)).astype(int)).tolist()
    for p, q, w in zip(pa.tolist(), pb.tolist(), widths, strict=True):
        pygame.draw.line(surface, SHADOW, p, q, w)


def _far_side(proj: np.ndarray, hips: tuple[int, int] | None) -> str:
    """"_l" or "_r": the side whose hip is farther from the eye. Its limbs are drawn in
    the far colour, the near side's and the body in the near colour, as in 2D."""
    if hips is None:
        return "_r"
    return "_l" if proj[hips[0], 2] > proj[hips[1], 2] else "_r"


def orbit(camera: Camera, yaw_deg: float = 0.0, pitch_deg: float = 0.0,
          min_pitch_deg: float = 5.0, max_pitch_deg: float = 80.0,
          pivot: Sequence[float] | None = None) -> Camera:
    """The camera turned: yaw about the vertical through `pivot` (eye and target turn
    together, so what stands at the pivot stays where it is on the screen; default: the
    target), pitch up and down about the target."""
    from dataclasses import replace
    eye, target = np.asarray(camera.eye, float), np.asarray(camera.target, float)
    if yaw_deg and pivot is not None:
        c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
        centre = np.array([pivot[0], 0.0, pivot[2]], dtype=float)

        def turned(v: np.ndarray) -> np.ndarray:
            r = v - centre
            return centre + np.array([c * r[0] - s * r[2], r[1], s * r[0] + c * r[2]])
        eye, target, yaw_deg = turned(eye), turned(target), 0.0
    rel = eye - target
    dist = float(np.linalg.norm(rel))
    flat = math.hypot(rel[0], rel[2])
    yaw = math.atan2(rel[2], rel[0]) + math.radians(yaw_deg)
    pitch = math.atan2(rel[1], flat) + math.radians(pitch_deg)
    pitch = min(max(pitch, math.radians(min_pitch_deg)), math.radians(max_pitch_deg))
    new = target + dist * np.array([math.cos(pitch) * math.cos(yaw), math.sin(pitch),
                                    math.cos(pitch) * math.sin(yaw)])
    ex, ey, ez = (float(v) for v in new)
    tx, ty, tz = (float(v) for v in target)
    return replace(camera, eye=(ex, ey, ez), target=(tx, ty, tz))
