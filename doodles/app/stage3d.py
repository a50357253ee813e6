"""The 3D stage (issue 6 item 3; SPEC section 7): the same doodles, a character on a 3D ground.

It stands in for Stage (doodles/app/stage.py) when the 3D button is on, with the same
methods the drawing screen uses. Strokes are still drawn in scene pixels on the screen;
at pen-up each stroke is mapped into its vertical planes Q through the camera of the
moment (doodles/world/map3d.py) and performed in 3D (doodles/motion/sim3d.py, one stroke
at a time, the heading carried over so the character turns on its heel between strokes).
So unlike 2D the character starts moving when the pen lifts, not while drawing.

A finished stroke is kept as its 3D path in the world (metres), so orbiting the camera
(arrow keys, the orbit button) shows the doodle and the character from the new side.
A session is saved with mode 3d and the current camera; strokes drawn under another
camera are saved as their 3D paths seen through the current one (which map back onto
the same ground points). Not in 3D yet: the motion trail, parabolae, live (mid-stroke)
motions, level props and goals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.character.model import load as load_character
from doodles.config import Config
from doodles.io.session import Session
from doodles.motion.sim3d import Frame3D, Result3D, simulate_3d
from doodles.motion.types import Motion
from doodles.render import draw3d
from doodles.world.build import scene_for
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, UNROLL_GROUND_Y, UNROLL_START_X, Mapped

from . import palette
from .canvas import View
from .stage import SessionClock, draw_pencil

FPS = 60.0
ORBIT_KEY_DEG = 10.0     # one arrow key press left / right
PITCH_KEY_DEG = 5.0      # one arrow key press up / down
ORBIT_BUTTON_DEG = 30.0  # one press of the orbit button


def world_path(mapped: Mapped, stroke: int = 0) -> np.ndarray:
    """A mapped stroke's points in the world (n x 3, metres): each in its plane Q."""
    out = []
    for x, y, _ in mapped.strokes[stroke]:
        g = mapped.world_at((x - UNROLL_START_X) / PX_PER_M)
        out.append((g[0], (UNROLL_GROUND_Y - y) / PX_PER_M, g[2]))
    return np.asarray(out, dtype=float).reshape(-1, 3)


def end_heading(result: Result3D) -> float:
    """The heading (radians) the character has when a stroke's moves are done."""
    if result.placements:
        return result.placements[-1].heading    # each turn ends within its motion
    return math.radians(result.frames[0].heading_deg)


@dataclass(frozen=True)
class Stroke3D:
    """One finished stroke: as drawn (scene px, under `camera`) and in the world."""

    points: tuple[tuple[float, float, float], ...]
    camera: Camera
    path: np.ndarray
    result: Result3D

    def point_list(self) -> list[list[float]]:
        return [list(p) for p in self.points]


@dataclass(frozen=True)
class Seen:
    points: tuple[tuple[float, float, float], ...]


class Drawing3D:
    """The finished strokes and the redo stack (each stroke one undo step)."""

    def __init__(self) -> None:
        self.strokes: list[Stroke3D] = []
        self.undone: list[Stroke3D] = []
        self.live: list[tuple[float, float, float]] | None = None

    @property
    def can_undo(self) -> bool:
        return bool(self.strokes)

    @property
    def can_redo(self) -> bool:
        return bool(self.undone)

    def motions(self) -> tuple[Motion, ...]:
        return tuple(m for s in self.strokes for m in s.result.motions)


class Performer3D:
    """Clips of 3D frames on one playback clock that only moves forward."""

    def __init__(self, rest: Frame3D) -> None:
        self.t = 0.0
        self.clips: list[tuple[float, list[Frame3D]]] = []
        self.rest = rest
        self.run = None          # no 2D controller run (the screen's goal check skips 3D)
        self.frame = rest
        self._seen: tuple[int, int | None] | None = None

    @property
    def end_t(self) -> float:
        if not self.clips:
            return self.t
        start, frames = self.clips[-1]
        return start + (len(frames) - 1) / FPS

    @property
    def busy(self) -> bool:
        return bool(self.clips) and self.t < self.end_t

    def add(self, frames: list[Frame3D]) -> None:
        if frames:
            self.clips.append((max(self.t, self.end_t), frames))

    def rest_on(self, frame: Frame3D) -> None:
        self.clips.clear()
        self.rest = self.frame = frame
        self._seen = None

    def update(self, dt: float) -> list[str]:
        self.t += dt
        started: list[str] = []
        frame = self.rest
        for n in range(len(self.clips) - 1, -1, -1):
            start, frames = self.clips[n]
            if self.t >= start:
                k = min(int((self.t - start) * FPS), len(frames) - 1)
                frame = frames[k]
                key = (n, frame.motion_index)
                playing = self.t < start + (len(frames) - 1) / FPS
                if frame.motion is not None and key != self._seen and playing:
                    started.append(frame.motion)
                self._seen = key
                break
        self.frame = frame
        return started


class Stage3D(SessionClock):
    """One 3D session being drawn and performed (the Stage interface, in 3D)."""

    mode = "3d"

    def __init__(self, config: Config, window_size: tuple[int, int], level: str = "default",
                 character: str = "default", camera: Camera | None = None) -> None:
        self.config, self.level, self.character_name = config, level, character
        self.scene = scene_for(level, character, config)
        self.character: Character = load_character(character)
        self.camera = camera or Camera(width=self.scene.width, height=self.scene.height)
        self.drawing = Drawing3D()
        self.origin: float | None = None
        self.started: list[str] = []
        self.finished: list[Stroke3D] = []
        self.pen: tuple[float, float] | None = None
        self.performer = Performer3D(self._rest_frame())
        self.resize(window_size)

    def _rest_frame(self) -> Frame3D:
        r = simulate_3d([], self.character, self.scene, self.camera, FPS, self.config)
        return r.frames[0]

    # --- the picture ----------------------------------------------------------------------
    def resize(self, window_size: tuple[int, int]) -> None:
        self.view = View((self.scene.width, self.scene.height), window_size)
        self._world: tuple[int, pygame.Surface] | None = None
        self._background: tuple[tuple, pygame.Surface, list[int]] | None = None

    def orbit(self, yaw_deg: float = 0.0, pitch_deg: float = 0.0) -> None:
        self.camera = draw3d.orbit(self.camera, yaw_deg, pitch_deg)

    # --- the pen --------------------------------------------------------------------------
    def pen_down(self, x: float, y: float, t: float) -> None:
        if self.drawing.live is not None:
            self._end_stroke()
        self.drawing.live = [(x, y, t)]

    def pen_move(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        live.append((x, y, max(t, live[-1][2])))

    def pen_up(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        if (x, y) != live[-1][:2]:
            self.pen_move(x, y, t)
        self._end_stroke()

    @property
    def drawing_now(self) -> bool:
        return self.drawing.live is not None

    def _end_stroke(self) -> None:
        points = tuple(self.drawing.live or ())
        self.drawing.live = None
        if len(points) < 2:
            return
        stroke = self._perform(points, self.camera, self._last_heading())
        self.drawing.strokes.append(stroke)
        self.drawing.undone.clear()
        self.performer.add(stroke.result.frames)
        self.finished.append(stroke)
        self._background = None

    def _perform(self, points, camera: Camera, heading: float | None) -> Stroke3D:
        result = simulate_3d([points], self.character, self.scene, camera, FPS, self.config,
                             previous_heading=heading, lazy=True)
        return Stroke3D(points, camera, world_path(result.mapped), result)

    def _last_heading(self) -> float | None:
        if not self.drawing.strokes:
            return None
        return end_heading(self.drawing.strokes[-1].result)

    # --- whole-drawing actions ------------------------------------------------------------
    def _rest_after(self) -> None:
        strokes = self.drawing.strokes
        self.performer.rest_on(strokes[-1].result.frames[-1] if strokes else self._rest_frame())
        self.origin = None
        self._background = None

    def undo(self) -> bool:
        if not self.drawing.strokes:
            return False
        self.drawing.undone.append(self.drawing.strokes.pop())
        self._rest_after()
        return True

    def redo(self) -> bool:
        if not self.drawing.undone:
            return False
        self.drawing.strokes.append(self.drawing.undone.pop())
        self._rest_after()
        return True

    def clear(self) -> bool:
        if not self.drawing.strokes:
            return False
        self.drawing.undone = list(reversed(self.drawing.strokes)) + self.drawing.undone
        self.drawing.strokes = []
        self._rest_after()
        return True

    def load_camera(self, session: Session) -> Camera:
        return Camera.from_json(session.camera, self.scene.width, self.scene.height)

    def load(self, session: Session) -> None:
        """Open a 3D session: its camera, its strokes mapped through it, the moves replayed."""
        self.camera = self.load_camera(session)
        self.drawing = Drawing3D()
        heading = None
        for points in session.strokes:
            if len(points) < 2:
                continue
            stroke = self._perform(tuple(tuple(map(float, p)) for p in points), self.camera,
                                   heading)
            self.drawing.strokes.append(stroke)
            heading = end_heading(stroke.result)
        self.origin = None
        self._background = None
        self.replay()

    def replay(self) -> None:
        strokes = self.drawing.strokes
        self.performer.rest_on(strokes[0].result.frames[0] if strokes else self._rest_frame())
        for s in strokes:
            self.performer.add(s.result.frames)

    def records(self) -> tuple:
        """The strokes as the current camera sees them (anything with `.points`): a stroke
        drawn under this camera is itself; one drawn under another is its 3D path projected
        through this one (the same ground points, the same planes Q)."""
        out = []
        for s in self.drawing.strokes:
            if s.camera == self.camera:
                out.append(s)
                continue
            xy = draw3d.project_many(self.camera, s.path)
            out.append(Seen(tuple((float(x), float(y), float(p[2]))
                                  for (x, y, _), p in zip(xy, s.points, strict=True))))
        return tuple(out)

    def session(self) -> Session:
        return Session(level=self.level, character=self.character_name, mode="3d",
                       strokes=tuple(tuple(r.points) for r in self.records()),
                       camera=self.camera.to_json())

    # --- stepping and drawing -------------------------------------------------------------
    def update(self, dt: float, speed: float = 1.0) -> None:
        self.started += self.performer.update(dt * speed)

    def _world_surface(self, target: pygame.Surface) -> pygame.Surface:
        if self._world is None or self._world[0] != id(target):
            self._world = (id(target), target.subsurface(self.view.rect))
        return self._world[1]

    def _background_for(self, size: tuple[int, int]) -> pygame.Surface:
        """Ground, grid and the finished doodles' 3D paths, cached per camera; a new
        stroke is painted onto it, the rest only on a new camera, undo, redo or clear."""
        strokes = self.drawing.strokes
        cached = self._background
        if cached is None or cached[0] != (self.camera, size):
            surface = pygame.Surface(size)
            draw3d.draw_ground(surface, self.camera, self.view.scale, sky=self.scene.sky)
            cached = self._background = ((self.camera, size), surface, [])
        painted = cached[2]
        if painted != [id(s) for s in strokes[: len(painted)]]:
            self._background = None
            return self._background_for(size)
        for s in strokes[len(painted):]:
            draw3d.draw_path(cached[1], self.camera, s.path, self.view.scale, palette.PEN)
            painted.append(id(s))
        return cached[1]

    def draw(self, target: pygame.Surface, parabolae: bool = False, trail: bool = False) -> None:
        world = self._world_surface(target)
        if self.view.rect.size != target.get_size():
            target.fill(self.scene.sky)
        world.blit(self._background_for(world.get_size()), (0, 0))
        live = self.drawing.live
        if live is not None and len(live) >= 2:
            pts = self.view.px_many(np.asarray(live, dtype=float))
            pygame.draw.lines(target, palette.PEN, False, pts, max(2, int(4 * self.view.scale)))
        draw3d.draw_character_3d(world, self.camera, self.performer.frame.joints,
                                 self.character, self.view.scale)
        if self.pen is not None:
            draw_pencil(target, self.view.px(*self.pen))
