"""The drawing screen: the child draws, the character performs, the buttons act.

Its mode is an explicit state: DRAWING (the child's own work), DEMO (a bundled session
plays by itself on a separate stage while nobody draws; the child's work waits) or
PLAYING (a session's strokes are being replayed into the child's stage: `main.py play`).
Any press ends DEMO and PLAYING and then counts as usual.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pygame

from doodles.errors import DataError
from doodles.io.session import Session, load_session
from doodles.world.goals import goal_reached

from .cheer import Cheer, goal_point
from .pointer import PenEvent, PointerInput
from .screen import Screen
from .stage import Stage
from .stage3d import ORBIT_BUTTON_DEG, ORBIT_KEY_DEG, PITCH_KEY_DEG, Stage3D
from .toolbar import make_toolbar
from .widgets import get_font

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
        self.options = ViewOptions()
        self.work = Stage(app.config, app.size, level)
        self.demo_stage: Stage | None = None
        self.player = None
        self.mode = DRAWING
        self.idle_s = 0.0
        self.rest_s = 0.0
        self.demo_index = 0
        self.on_button = False
        self.toolbar = make_toolbar(self)
        self.toolbar.layout(app.size)
        self.cheer = Cheer()
        self.cheered: Stage | None = None  # the stage whose goal was reached (cheered once)

    @property
    def stage(self) -> Stage:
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
        elif event.key in ORBIT_KEYS and self.is_3d:
            self.work.orbit(*ORBIT_KEYS[event.key])
            self.app.autosave(self.work)  # the camera is part of the session
        elif event.key in (pygame.K_F1, pygame.K_QUESTION) or event.unicode == "?":
            self.app.switch("help")

    def pen(self, pen: PenEvent) -> None:
        if pen.kind == "down":
            self.wake()
            self.on_button = self.toolbar.press(pen.x, pen.y, self.app.now)
            if self.on_button or self.app.current is not self:
                return
        if self.on_button:
            self.on_button = pen.kind != "up"
            return
        stage = self.work
        x, y = stage.view.to_scene(pen.x, pen.y)
        t = stage.session_time(pen.t)
        {"down": stage.pen_down, "move": stage.pen_move, "up": stage.pen_up}[pen.kind](x, y, t)

    def wake(self) -> None:
        """Someone is here: end the demo or the replay, start the idle count again."""
        self.idle_s = 0.0
        if self.mode == DEMO:
            self.player = None
            self.demo_stage = None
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
        self.work.clear()

    def replay(self) -> None:
        self.work.replay()

    @property
    def is_3d(self) -> bool:
        return isinstance(self.work, Stage3D)

    def _stage(self, level: str, character: str, three_d: bool | None = None):
        three_d = self.is_3d if three_d is None else three_d
        kind = Stage3D if three_d else Stage
        return kind(self.app.config, self.app.size, level, character)

    def toggle_3d(self) -> None:
        """The 3D button: a fresh stage of the other mode (same level and character)."""
        self.wake()
        self.work = self._stage(self.work.level, self.work.character_name, not self.is_3d)

    def orbit(self) -> None:
        if self.is_3d:
            self.work.orbit(ORBIT_BUTTON_DEG)
            self.app.autosave(self.work)

    def toggle(self, name: str) -> None:
        setattr(self.options, name, not getattr(self.options, name))

    def play(self, session: Session) -> None:
        """Replay a session's strokes into a fresh stage of its level (`main.py play`)."""
        from .player import StrokePlayer

        self.wake()
        self.work = self._stage(session.level, session.character, session.mode == "3d")
        if session.mode == "3d":
            self.work.camera = self.work.load_camera(session)
        self.player = StrokePlayer(session.strokes, self.app.config.app)
        self.mode = PLAYING

    def open(self, session: Session) -> None:
        """Show an opened session at once and replay its moves (undo brings back the old)."""
        self.wake()
        three_d = session.mode == "3d"
        if (session.level, session.character, three_d) != (
            self.work.level, self.work.character_name, self.is_3d
        ):
            self.work = self._stage(session.level, session.character, three_d)
        self.work.load(session)

    def choose_level(self, level: str) -> None:
        self.wake()
        if level != self.work.level:
            self.work = self._stage(level, self.work.character_name)

    def choose_character(self, character: str) -> None:
        """Use another character from now on, standing on the ground: a fresh stage, so
        max_step_length and jump_threshold follow its legs (doodles.world.build)."""
        self.wake()
        self.work = self._stage(self.work.level, character)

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
        if run is None or self.cheered is stage or not goal_reached(goal, (run.motion,)):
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
        if self.work.drawing_now or not self.app.demo_files:
            return
        self.idle_s += dt
        if self.mode == DRAWING and self.idle_s >= self.app.config.app.idle_demo_s:
            self.start_demo()
        elif self.mode == DEMO and self.player is None and not self.stage.performer.busy:
            self.rest_s += dt
            if self.rest_s >= DEMO_REST_S:
                self.start_demo()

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
            except DataError:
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
        self.toolbar.draw(surface, self.app.now)
        if self.mode == DEMO:
            self._demo_badge(surface)

    def _demo_badge(self, surface: pygame.Surface) -> None:
        """A pulsing hand in the corner: touch anywhere to draw."""
        phase = (self.app.now * 2.0) % 2.0
        r = int(26 + 6 * abs(1.0 - phase))
        x, y = surface.get_width() - 70, surface.get_height() - 70
        pygame.draw.circle(surface, (255, 226, 140), (x, y), r + 10)
        pygame.draw.circle(surface, (90, 96, 110), (x, y), r + 10, 3)
        pygame.draw.circle(surface, (60, 60, 72), (x, y), 9)
        label = get_font(22).render("demo", True, (60, 60, 72))
        surface.blit(label, label.get_rect(midtop=(x, y + r + 12)))
