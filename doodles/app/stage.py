"""The world a child draws into: scene, drawing, the character, and their cached picture.

Everything here is in scene pixels (y down) and session seconds; the screens turn window
pixels and clock stamps into those. update() changes state, draw() only reads it.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.character.model import load as load_character
from doodles.config import Config
from doodles.io.session import Session
from doodles.render.draw import draw_character
from doodles.world.build import scene_for

from . import palette
from .canvas import InkLayer, View
from .live import Drawing, Found, StrokeRecord, record_of
from .performer import Parabola, Performer

RESUME_GAP_S = 1.0  # a stroke drawn after a loaded session starts this long after it


class SessionClock:
    """Session seconds for a stage (2D or 3D) whose drawing has `strokes` with `points`."""

    origin: float | None = None
    drawing: Any  # the stage's Drawing (2D) or Drawing3D

    def session_time(self, stamp: float) -> float:
        """Clock stamp to session seconds; the first stroke starts the session's clock."""
        if self.origin is None:
            last = self.last_time()
            self.origin = stamp - (last + RESUME_GAP_S if last is not None else 0.0)
        return stamp - self.origin

    def last_time(self) -> float | None:
        for record in reversed(self.drawing.strokes):
            if len(record.points):
                return float(record.points[-1][2])
        return None


class Stage(SessionClock):
    """One session being drawn and performed."""

    def __init__(
        self,
        config: Config,
        window_size: tuple[int, int],
        level: str = "default",
        character: str = "default",
    ) -> None:
        self.config, self.level, self.character_name = config, level, character
        self.scene = scene_for(level, character, config)
        self.character: Character = load_character(character)
        self.ghost = dataclasses.replace(
            self.character,
            drawing={
                **self.character.drawing,
                "colour": palette.GHOST,
                "far_colour": palette.GHOST_FAR,
            },
        )
        self.drawing = Drawing(self.scene, config)
        self.performer = Performer(self.character, self.scene, config.app)
        self.origin: float | None = None
        self.started: list[str] = []  # motions begun since the screen last looked
        self.finished: list[StrokeRecord] = []  # strokes ended since the screen last looked
        self.pen: tuple[float, float] | None = None  # a replayed pen, drawn as a pencil
        self.resize(window_size)

    # --- the picture ----------------------------------------------------------------------
    def resize(self, window_size: tuple[int, int]) -> None:
        self.view = View((self.scene.width, self.scene.height), window_size)
        self.ink = InkLayer(self.scene, self.view, self.config.app)
        self._world: tuple[int, pygame.Surface] | None = None
        self._parabola_px: dict[int, tuple[Parabola, list[tuple[int, int]]]] = {}
        self._repaint()

    def _repaint(self) -> None:
        live = self.drawing.live
        self.ink.rebuild(
            self.drawing.strokes, live.points if live else (), live.gestures if live else ()
        )

    # --- the pen --------------------------------------------------------------------------
    def pen_down(self, x: float, y: float, t: float) -> None:
        self._take(self.drawing.begin(x, y, t))
        self.ink.add_dot((x, y))

    def pen_move(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        before = live.points[-1]
        self._take(self.drawing.add(x, y, t))
        self.ink.add_segment(before, (x, y))

    def pen_up(self, x: float, y: float, t: float) -> None:
        live = self.drawing.live
        if live is None:
            return
        if (x, y) != live.points[-1][:2]:
            self.pen_move(x, y, t)
        self._take(self.drawing.end())
        self.finished.append(self.drawing.strokes[-1])

    @property
    def drawing_now(self) -> bool:
        return self.drawing.live is not None

    def _take(self, found: Found) -> None:
        live = self.drawing.live
        if found.gestures and live is not None:
            points = np.asarray(live.points, dtype=float).reshape(-1, 3)
            for gesture in found.gestures:
                self.ink.paint_gesture(points, gesture)
        elif found.gestures:  # found at pen-up: the record holds the points
            points = self.drawing.strokes[-1].points
            for gesture in found.gestures:
                self.ink.paint_gesture(points, gesture)
        self.performer.add(found.motions)

    # --- whole-drawing actions ------------------------------------------------------------
    def undo(self) -> bool:
        return self._after(self.drawing.undo())

    def redo(self) -> bool:
        return self._after(self.drawing.redo())

    def clear(self) -> bool:
        done = self._after(self.drawing.clear())
        self.origin = None
        return done

    def load(self, session: Session) -> None:
        """Open a session: analyse its strokes as if drawn, show them, replay the moves."""
        self.drawing.load(self._records(session.strokes))
        self.origin = None
        self._repaint()
        self.replay()

    def adopt(self, strokes, replay: bool = True) -> None:
        """Take over a page's strokes (from a stage of another character, level or mode,
        or the page restored at start), analysed for this scene and character as if drawn
        here; undo takes them back one by one. replay: the character performs them all
        again (the new character doing the child's doodle), else it stands where they
        leave it."""
        self.drawing.adopt(self._records(strokes))
        self._after(True)
        if replay:
            self.replay()

    def _records(self, strokes) -> tuple[StrokeRecord, ...]:
        records, feet_apart = [], False
        for i, points in enumerate(strokes):
            record = record_of(points, i, feet_apart, self.scene, self.config)
            feet_apart = record.feet_apart_after
            records.append(record)
        return tuple(records)

    def replay(self) -> None:
        """The character performs every move again, from the first."""
        motions = self.drawing.motions()
        start = motions[0].start[0] if motions else self.scene.start_x
        self.performer.rest_at(start, fresh=True)
        self.performer.add(motions)

    def _after(self, changed: bool) -> bool:
        if changed:
            self._repaint()
            motions = self.drawing.motions()
            x = motions[-1].end[0] if motions else self.scene.start_x
            self.performer.rest_at(x, fresh=not motions)
            self.origin = None
        return changed

    def session(self) -> Session:
        return Session(
            level=self.level,
            character=self.character_name,
            mode="2d",
            strokes=tuple(r.point_list() for r in self.drawing.strokes),
        )

    # --- stepping and drawing -------------------------------------------------------------
    def update(self, dt: float, speed: float = 1.0) -> None:
        self.started += self.performer.update(dt * speed)

    def draw(self, target: pygame.Surface, parabolae: bool, trail: bool) -> None:
        target.blit(self.ink.surface, (0, 0))
        world = self._world_surface(target)
        scale = self.view.scale
        if parabolae:
            for parabola in self.performer.parabolae:
                self._draw_parabola(target, parabola)
        if trail:
            for joints in self.performer.trail:
                draw_character(world, self.performer.joint_map(joints), self.ghost, scale)
        draw_character(world, self.performer.joint_map(), self.character, scale)
        if self.pen is not None:
            draw_pencil(target, self.view.px(*self.pen))

    def hint_anchor(self) -> tuple[float, float, float]:
        """Where the hint's arc starts (window px: the character's feet on the ground) and
        how long it is (one step of this character, window px)."""
        joints = self.performer.joint_map()
        x = (joints["ankle_l"][0] + joints["ankle_r"][0]) / 2.0
        y = max(joints["toe_l"][1], joints["toe_r"][1], joints["heel_l"][1])
        step = 0.8 * self.scene.max_step_length
        if x + step > self.scene.width - 20:      # no room ahead: the arc goes back
            step = -step
        px, py = self.view.px(x, y)
        return float(px), float(py), step * self.view.scale

    def _world_surface(self, target: pygame.Surface) -> pygame.Surface:
        if self._world is None or self._world[0] != id(target):
            self._world = (id(target), target.subsurface(self.view.rect))
        return self._world[1]

    def _draw_parabola(self, target: pygame.Surface, parabola: Parabola) -> None:
        cached = self._parabola_px.get(id(parabola))
        if cached is not None and cached[0] is parabola:
            pts = cached[1]
        else:
            if len(self._parabola_px) > 4 * self.config.app.parabola_count:
                self._parabola_px.clear()
            pts = self.view.px_many(np.asarray(parabola.points))
            self._parabola_px[id(parabola)] = (parabola, pts)
        width = max(2, int(3 * self.view.scale))
        for a, b in zip(pts[0::2], pts[1::2]):  # dashed
            pygame.draw.line(target, palette.PARABOLA, a, b, width)
        pygame.draw.circle(
            target,
            palette.PARABOLA,
            self.view.px(*parabola.apex),
            max(3, int(7 * self.view.scale)),
            width,
        )


def draw_pencil(target: pygame.Surface, tip: tuple[int, int], size: float = 1.0) -> None:
    """The replayed pen: a pencil whose tip is where the stroke is being drawn."""
    x, y = tip

    def at(dx: float, dy: float) -> tuple[float, float]:
        return x + dx * size, y + dy * size

    body = [at(0, 0), at(10, -6), at(44, -40), at(36, -48), at(2, -14)]
    pygame.draw.polygon(target, palette.ORANGE, body[1:] + [at(6, -10)])
    pygame.draw.polygon(target, palette.PANEL_EDGE, [at(0, 0), at(10, -6), at(2, -14)])
    pygame.draw.lines(target, palette.PEN, True, body, max(2, int(2 * size)))
