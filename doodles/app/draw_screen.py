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
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pygame

from doodles.io.session import Session, load_session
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

    @property
    def stage(self) -> Stage | Stage3D:
        return self.demo_stage if self.mode == DEMO and self.demo_stage else self.work

    def enter(self, **options: object) -> None:
        """Back from another screen: the press that left was seen there, not here."""
        self.pointer = PointerInput()
        self.on_button = False

    # --- input ----------------------------------------------------------------------------
    def handle(self, event: pygame.event.Event, stamp: float) -> None:
        if event.type == pygame.KEYDOWN:
            self.key(event)
            return
        if event.type == pygame.DROPFILE:
            self.app.open_file(Path(event.file))
            return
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
        if pen.kind == "down":
            was_demo = self.mode == DEMO
            self.wake()
            self.on_button = self.toolbar.press(pen.x, pen.y, self.app.now) or was_demo
            if self.on_button or self.app.current is not self:
                return
            self.hint.stop()           # the child draws: the hint has done its job
            if self.toolbar.expanded:  # drawing in the scene folds the second row away
                self.toolbar.toggle_more()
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

    def page_full(self, stage) -> None:
        """The page holds no more (doodles/app/page.py): end the stroke at its last point."""
        live = stage.drawing.live
        x, y, t = (live.points if hasattr(live, "points") else live)[-1]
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

    def _stage(self, level: str, character: str,
               three_d: bool | None = None) -> Stage | Stage3D:
        three_d = self.is_3d if three_d is None else three_d
        kind = Stage3D if three_d else Stage
        return kind(self.app.config, self.app.size, level, character)

    def _probe(self, stage) -> None:
        """Draw a stage once off screen before it replaces the page: a level or character
        that cannot be drawn (a colour that is not one...) fails here, once, with the page
        kept, not in every frame after."""
        stage.draw(pygame.Surface(self.app.size), False, False)
        stage._world = None  # its cached view of the window, not of the scratch surface

    def toggle_3d(self) -> None:
        """The 3D button: the page in the other mode (same level, character and strokes)."""
        self.wake()
        self._switch(self.work.level, self.work.character_name, not self.is_3d)

    def _switch(self, level: str, character: str, three_d: bool) -> bool:
        """Move the page onto a stage of another level, character or mode: its strokes
        performed again there. Anything wrong with the level or the character (a broken
        file, whatever the error) is a message and the page stays as it was."""
        old = self.work
        try:
            new = self._stage(level, character, three_d)
            strokes = old.session().strokes
            if isinstance(new, Stage3D):
                if isinstance(old, Stage3D) and (old.scene.width, old.scene.height) == (
                        new.scene.width, new.scene.height):   # the same view: kept
                    new.adopt(strokes, camera=old.session_camera, view=old.camera)
                else:
                    new.adopt(strokes)
            else:
                new.adopt(strokes)
            self._probe(new)
        except Exception as exc:  # noqa: BLE001 - any broken file: a message, the page kept
            self.app.say_unusable(exc, "That one could not be used, so your drawing stays.")
            return False
        self.work = new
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
        stage = self._stage(session.level, session.character, session.mode == "3d")
        if isinstance(stage, Stage3D):
            stage.camera = stage.load_camera(session)
        self.work = stage
        self.player = StrokePlayer(session.strokes, self.app.config.app)
        self.mode = PLAYING

    def open(self, session: Session) -> None:
        """Show an opened session at once and replay its moves (undo brings back the old
        page when the level, character and mode are the same; the autosave rotation keeps
        it in any case). Raises whatever building the stage raises, page untouched."""
        self.wake()
        three_d = session.mode == "3d"
        if three_d or (session.level, session.character, three_d) != (
            self.work.level, self.work.character_name, self.is_3d
        ):
            stage = self._stage(session.level, session.character, three_d)
        else:
            stage = self.work  # a 2D load changes nothing until its strokes are all read
        stage.load(session)
        self._probe(stage)
        self.work = stage
        self.app.autosave(stage)

    def restore(self, session: Session) -> None:
        """The page as it was when the app last closed (its autosave): the character stands
        where the strokes leave it; undo takes them back one by one. Raises, page untouched."""
        stage = self._stage(session.level, session.character, session.mode == "3d")
        if isinstance(stage, Stage3D):
            camera = stage.load_camera(session)
            stage.adopt(session.strokes, replay=False, camera=camera, view=camera)
        else:
            stage.adopt(session.strokes, replay=False)
        self._probe(stage)
        self.work = stage

    def choose_level(self, level: str) -> bool:
        """Another level under the same drawing."""
        self.wake()
        if level == self.work.level:
            return True
        return self._switch(level, self.work.character_name, self.is_3d)

    def choose_character(self, character: str) -> bool:
        """Another character for the same drawing: a stage of its own, so max_step_length
        and jump_threshold follow its legs (doodles.world.build), the strokes read again."""
        self.wake()
        return self._switch(self.work.level, character, self.is_3d)

    @property
    def finished(self) -> bool:
        """Nothing left to replay or perform (headless `play` stops here)."""
        return self.mode != PLAYING and not self.work.performer.busy and not self.work.drawing_now

    # --- stepping -------------------------------------------------------------------------
    def update(self, dt: float) -> None:
        replaying = self.mode == PLAYING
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
        self.stage.started.clear()
        self._uncheer()
        if self.cheer.update(dt):
            self.app.sound.play("spring")
        if self.work.finished:
            self.work.finished.clear()
            if not replaying:  # a replay is not new work
                self.app.autosave(self.work)
        self._idle(dt)

    def _check_goal(self) -> None:
        """A motion just begun does what the level asks: burst when it ends (once)."""
        stage = self.stage
        run, goal = stage.performer.run, stage.scene.goal
        if run is None or goal is None or self.cheered is stage or not goal_reached(
                goal, (run.motion,)):
            return
        self.cheered = stage
        speed = self.app.config.app.slow_motion if self.options.slow else 1.0
        left_s = max(0.0, run.t_end - stage.performer.t) / max(speed, 1e-3)
        self.cheer.burst(stage.view.px(*goal_point(goal, stage.scene)), left_s)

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
        elif self.mode == DEMO and self.player is None and not self.stage.performer.busy:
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
                or stage.performer.busy or self.cheer.active or self.hint.on
                or stage.finished or stage.started
                or (self.options.trail and stage.performer.trail)):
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
                stage = Stage(self.app.config, self.app.size, session.level, session.character)
            except Exception:  # noqa: BLE001 - a broken demo is skipped, whatever is wrong
                continue
            self.demo_stage, self.mode, self.rest_s = stage, DEMO, 0.0
            self.player = StrokePlayer(session.strokes, self.app.config.app)
            return

    def resize(self, size: tuple[int, int]) -> None:
        self.toolbar.layout(size)
        for stage in (self.work, self.demo_stage):
            if stage is not None:
                stage.resize(size)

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
