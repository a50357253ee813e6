"""The drawing screen: the child draws, the character performs, the buttons act.

Its mode is an explicit state: DRAWING (the child's own work), DEMO (a bundled session
plays by itself on a separate stage while nobody draws; the child's work waits) or
PLAYING (a session's strokes are being replayed into the child's stage: `main.py play`).
Any press ends DEMO and PLAYING. A press that ends PLAYING then counts as usual; the tap
that ends the DEMO is only that (no dot, no undo step: issue 17), a button it lands on
still acts. After the demo a hint plays until the child draws: a pencil drawing an arc
from the character's feet (doodles/app/hint.py).

The page is never lost (issue 13). Another character, another level or the 3D button
keeps the drawing: the strokes are performed again by the new character, on the new
ground, in the new mode (a child who picks the bunny wants to see the bunny do their
doodle; a parent wants the drawing kept), and undo still takes them back one by one. A
file, level or character that cannot be used (whatever is wrong in it) is a friendly
message and the page stays. After every change the autosave is the page on screen.

Several characters (issue 18, 2D): "add" on the character sheet puts another character in
the scene (up to four); a stroke drives the one whose feet are nearest its start
(doodles/app/cast.py), and as many fingers as there are characters draw at once, each
its own stroke driving its own character. "Replace" swaps the character the newest
stroke drove. In 3D the first character performs every stroke (the 3D stage has one);
back in 2D the scene has its characters again, each with the strokes it had.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pygame

from doodles.io.session import MAX_CHARACTERS, Session, load_session
from doodles.motion.types import Motion
from doodles.world.goals import goal_reached

from . import palette
from .cheer import Cheer, goal_point
from .hint import Hint
from .icons import ICONS
from .page import PageMeter
from .pointer import PenEvent, PointerInput
from .screen import Screen
from .stage import Stage
from .stage3d import ORBIT_BUTTON_DEG, ORBIT_KEY_DEG, PITCH_KEY_DEG, Stage3D
from .toolbar import make_toolbar
from .widgets import ui_scale

if TYPE_CHECKING:
    from .player import StrokePlayer

DRAWING, DEMO, PLAYING = "drawing", "demo", "playing"
DEMO_REST_S = 2.5  # between two demo sessions
PIT_HINT = "In the pit! Draw a big jump to get out, or one jump from cliff to cliff."
ORBIT_KEYS = {  # arrow keys orbit the 3D camera: (yaw, pitch) degrees per press
    pygame.K_LEFT: (-ORBIT_KEY_DEG, 0.0),
    pygame.K_RIGHT: (ORBIT_KEY_DEG, 0.0),
    pygame.K_UP: (0.0, PITCH_KEY_DEG),
    pygame.K_DOWN: (0.0, -PITCH_KEY_DEG),
}


@dataclass
class ViewOptions:
    """The toggles a child can flip (each is a button)."""

    slow: bool = False
    parabolae: bool = False
    trail: bool = False


class DrawScreen(Screen):
    name = "draw"

    def __init__(self, app, level: str = "default") -> None:
        super().__init__(app)
        self.pointer = PointerInput()
        self.page = PageMeter(app.config.sketch)
        self.pages: dict[str, PageMeter] = {}   # a meter per pen drawing now (2D)
        self.pressing: set[str] = set()         # pens down on a button (2D)
        self.cast_2d: tuple[tuple[str, ...], tuple, tuple[int, ...]] | None = None
        self.options = ViewOptions()
        self.work: Stage | Stage3D = Stage(app.config, app.size, level)
        self.demo_stage: Stage | None = None
        self.player: StrokePlayer | None = None
        self.mode = DRAWING
        self.idle_since = app.now  # the clock's time of the last touch (the idle demo)
        self.rest_s = 0.0
        self.hint = Hint()
        self.demo_index = 0
        self.on_button = False
        self.toolbar = make_toolbar(self)
        self.toolbar.layout(app.size)
        self.cheer = Cheer()
        self.cheered: Stage | Stage3D | None = None  # whose goal was reached (cheered once)
        self.into_pit: Motion | None = None  # a stroke's last move, ending in the level's gap

    @property
    def stage(self) -> Stage | Stage3D:
        return self.demo_stage if self.mode == DEMO and self.demo_stage else self.work

    def enter(self, **options: object) -> None:
        """Back from another screen: the press that left was seen there, not here."""
        self.pointer = PointerInput(self.pens())
        self.on_button = False
        self.pressing = set()

    # --- input ----------------------------------------------------------------------------
    def pens(self) -> int:
        """How many pens may draw at once: one per character (one in 3D)."""
        return len(self.work.actors) if isinstance(self.work, Stage) else 1

    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type == pygame.KEYDOWN:
            self.key(event)
            return
        if event.type == pygame.DROPFILE:
            self.app.open_file(Path(event.file))
            return
        self.pointer.limit = self.pens()
        for pen in self.pointer.handle(event, stamp, self.app.size):
            self.pen(pen)

    def key(self, event: pygame.event.Event) -> None:
        ctrl = bool(event.mod & pygame.KMOD_CTRL)
        shift = bool(event.mod & pygame.KMOD_SHIFT)
        self.wake()
        if ctrl and event.key == pygame.K_z:
            self.redo() if shift else self.undo()
        elif ctrl and event.key == pygame.K_y:
            self.redo()
        elif ctrl and event.key == pygame.K_s:
            self.app.save_now(self.work)
        elif ctrl and event.key == pygame.K_o:
            self.app.switch("open")
        elif event.key in ORBIT_KEYS and isinstance(self.work, Stage3D):
            self.work.orbit(*ORBIT_KEYS[event.key])
            self.app.autosave(self.work)  # the camera is part of the session
        elif event.key in (pygame.K_F1, pygame.K_QUESTION) or event.unicode == "?":
            self.app.switch("help")

    def pen(self, pen: PenEvent) -> None:
        if isinstance(self.work, Stage):
            self._pen_2d(pen)
            return
        if pen.kind == "down" and self._pressed(pen):
            return
        if self.on_button:
            self.on_button = pen.kind != "up"
            return
        stage = self.work
        if pen.kind == "down" and not self.page.room_for_a_stroke(stage.drawing.strokes):
            self.turn_page()
            stage = self.work
        x, y = stage.view.to_scene(pen.x, pen.y)
        t = stage.session_time(pen.t)
        if pen.kind == "down":
            self.page.begin(stage.drawing.strokes, t)
        elif pen.kind == "move" and stage.drawing_now and not self.page.fits(t):
            self.page_full(stage)          # the stroke ends here, as if the pen were lifted
            return
        elif pen.kind == "up":
            self.page.end()
        {"down": stage.pen_down, "move": stage.pen_move, "up": stage.pen_up}[pen.kind](x, y, t)

    def _pressed(self, pen: PenEvent) -> bool:
        """A pen went down: wake, and was it on a button (or the tap ending the demo)?"""
        was_demo = self.mode == DEMO
        self.wake()
        pressed = self.toolbar.press(pen.x, pen.y, self.app.now) or was_demo
        self.on_button = pressed
        if pressed or self.app.current is not self:
            return True
        self.hint.stop()           # the child draws: the hint has done its job
        if self.toolbar.expanded:  # drawing in the scene folds the second row away
            self.toolbar.toggle_more()
        return False

    def _pen_2d(self, pen: PenEvent) -> None:
        """A 2D stage: each pen its own stroke (its own page meter), driving its own
        character; a pen that went down on a button only presses it."""
        name = pen.pointer
        if pen.kind == "down":
            if self._pressed(pen):
                self.pages.pop(name, None)
                if self.on_button:
                    self.pressing.add(name)
                return
        if name in self.pressing:
            if pen.kind == "up":
                self.pressing.discard(name)
                self.on_button = bool(self.pressing)
            return
        stage = self.work
        assert isinstance(stage, Stage)
        if pen.kind == "down":
            if not stage.drawing_now and not self.page.room_for_a_stroke(stage.drawing.strokes):
                self.turn_page()
                stage = self.work
                assert isinstance(stage, Stage)
        elif name not in stage.pointers:
            return                          # its stroke was ended (undo, a full page...)
        x, y = stage.view.to_scene(pen.x, pen.y)
        t = stage.session_time(pen.t)
        if pen.kind == "down":
            others = tuple(stage.drawing.lives)   # strokes drawn at the same time count too
            if stage.pen_down(x, y, t, name) is None:
                return                      # every character is drawing: this pen draws not
            self.pages[name] = PageMeter(self.app.config.sketch)
            self.pages[name].begin(stage.drawing.strokes + others, t)
        elif pen.kind == "move":
            live_meter = self.pages.get(name)
            if live_meter is not None and not live_meter.fits(t):
                self.page_full(stage, name)  # the stroke ends here, as if the pen lifted
                return
            stage.pen_move(x, y, t, name)
        else:
            self.pages.pop(name, None)
            stage.pen_up(x, y, t, name)

    def page_full(self, stage, pointer: str = "pen") -> None:
        """The page holds no more (doodles/app/page.py): end the stroke at its last point."""
        live = stage.live_of(pointer) if isinstance(stage, Stage) else stage.drawing.live
        x, y, t = (live.points if hasattr(live, "points") else live)[-1]
        if isinstance(stage, Stage):
            stage.pen_up(float(x), float(y), float(t), pointer)
            self.pages.pop(pointer, None)
        else:
            stage.pen_up(float(x), float(y), float(t))
            self.page.end()
        self.app.toast.show("happy", "This page is full! Draw again to start a fresh one: "
                                     "this one is kept.", self.app.now)

    def turn_page(self) -> None:
        """A full page is saved under its own name (Open shows it); a fresh one starts."""
        stage = self.work
        self.app.save_quietly(stage)
        stage.clear()
        self.app.autosave(stage)
        self.app.toast.show("happy", "A fresh page! The full one is saved: the folder "
                                     "button opens it again.", self.app.now)

    def wake(self) -> None:
        """Someone is here: end the demo or the replay, start the idle count again."""
        self.idle_since = self.app.now
        if self.mode == DEMO:
            self.player = None
            self.demo_stage = None
            self.hint.start(self.app.now)  # "draw here", until the child does
        elif self.mode == PLAYING and self.player is not None:
            self.player.stop(self.work)
            self.player = None
        self.mode = DRAWING

    # --- actions (the buttons) ------------------------------------------------------------
    def undo(self) -> None:
        if self.work.undo():
            self.app.autosave(self.work)

    def redo(self) -> None:
        if self.work.redo():
            self.app.autosave(self.work)

    def clear(self) -> None:
        if self.work.clear():
            self.app.autosave(self.work)

    def replay(self) -> None:
        self.work.replay()

    @property
    def is_3d(self) -> bool:
        return isinstance(self.work, Stage3D)

    def _stage(self, level: str, character: str, three_d: bool | None = None,
               cast: Sequence[str] = ()) -> Stage | Stage3D:
        three_d = self.is_3d if three_d is None else three_d
        if three_d:     # the 3D stage has one character: the first
            return Stage3D(self.app.config, self.app.size, level, character)
        return Stage(self.app.config, self.app.size, level, character,
                     cast=tuple(cast) or None)

    def _probe(self, stage) -> None:
        """Draw a stage once off screen before it replaces the page: a level or character
        that cannot be drawn (a colour that is not one...) fails here, once, with the page
        kept, not in every frame after."""
        stage.draw(pygame.Surface(self.app.size), False, False)
        stage._world = None  # its cached view of the window, not of the scratch surface

    def toggle_3d(self) -> None:
        """The 3D button: the page in the other mode (same level, character and strokes;
        back in 2D the characters the scene had, each with its strokes)."""
        self.wake()
        old = self.work
        cast: tuple[str, ...] = ()
        if isinstance(old, Stage) and old.several:
            session = old.session()
            self.cast_2d = (old.cast, session.strokes, session.drives)
        elif isinstance(old, Stage3D) and self.cast_2d is not None:
            cast = self.cast_2d[0]
        self._switch(old.level, old.character_name, not self.is_3d, cast)

    def _cast_drives(self, new, strokes) -> tuple[int, ...]:
        """Who drives each stroke on a 2D stage made from a 3D one: the strokes the scene
        had before 3D keep their characters, the ones drawn in 3D drive the first."""
        if self.cast_2d is None or not isinstance(new, Stage) or not new.several:
            return ()
        _, before, drives = self.cast_2d
        kept = 0
        while kept < min(len(before), len(strokes)) and tuple(before[kept]) == tuple(
                strokes[kept]):
            kept += 1
        return tuple(drives[:kept]) + (0,) * (len(strokes) - kept)

    def _switch(self, level: str, character: str, three_d: bool,
                cast: Sequence[str] = ()) -> bool:
        """Move the page onto a stage of another level, character(s) or mode: its strokes
        performed again there (by the characters they drove). Anything wrong with the
        level or a character (a broken file, whatever the error) is a message and the
        page stays as it was."""
        old = self.work
        try:
            new = self._stage(level, character, three_d, cast)
            session = old.session()
            strokes = session.strokes
            if isinstance(new, Stage3D):
                if isinstance(old, Stage3D) and (old.scene.width, old.scene.height) == (
                        new.scene.width, new.scene.height):   # the same view: kept
                    new.adopt(strokes, camera=old.session_camera, view=old.camera)
                else:
                    new.adopt(strokes)
            elif isinstance(old, Stage3D):
                new.adopt(strokes, drives=self._cast_drives(new, strokes))
            else:
                new.adopt(strokes, drives=session.drives)
            self._probe(new)
        except Exception as exc:  # noqa: BLE001 - any broken file: a message, the page kept
            self.app.say_unusable(exc, "That one could not be used, so your drawing stays.")
            return False
        self.work = new
        self.pages.clear()
        self.pointer.limit = self.pens()
        if isinstance(new, Stage):
            self.cast_2d = None
        self.app.autosave(new)
        return True

    def orbit(self) -> None:
        if isinstance(self.work, Stage3D):
            self.work.orbit(ORBIT_BUTTON_DEG)
            self.app.autosave(self.work)

    def toggle(self, name: str) -> None:
        setattr(self.options, name, not getattr(self.options, name))

    def play(self, session: Session) -> None:
        """Replay a session's strokes into a fresh stage of its level (`main.py play`)."""
        from .player import StrokePlayer

        self.wake()
        stage = self._stage(session.level, session.character, session.mode == "3d",
                            session.cast)
        if isinstance(stage, Stage3D):
            stage.camera = stage.load_camera(session)
        self.work = stage
        drives = session.drives if isinstance(stage, Stage) and stage.several else ()
        self.player = StrokePlayer(session.strokes, self.app.config.app, drives=drives)
        self.mode = PLAYING

    def open(self, session: Session) -> None:
        """Show an opened session at once and replay its moves (undo brings back the old
        page when the level, character and mode are the same; the autosave rotation keeps
        it in any case). Raises whatever building the stage raises, page untouched."""
        self.wake()
        three_d = session.mode == "3d"
        if three_d or (session.level, session.cast, three_d) != (
            self.work.level, self._cast_of(self.work), self.is_3d
        ):
            stage = self._stage(session.level, session.character, three_d, session.cast)
        else:
            stage = self.work  # a 2D load changes nothing until its strokes are all read
        stage.load(session)
        self._probe(stage)
        self.work = stage
        self.app.autosave(stage)

    def restore(self, session: Session) -> None:
        """The page as it was when the app last closed (its autosave): the character stands
        where the strokes leave it; undo takes them back one by one. Raises, page untouched."""
        stage = self._stage(session.level, session.character, session.mode == "3d",
                            session.cast)
        if isinstance(stage, Stage3D):
            camera = stage.load_camera(session)
            stage.adopt(session.strokes, replay=False, camera=camera, view=camera)
        else:
            stage.adopt(session.strokes, replay=False, drives=session.drives)
        self._probe(stage)
        self.work = stage
        self.pointer.limit = self.pens()

    @staticmethod
    def _cast_of(stage) -> tuple[str, ...]:
        return stage.cast if isinstance(stage, Stage) else (stage.character_name,)

    def choose_level(self, level: str) -> bool:
        """Another level under the same drawing."""
        self.wake()
        if level == self.work.level:
            return True
        return self._switch(level, self.work.character_name, self.is_3d,
                            self._cast_of(self.work) if isinstance(self.work, Stage) else ())

    def choose_character(self, character: str) -> bool:
        """Another character for the same drawing ("replace"): a stage of its own, so
        max_step_length and jump_threshold follow its legs (doodles.services.scene), the
        strokes read again. In a scene of several it replaces the character the newest
        stroke drove."""
        self.wake()
        work = self.work
        if isinstance(work, Stage) and work.several:
            cast = list(work.cast)
            cast[work.last_driven] = character
            return self._switch(work.level, cast[0], False, cast)
        return self._switch(work.level, character, self.is_3d)

    def can_add(self) -> bool:
        """Is there room for one more character ("add": 2D, up to four)?"""
        return isinstance(self.work, Stage) and len(self.work.actors) < MAX_CHARACTERS

    def add_character(self, character: str) -> bool:
        """"Add": one more character in the scene, standing at its own start; the strokes
        drawn so far keep their characters, and the next stroke from its feet drives it."""
        self.wake()
        work = self.work
        if not self.can_add():
            self.app.toast.show("sad", f"A scene holds {MAX_CHARACTERS} characters at most, "
                                       "in 2D.", self.app.now)   # the sheet's NO_ROOM
            return False
        assert isinstance(work, Stage)
        cast = (*work.cast, character)
        if not self._switch(work.level, cast[0], False, cast):
            return False
        assert isinstance(self.work, Stage)
        self.work.last_driven = len(cast) - 1
        return True

    @property
    def finished(self) -> bool:
        """Nothing left to replay or perform (headless `play` stops here)."""
        return self.mode != PLAYING and not self._busy(self.work) and not self.work.drawing_now

    @staticmethod
    def _busy(stage) -> bool:
        return stage.busy if isinstance(stage, Stage) else stage.performer.busy

    # --- stepping -------------------------------------------------------------------------
    def update(self, dt: float) -> None:
        replaying = self.mode == PLAYING
        if self.player is None and isinstance(self.work, Stage):
            for name in list(self.work.pointers):    # pens held still send nothing: ask
                self.work.pen_wait(self.work.session_time(self.app.now), name)
        if self.player is not None:
            self.player.update(self.stage, dt)
            if self.player.done and not self.stage.drawing_now:
                self.player = None
                if self.mode == PLAYING:
                    self.mode = DRAWING
        speed = self.app.config.app.slow_motion if self.options.slow else 1.0
        self.stage.update(dt, speed)
        for kind in self.stage.started:
            self.app.sound.for_motion(kind)
        if self.stage.started and not isinstance(self.stage, Stage3D):
            self._check_goal()
            if self.stage is self.work:
                self._pit_hint_now()
        self.stage.started.clear()
        self._uncheer()
        if self.cheer.update(dt):
            self.app.sound.play("spring")
        if self.work.finished:
            if not replaying and isinstance(self.work, Stage):
                self._pit_hint(self.work.finished)
            self.work.finished.clear()
            if not replaying:  # a replay is not new work
                self.app.autosave(self.work)
        self._idle(dt)

    def _check_goal(self) -> None:
        """A motion just begun does what the level asks: burst when it ends (once; by any
        of the scene's characters)."""
        stage = self.stage
        goal = stage.scene.goal
        if goal is None or self.cheered is stage or not isinstance(stage, Stage):
            return
        for performer in stage.performers:
            run = performer.run
            if run is None or not goal_reached(goal, (run.motion,)):
                continue
            self.cheered = stage
            speed = self.app.config.app.slow_motion if self.options.slow else 1.0
            left_s = max(0.0, run.t_end - performer.t) / max(speed, 1e-3)
            self.cheer.burst(stage.view.px(*goal_point(goal, stage.scene)), left_s)
            return

    def _pit_hint(self, strokes) -> None:
        """A stroke that ends in the gap of a jump-over level: say how to get out, as its
        last move begins (the third outside review of issue 16: the character was left in
        the pit, no word)."""
        goal = self.work.scene.goal
        if goal is None or goal.kind != "jump_over" or self.cheered is self.work:
            return
        for record in strokes:
            if record.motions and goal.from_x < record.motions[-1].end[0] < goal.to_x:
                self.into_pit = record.motions[-1]

    def _pit_hint_now(self) -> None:
        """The move that ends in the pit has begun: the hint shows while it lands."""
        if self.into_pit is None or self.cheered is self.work or not isinstance(self.work, Stage):
            return
        for performer in self.work.performers:
            if performer.run is not None and performer.run.motion == self.into_pit:
                self.into_pit = None
                self.app.toast.show("parabola", PIT_HINT, self.app.now)
                return

    def _uncheer(self) -> None:
        """Undone or cleared: the goal can be reached, and cheered, again."""
        stage = self.stage
        if self.cheered is stage and not stage.drawing_now and not goal_reached(
            stage.scene.goal, stage.drawing.motions()
        ):
            self.cheered = None

    def _idle(self, dt: float) -> None:
        if self.work.drawing_now:
            self.idle_since = self.app.now
        if self.work.drawing_now or not self.app.demo_files:
            return
        if self.mode == DRAWING and self.idle_left() <= 0.0:
            self.start_demo()
        elif self.mode == DEMO and self.player is None and not self._busy(self.stage):
            self.rest_s += dt
            if self.rest_s >= DEMO_REST_S:
                self.start_demo()

    def idle_left(self) -> float:
        """Seconds until the idle demo starts (when nobody touches anything)."""
        return self.app.config.app.idle_demo_s - (self.app.now - self.idle_since)

    def wake_in(self, now: float) -> float | None:
        """0 while anything moves or is drawn; else the time to the next thing that will
        change on its own (the flash of a button, the idle demo), None if only a touch
        will (doodles/app/app.py sleeps until then)."""
        stage = self.stage
        if (self.mode != DRAWING or self.player is not None or stage.drawing_now
                or self._busy(stage) or self.cheer.active or self.hint.on
                or stage.finished or stage.started
                or (self.options.trail and any(
                    p.trail for p in getattr(stage, "performers", [stage.performer])))):
            return 0.0
        flash = self.toolbar.flash_left(now)
        if flash > 0.0:
            return flash
        if not self.app.demo_files:
            return None
        return max(0.0, self.idle_left())

    def start_demo(self) -> None:
        """Play the next bundled session on a stage of its own."""
        from .player import StrokePlayer

        files: Sequence[Path] = self.app.demo_files
        for _ in range(len(files)):
            path = files[self.demo_index % len(files)]
            self.demo_index += 1
            try:
                session = load_session(path)
                stage = Stage(self.app.config, self.app.size, session.level, session.character,
                              cast=session.cast)
            except Exception:  # noqa: BLE001 - a broken demo is skipped, whatever is wrong
                continue
            self.demo_stage, self.mode, self.rest_s = stage, DEMO, 0.0
            self.player = StrokePlayer(session.strokes, self.app.config.app,
                                       drives=session.drives if stage.several else ())
            return

    def resize(self, size: tuple[int, int]) -> None:
        self.toolbar.layout(size)
        for stage in (self.work, self.demo_stage):
            if stage is not None:
                stage.resize(size)

    def message_top(self) -> int | None:
        """Messages under the toolbar, in the sky: near the bottom they covered the
        character's feet and the ground line where the child draws (the third outside
        review of issue 16: "Saved!" for 1.5 s)."""
        return self.toolbar.height + self.toolbar.gap

    # --- drawing --------------------------------------------------------------------------
    def draw(self, surface: pygame.Surface) -> None:
        self.stage.draw(surface, self.options.parabolae, self.options.trail)
        self.cheer.draw(surface, self.stage.view.scale)
        if self.mode == DRAWING and self.hint.on:
            self.hint.draw(surface, self.stage, self.app.now)
        self.toolbar.draw(surface, self.app.now)
        if self.mode == DEMO:
            self._demo_badge(surface)

    def _demo_badge(self, surface: pygame.Surface) -> None:
        """A pulsing finger in the corner: touch anywhere to draw (a picture, no words)."""
        scale = ui_scale(surface.get_size())
        phase = (self.app.now * 1.5) % 1.0
        r = round(58 * scale)
        margin = r + round(24 * scale)
        x, y = surface.get_width() - margin, surface.get_height() - margin
        ring = round(r * (1.0 + 0.35 * phase))
        pygame.draw.circle(surface, palette.faded(palette.ORANGE, phase), (x, y), ring,
                           max(2, round(6 * scale * (1.0 - phase))))
        pygame.draw.circle(surface, palette.PRESSED, (x, y), r)
        pygame.draw.circle(surface, palette.PANEL_EDGE, (x, y), r, max(2, round(3 * scale)))
        ICONS["touch"](surface, pygame.Rect(x - r * 0.7, y - r * 0.72, r * 1.4, r * 1.4),
                       palette.INK)
