"""The app: one window, a fixed-timestep loop, screens switched by name (issue 4).

The loop (STYLE habit 1): read every event, stamping it with the clock; run the fixed
update steps the elapsed time calls for (at most max_catch_up_steps; the rest of a stall
is dropped); draw once; flip. Headless runs use the same loop with SDL's dummy video
driver, and a VirtualClock when uncapped, so they are deterministic and as fast as the
machine allows. Frame times (events + updates + draw + flip) are kept for the report.

Quiet when idle (issue 17): on the real clock, when the screen says nothing moves
(Screen.wake_in), the loop sleeps in pygame.event.wait until the next input event or the
next timer (the idle demo, a message to take away, at most REST_MAX_S), so a window
left alone costs next to nothing; the event that wakes it is handled in the very next
frame, stamped when it came. The saver's thread posts WAKE when a save is done.
"""

from __future__ import annotations

import gc
import queue
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import pygame

from doodles.config import Config
from doodles.errors import DataError
from doodles.io.atomic import clean_stale_temps
from doodles.io.session import Session
from doodles.places import user_characters_dir, user_sessions_dir

from .character_screen import CharacterScreen
from .character_sheet import CharacterSheet
from .cheat import HelpSheet
from .clock import RealClock, VirtualClock
from .draw_screen import DrawScreen
from .screen import Screen
from .sheets import FileSheet, LevelSheet
from .sound import Sounds
from .stage import Stage
from .stage3d import Stage3D
from .stats import FrameStats
from .store import AUTOSAVE_NAME, Saver, autosave_paths, new_save_path, open_session
from .widgets import Toast

TITLE = "Motion Doodles"
SWITCH_INTERVAL_S = 0.001  # the saver's thread gives the GIL back quickly: frames stay even
REST_MAX_S = 1.0  # a quiet loop asks the screen again this often (draws only if it must)
WAKE = pygame.event.custom_type()  # "a report is waiting" (posted by the saver's thread)


@dataclass
class AppOptions:
    headless: bool = False
    uncapped: bool = False
    sound: bool = True
    sessions_dir: Path = field(default_factory=user_sessions_dir)
    demo_files: list[Path] = field(default_factory=list)
    size: tuple[int, int] | None = None


def fit_desktop(size: tuple[int, int]) -> tuple[int, int]:
    """The window's first size: the configured one, cut to the desktop when that is
    smaller (an 800x600 screen gets an 800x600 window, not a 1280x720 one cut off)."""
    try:
        desktop = pygame.display.get_desktop_sizes()[0]
    except (pygame.error, IndexError):
        return size
    if desktop[0] <= 0 or desktop[1] <= 0:
        return size
    return min(size[0], desktop[0]), min(size[1], desktop[1])


class App:
    """The window (or a headless surface), the screens and the loop."""

    def __init__(self, config: Config, options: AppOptions) -> None:
        self.config, self.options = config, options
        params = config.app
        size = options.size or (params.window_width_px, params.window_height_px)
        flags = 0 if options.headless else pygame.RESIZABLE
        pygame.display.init()
        pygame.font.init()
        if not options.headless and options.size is None:
            size = fit_desktop(size)
        self.window = pygame.display.set_mode(size, flags)
        self.fullscreen = False
        pygame.display.set_caption(TITLE)
        self.clock = VirtualClock(params.fps_cap) if options.uncapped else RealClock(params.fps_cap)
        self.now = self.clock.now()
        self.sessions_dir = options.sessions_dir
        for folder in (self.sessions_dir, user_characters_dir()):
            if folder is not None:  # a kill -9 mid-save left a temporary file: ours, gone
                clean_stale_temps(folder)
        self.demo_files = list(options.demo_files)
        self.sound = Sounds(params.sample_rate_hz, params.volume, enabled=options.sound)
        self.toast = Toast(params.toast_s)
        self.reports: queue.SimpleQueue = queue.SimpleQueue()
        self.saver = Saver(self._report)
        self.stats = FrameStats()
        self.running = True
        self.screens: dict[str, Screen] = {}
        self.screens["draw"] = DrawScreen(self)
        self.screens["help"] = HelpSheet(self)
        self.screens["open"] = FileSheet(self)
        self.screens["level"] = LevelSheet(self)
        self.screens["character"] = CharacterScreen(self)
        self.screens["characters"] = CharacterSheet(self)
        self.current: Screen = self.screens["draw"]
        self.current.enter()
        self._last = self.clock.now()
        self._lag = 0.0
        self._held: list[tuple[pygame.event.Event, float]] = []  # woke a rest, stamped
        self.rests = 0  # how often the loop slept for want of anything to show
        self._old_interval = sys.getswitchinterval()
        sys.setswitchinterval(SWITCH_INTERVAL_S)
        gc.collect()
        gc.freeze()  # start-up objects (controllers, samples, fonts) leave the GC's scans

    @property
    def size(self) -> tuple[int, int]:
        return self.window.get_size()

    @property
    def draw_screen(self) -> DrawScreen:
        return self.screens["draw"]  # type: ignore[return-value]

    def switch(self, name: str, **options: object) -> None:
        """Leave the current screen and enter the one called name."""
        self.current.exit()
        self.current = self.screens[name]
        self.current.enter(**options)

    # --- the loop -------------------------------------------------------------------------
    def frame(self) -> None:
        """One pass of the loop: events, fixed updates, one draw."""
        start = time.perf_counter()
        held, self._held = self._held, []
        for event, stamp in held:
            self.now = stamp
            self.handle(event)
        for event in pygame.event.get():
            self.now = self.clock.now()
            self.handle(event)
        self.now = self.clock.now()
        dt = 1.0 / self.config.app.update_hz
        self._lag += self.now - self._last
        self._last = self.now
        steps = 0
        while self._lag >= dt - 1e-9 and steps < self.config.app.max_catch_up_steps:
            self.current.update(dt)
            self._lag -= dt
            steps += 1
        if steps == self.config.app.max_catch_up_steps:
            self._lag = min(self._lag, dt)  # drop the rest of a stall
        self._reports()
        self.current.draw(self.window)
        self.toast.draw(self.window, self.now, self.current.message_top())
        pygame.display.flip()
        spent = time.perf_counter() - start
        self.stats.add(spent)
        self.clock.frame_done(spent)

    def run(self, until=None, max_frames: int | None = None) -> FrameStats:
        """Loop until the window closes, until() is true, or max_frames have been drawn."""
        frames = 0
        while self.running and (max_frames is None or frames < max_frames):
            self.frame()
            frames += 1
            if until is not None and until():
                break
            self.rest()
        return self.stats

    def rest(self) -> float:
        """Nothing moves: wait for the next event or timer (real clock only; a virtual
        clock's run is as fast as it can be). No frame is drawn until one comes: every
        REST_MAX_S the screen is asked again, in case something changed unseen. Returns
        the seconds slept."""
        if not isinstance(self.clock, RealClock) or not self.running:
            return 0.0
        before = now = self.clock.now()
        while True:
            timeout = self._quiet_for(now)
            if timeout is None or timeout <= 0.0:
                break
            event = pygame.event.wait(max(1, int(min(timeout, REST_MAX_S) * 1000.0 + 0.999)))
            now = self.clock.now()
            self.now = now
            if event.type != pygame.NOEVENT:
                self._held.append((event, now))
                break
        if now == before:
            return 0.0
        self.rests += 1
        self._last = now      # nothing was moving: no updates to catch up on, but one
        self._lag = 1.0 / self.config.app.update_hz   # step now (a timer is due)
        self.clock.restart()  # the frame the event wakes runs now, not a period late
        return now - before

    def _quiet_for(self, now: float) -> float | None:
        """Seconds the loop may sleep now: 0 when something moves or waits to be shown
        (a report), else until the screen's next timer or the message's end (None: no
        end)."""
        if not self.reports.empty():
            return 0.0
        timers = [self.current.wake_in(now)]
        if self.toast.visible(now):
            timers.append(self.toast.until - now)
        elif self.toast.drawn:
            return 0.0                       # a message just ended: a frame takes it away
        if 0.0 in timers:
            return 0.0
        known = [t for t in timers if t is not None]
        return min(known) if known else float("inf")

    def _report(self, ok: bool, path: Path, problem: str | None) -> None:
        """The saver's thread: a save is done (the loop may be asleep: wake it)."""
        self.reports.put((ok, path, problem))
        try:
            pygame.event.post(pygame.event.Event(WAKE))
        except pygame.error:  # the display is already gone (closing): nothing to wake
            pass

    def handle(self, event: pygame.event.Event) -> None:
        if event.type == pygame.QUIT:
            self.running = False
        elif event.type == pygame.WINDOWSIZECHANGED:
            for screen in self.screens.values():
                screen.resize(self.size)
        elif event.type == pygame.KEYDOWN and event.key == pygame.K_F11:
            self.toggle_fullscreen()
        elif (
            event.type == pygame.KEYDOWN
            and self.toast.visible(self.now)
            and event.key == pygame.K_ESCAPE
        ):
            self.toast.hide()
        elif (
            event.type == pygame.KEYDOWN
            and event.key == pygame.K_ESCAPE
            and self.fullscreen
            and self.current is self.draw_screen
        ):
            self.toggle_fullscreen()  # the key everyone tries first (on a sheet it goes back)
        else:
            self.current.handle(event, self.now)

    def toggle_fullscreen(self) -> None:
        """F11: the same window, fullscreen at the desktop's size, or back to the size it
        had. Through SDL's own window call (pygame.Window): pygame.display.toggle_fullscreen()
        re-creates a resizable window that was resized (and crashed in SDL doing so), and
        set_mode with FULLSCREEN re-creates the window too."""
        try:
            with warnings.catch_warnings():  # pygame-ce 2.5 warns that it prefers Window's
                warnings.simplefilter("ignore", DeprecationWarning)  # own surface; not here
                window = pygame.Window.from_display_module()
            if self.fullscreen:
                window.set_windowed()
            else:
                window.set_fullscreen(desktop=True)
        except (pygame.error, AttributeError) as exc:
            self.toast.show("sad", f"Fullscreen is not possible here. ({exc})", self.now)
            return
        self.fullscreen = not self.fullscreen
        self.window = pygame.display.get_surface() or self.window
        for screen in self.screens.values():
            screen.resize(self.size)

    # --- saving and opening ---------------------------------------------------------------
    def autosave(self, stage: Stage | Stage3D) -> None:
        """The page on screen, as it is now (an empty page too: the autosave is never
        behind the screen; the older pages are kept by the rotation, doodles/app/store.py)."""
        if self.options.sessions_dir is not None:
            if isinstance(stage, Stage3D):
                self.saver.autosave(stage.level, stage.character_name, stage.records(),
                                    self.sessions_dir / AUTOSAVE_NAME, "3d",
                                    stage.session_camera.to_json())
                return
            self.saver.autosave(
                stage.level,
                stage.character_name,
                stage.drawing.strokes,
                self.sessions_dir / AUTOSAVE_NAME,
                cast=stage.cast if stage.several else (),
                drives=stage.drawing.drives if stage.several else (),
            )

    def save_now(self, stage: Stage | Stage3D) -> None:
        if not stage.drawing.strokes:
            self.toast.show("hourglass", "Nothing to save yet: draw something first!", self.now)
            return
        self.saver.save_session(stage.session(), new_save_path(self.sessions_dir))

    def save_quietly(self, stage: Stage | Stage3D) -> None:
        """Save the page under a new name with no "Saved!" (a failure is still said)."""
        if stage.drawing.strokes:
            self.saver.save_session(stage.session(), new_save_path(self.sessions_dir),
                                    quiet=True)

    def open_file(self, path: Path) -> None:
        """Open a session; a file that will not load or play (whatever is wrong in it) is a
        friendly message, work kept."""
        try:
            self.draw_screen.open(open_session(path))
        except Exception as exc:  # noqa: BLE001 - any broken file: a message, the page kept
            self.say_unusable(exc, "That file could not be opened, so your drawing stays.")

    def say_unusable(self, exc: BaseException, text: str) -> None:
        """A toast for a file that cannot be used: what happened for the child's parent, and
        the problem when the file's reader could say it (not a program's insides)."""
        why = f" ({exc.problem})" if isinstance(exc, DataError) else ""
        self.toast.show("sad", text + why, self.now)

    def restore_last(self) -> bool:
        """Put the page the app last closed with back (the newest autosave that opens; a
        damaged one is passed over, and said so). True when it has strokes."""
        if self.sessions_dir is None:
            return False
        why = None
        for path in autosave_paths(self.sessions_dir):
            if not path.is_file():
                continue
            try:
                session = open_session(path)
                self.draw_screen.restore(session)
            except Exception as exc:  # noqa: BLE001 - a damaged autosave: the one before it
                why = why or (exc.problem if isinstance(exc, DataError) else "it is damaged")
                continue
            if why is not None:
                self.toast.show("sad", f"The last drawing could not be opened ({why}); an "
                                       f"older one is back ({path.name}).", self.now)
            return bool(session.strokes)
        return False

    def play(self, session: Session) -> None:
        self.draw_screen.play(session)

    def _reports(self) -> None:
        while not self.reports.empty():
            ok, path, problem = self.reports.get()
            if ok:
                self.toast.show("happy", f"Saved! ({path.name})", self.now)
            else:
                self.toast.show(
                    "sad", f"Could not save {path.name}: {problem}. The drawing is still "
                           "here and the old file is safe.", self.now
                )

    def toggle_mute(self) -> None:
        self.sound.muted = not self.sound.muted

    def close(self) -> None:
        """End a stroke in progress, finish the saves, let pygame go."""
        work = self.draw_screen.work
        if isinstance(work, Stage) and work.drawing_now and self.draw_screen.mode == "drawing":
            for pointer in list(work.pointers):   # every stroke in progress, each kept
                live = work.live_of(pointer)
                if live is not None:
                    x, y, t = live.points[-1]
                    work.pen_up(float(x), float(y), float(t), pointer)
            self.autosave(work)
        elif work.drawing_now and self.draw_screen.mode == "drawing":  # a replay is not work
            live = work.drawing.live
            assert live is not None, "drawing_now: a stroke is in progress"
            x, y, t = live[-1] if isinstance(live, list) else live.points[-1]
            work.pen_up(x, y, t)
            self.autosave(work)
        self.saver.close()
        self.sound.close()
        sys.setswitchinterval(self._old_interval)
        pygame.display.quit()
