"""The world a child draws into: scene, drawing, the character, and their cached picture.

Everything here is in scene pixels (y down) and session seconds; the screens turn window
pixels and clock stamps into those. update() changes state, draw() only reads it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np
import pygame

from doodles.character.model import Character
from doodles.config import Config
from doodles.io.character import read_character as load_character
from doodles.io.level import load_level
from doodles.io.session import MAX_CHARACTERS, Session
from doodles.render.doodle import draw_ring, draw_tag, feet_of
from doodles.render.draw import draw_character
from doodles.services.scene import scene_for

from . import palette
from .canvas import InkLayer, View
from .cast import Actor, CastDrawing, cast_colour, nearest_free
from .live import Drawing, Found, StrokeRecord, record_of
from .performer import Parabola, Performer
from .widgets import get_font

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
    """One session being drawn and performed, by one character or several (issue 18:
    doodles/app/cast.py). `performer`, `character` and `character_name` are the first
    character's; `drawing` is all of theirs as one (its strokes, undo and redo)."""

    def __init__(
        self,
        config: Config,
        window_size: tuple[int, int],
        level: str = "default",
        character: str = "default",
        cast: Sequence[str] | None = None,
    ) -> None:
        names = tuple(cast) if cast else (character,)
        if len(names) > MAX_CHARACTERS:
            raise ValueError(f"a scene holds at most {MAX_CHARACTERS} characters")
        self.config, self.level = config, level
        starts = load_level(level).cast_starts(len(names))
        self.actors: list[Actor] = [self._actor(name, i, x)
                                    for i, (name, x) in enumerate(zip(names, starts))]
        self.scene = self.actors[0].scene
        self.drawing = CastDrawing([a.drawing for a in self.actors], config.app.undo_levels)
        self.pointers: dict[str, int] = {}  # a pen drawing now -> the actor it drives
        self.last_driven = 0                # the actor the newest stroke drove
        self.origin: float | None = None
        self.started: list[str] = []  # motions begun since the screen last looked
        self.finished: list[StrokeRecord] = []  # strokes ended since the screen last looked
        self.pen: tuple[float, float] | None = None  # a replayed pen, drawn as a pencil
        self.resize(window_size)

    def _actor(self, name: str, index: int, start_x: float) -> Actor:
        scene = scene_for(self.level, name, self.config)
        if start_x != scene.start_x:
            scene = dataclasses.replace(scene, start_x=start_x)
        character: Character = load_character(name)
        ghost = dataclasses.replace(
            character,
            drawing={**character.drawing, "colour": palette.GHOST, "far_colour": palette.GHOST_FAR},
        )
        return Actor(name, character, ghost, scene, Drawing(scene, self.config),
                     Performer(character, scene, self.config.app), cast_colour(index))

    # --- the first character (what a one-character reader sees) --------------------------
    @property
    def cast(self) -> tuple[str, ...]:
        return tuple(actor.name for actor in self.actors)

    @property
    def several(self) -> bool:
        return len(self.actors) > 1

    @property
    def character_name(self) -> str:
        return self.actors[0].name

    @property
    def character(self) -> Character:
        return self.actors[0].character

    @property
    def ghost(self) -> Character:
        return self.actors[0].ghost

    @property
    def performer(self) -> Performer:
        return self.actors[0].performer

    @property
    def performers(self) -> list[Performer]:
        return [actor.performer for actor in self.actors]

    @property
    def busy(self) -> bool:
        return any(p.busy for p in self.performers)

    # --- the picture ----------------------------------------------------------------------
    def resize(self, window_size: tuple[int, int]) -> None:
        self.view = View((self.scene.width, self.scene.height), window_size)
        self.ink = InkLayer(self.scene, self.view, self.config.app)
        self._world: tuple[int, pygame.Surface] | None = None
        self._parabola_px: dict[int, tuple[Parabola, list[tuple[int, int]]]] = {}
        self._repaint()

    def _repaint(self) -> None:
        self.ink.rebuild(self.drawing.strokes)
        for actor in self.actors:
            live = actor.drawing.live
            if live is not None:
                self.ink.paint_stroke(np.asarray(live.points, dtype=float).reshape(-1, 3),
                                      live.gestures)
        if self.several:     # who drives what: a ring in its character's colour at its start
            for record, who in self.drawing.ordered():
                if len(record.points):
                    self.ink.mark_start(record.points[0], self.actors[who].colour)
            for actor in self.actors:
                if actor.drawing.live is not None:
                    self.ink.mark_start(actor.drawing.live.points[0], actor.colour)

    # --- the pen --------------------------------------------------------------------------
    def pen_down(self, x: float, y: float, t: float, pointer: str = "pen",
                 who: int | None = None) -> int | None:
        """A stroke begins (pointer: which pen, finger or mouse draws it). It drives actor
        `who`, or the nearest one not drawing (None: all are, and it draws nothing)."""
        if pointer in self.pointers:
            self._end_pointer(pointer)
        if who is None:
            who = nearest_free(self.actors, x, y)
        elif not 0 <= who < len(self.actors):
            who = 0
        if who is None:
            return None
        if self.actors[who].drawing.live is not None:   # a replay's stroke drawn over
            self._end_actor(who)
        self.pointers[pointer] = who
        self.last_driven = who
        actor = self.actors[who]
        self._take(actor, actor.drawing.begin(x, y, t))
        self.ink.add_dot((x, y))
        if self.several:
            self.ink.mark_start((x, y), actor.colour)
        return who

    def pen_move(self, x: float, y: float, t: float, pointer: str = "pen") -> None:
        who = self.pointers.get(pointer)
        if who is None:
            return
        actor = self.actors[who]
        live = actor.drawing.live
        if live is None:
            return
        before = live.points[-1]
        self._take(actor, actor.drawing.add(x, y, t))
        self.ink.add_segment(before, (x, y))

    def pen_wait(self, t: float, pointer: str = "pen") -> None:
        """The pen is still down at session time t and has sent no point since its last
        (a mouse held still sends none): asked every frame, so a rest hands over the
        move it ends as a rest with a jittering pen would (pipeline.StrokeReader.wait)."""
        who = self.pointers.get(pointer)
        if who is None or self.actors[who].drawing.live is None:
            return
        actor = self.actors[who]
        self._take(actor, actor.drawing.wait(t))

    def pen_up(self, x: float, y: float, t: float, pointer: str = "pen") -> None:
        who = self.pointers.get(pointer)
        if who is None:
            return
        live = self.actors[who].drawing.live
        if live is not None and (x, y) != live.points[-1][:2]:
            self.pen_move(x, y, t, pointer)
        self._end_actor(who)

    def _end_pointer(self, pointer: str) -> None:
        who = self.pointers.get(pointer)
        live = self.actors[who].drawing.live if who is not None else None
        if live is not None:
            px, py, pt = live.points[-1]
            self.pen_up(float(px), float(py), float(pt), pointer)
        self.pointers.pop(pointer, None)

    def _end_actor(self, who: int) -> None:
        actor = self.actors[who]
        if actor.drawing.live is not None:
            self._take(actor, self.drawing.end(who), finished=True)
            self.finished.append(actor.drawing.strokes[-1])
        for name in [n for n, w in self.pointers.items() if w == who]:
            del self.pointers[name]

    def live_of(self, pointer: str = "pen"):
        """The stroke pointer is drawing (a LiveStroke), or None."""
        who = self.pointers.get(pointer)
        return self.actors[who].drawing.live if who is not None else None

    @property
    def drawing_now(self) -> bool:
        return any(actor.drawing.live is not None for actor in self.actors)

    def _take(self, actor: Actor, found: Found | None, finished: bool = False) -> None:
        if found is None:
            return
        live = actor.drawing.live
        if found.gestures and live is not None and not finished:
            points = np.asarray(live.points, dtype=float).reshape(-1, 3)
            for gesture in found.gestures:
                self.ink.paint_gesture(points, gesture)
        elif found.gestures:  # found at pen-up: the record holds the points
            points = actor.drawing.strokes[-1].points
            for gesture in found.gestures:
                self.ink.paint_gesture(points, gesture)
        actor.performer.add(found.motions)

    # --- whole-drawing actions ------------------------------------------------------------
    def undo(self) -> bool:
        return self._after(self._changing(self.drawing.undo))

    def redo(self) -> bool:
        return self._after(self._changing(self.drawing.redo))

    def clear(self) -> bool:
        done = self._after(self._changing(self.drawing.clear))
        self.origin = None
        return done

    def _changing(self, action) -> tuple[bool, list[int]]:
        """Do a whole-drawing action; (changed, the actors whose strokes it changed)."""
        before = [actor.drawing.strokes for actor in self.actors]
        changed = action()
        self.pointers.clear()            # strokes in progress were ended by it
        return changed, [i for i, actor in enumerate(self.actors)
                         if actor.drawing.strokes is not before[i]]

    def load(self, session: Session) -> None:
        """Open a session: analyse its strokes as if drawn, show them, replay the moves."""
        self.pointers.clear()
        self.drawing.load(self._records(session.strokes, self._drives_of(session)))
        self.origin = None
        self._repaint()
        self.replay()

    def adopt(self, strokes, replay: bool = True, drives: Sequence[int] = ()) -> None:
        """Take over a page's strokes (from a stage of another character, level or mode,
        or the page restored at start), analysed for this scene and its characters as if
        drawn here (drives: who each stroke drives; none given: the first character);
        undo takes them back one by one. replay: the characters perform them all again
        (the new character doing the child's doodle), else they stand where they leave
        them."""
        drives = self._fit_drives(drives, len(strokes))
        self.pointers.clear()
        self.drawing.adopt(self._records(strokes, drives), drives)
        self._after((True, list(range(len(self.actors)))))
        if replay:
            self.replay()

    def _drives_of(self, session: Session) -> tuple[int, ...]:
        return self._fit_drives([session.driver_of(i) for i in range(len(session.strokes))],
                                len(session.strokes))

    def _fit_drives(self, drives: Sequence[int], count: int) -> tuple[int, ...]:
        """One actor per stroke: as given where that actor is here, else the first."""
        given = list(drives)[:count]
        given += [0] * (count - len(given))
        return tuple(d if 0 <= d < len(self.actors) else 0 for d in given)

    def _records(self, strokes, drives: Sequence[int]) -> list[tuple[StrokeRecord, ...]]:
        """Each actor's strokes analysed in its own scene, in order (its own stroke
        numbers)."""
        records: list[list[StrokeRecord]] = [[] for _ in self.actors]
        for points, who in zip(strokes, drives, strict=True):
            actor = self.actors[who]
            records[who].append(record_of(points, len(records[who]), actor.scene, self.config))
        return [tuple(mine) for mine in records]

    def replay(self) -> None:
        """Every character performs its moves again, from the first, all at once."""
        for actor in self.actors:
            motions = actor.drawing.motions()
            start = motions[0].start[0] if motions else actor.scene.start_x
            actor.performer.rest_at(start, fresh=True)
            actor.performer.add(motions)

    def _after(self, change: tuple[bool, list[int]]) -> bool:
        changed, actors = change
        if changed:
            self._repaint()
            for i in actors:
                actor = self.actors[i]
                motions = actor.drawing.motions()
                x = motions[-1].end[0] if motions else actor.scene.start_x
                actor.performer.rest_at(x, fresh=not motions)
            self.origin = None
        return changed

    def session(self) -> Session:
        ordered = self.drawing.ordered()
        several = self.several
        return Session(
            level=self.level,
            character=self.character_name,
            mode="2d",
            strokes=tuple(r.point_list() for r, _ in ordered),
            characters=self.cast if several else (),
            drives=tuple(who for _, who in ordered) if several else (),
        )

    # --- stepping and drawing -------------------------------------------------------------
    def update(self, dt: float, speed: float = 1.0) -> None:
        for performer in self.performers:
            self.started += performer.update(dt * speed)

    def draw(self, target: pygame.Surface, parabolae: bool, trail: bool) -> None:
        target.blit(self.ink.surface, (0, 0))
        world = self._world_surface(target)
        scale = self.view.scale
        if parabolae:
            for performer in self.performers:
                for parabola in performer.parabolae:
                    self._draw_parabola(target, parabola)
        for actor in self.actors:
            performer = actor.performer
            if self.several:
                draw_ring(world, feet_of(performer.joint_map()), actor.colour, scale)
            if trail:
                for joints in performer.trail:
                    draw_character(world, performer.joint_map(joints), actor.ghost, scale)
            draw_character(world, performer.joint_map(), actor.character, scale)
        if self.several:
            font = get_font(max(12, round(26 * scale)))
            for i, actor in enumerate(self.actors):
                draw_tag(world, actor.performer.joint_map(), f"{i + 1} {actor.name}",
                         actor.colour, scale, font)
        if self.pen is not None:
            draw_pencil(target, self.view.px(*self.pen))

    def hint_anchor(self) -> tuple[float, float, float]:
        """Where the hint's arc starts (window px: the character's feet on the ground) and
        how long it is (one step of this character, window px)."""
        x, y = self.actors[0].feet()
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
