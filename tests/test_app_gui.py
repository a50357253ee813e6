"""Issue 17 through a real X server (Xvfb) and real pointer input (xdotool): the app as a
child meets it. After the demo a hint is shown; a stroke drawn in 3D is coloured and the
character moves before pen-up; at 800x600, 1280x720 and 1920x1080 every button is on
the screen (the screenshots are kept in $DOODLES_GUI_SHOTS when it is set, to look at).

Slow (an app start per case): .ci/run runs it with the slow checks. It needs Xvfb,
xdotool and ImageMagick's import (apt-get install -y xvfb xdotool imagemagick).
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pygame
import pytest
from app_helpers import make_app

from doodles.app import palette

ROOT = Path(__file__).resolve().parent.parent
TOOLS = ("Xvfb", "xdotool", "import")
HEAD_LEAN_PX = 15.0      # a head leans this far past the feet it stands on (the default character)
pytestmark = [pytest.mark.slow, pytest.mark.skipif(
    any(shutil.which(t) is None for t in TOOLS), reason="needs Xvfb, xdotool and import")]


class Screen:
    """An Xvfb display with the app running in it."""

    def __init__(self, size: tuple[int, int], home: Path) -> None:
        self.size = size
        self.app = None
        self.window = ""
        # Xvfb picks a free display itself and says which (-displayfd): two test workers
        # that chose the same free-looking number raced, and one drove the other's app
        # (its window then vanished under it: BadWindow, CI at 5071850).
        read, write = os.pipe()
        self.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0",
                                      f"{size[0]}x{size[1]}x24", "-nolisten", "tcp"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                     pass_fds=(write,))
        os.close(write)
        self.told = read  # open while it runs: it writes the number again on each reset
        ready, _, _ = select.select([read], [], [], 30)
        number = os.read(read, 16).decode().strip() if ready else ""
        assert number.isdigit(), f"Xvfb gave no display ({number!r})"
        self.display = f":{number}"
        env = {k: v for k, v in os.environ.items() if k != "SDL_VIDEODRIVER"}
        env.update(DISPLAY=self.display, SDL_AUDIODRIVER="dummy", MOTION_DOODLES_HOME=str(home))
        self.env = env
        for _ in range(200):  # the number comes a moment before the server takes clients
            if self.x("xdotool", "getdisplaygeometry", check=False).returncode == 0:
                break
            time.sleep(0.05)
        self.app = subprocess.Popen([sys.executable, str(ROOT / "main.py")], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        self.window = self.find_window()
        time.sleep(1.0)

    def find_window(self) -> str:
        """The app's own window (by its process, never another's on the display)."""
        found = self.x("xdotool", "search", "--sync", "--onlyvisible", "--pid",
                       str(self.app.pid), timeout=60)
        return found.stdout.split()[-1]

    def x(self, *cmd: str, check: bool = True, timeout: float = 20):
        done = subprocess.run(cmd, env=self.env, capture_output=True, text=True,
                              timeout=timeout)
        if "BadWindow" in done.stderr and self.window in cmd:
            # the window we knew was replaced (CI at 5071850 once): ask for it again
            old, self.window = self.window, self.find_window()
            cmd = tuple(self.window if c == old else c for c in cmd)
            done = subprocess.run(cmd, env=self.env, capture_output=True, text=True,
                                  timeout=timeout)
        if check and done.returncode:
            alive = self.app is None or self.app.poll() is None
            why = "" if alive else self.app.stderr.read().decode(errors="replace")[-2000:]
            raise AssertionError(f"{' '.join(cmd)}: {done.stderr.strip()} "
                                 f"(the app {'runs' if alive else 'ended: ' + why})")
        return done

    def resize(self, size: tuple[int, int]) -> None:
        self.x("xdotool", "windowmove", self.window, "0", "0")
        self.x("xdotool", "windowsize", self.window, str(size[0]), str(size[1]))
        time.sleep(0.8)

    def move(self, x: float, y: float) -> None:
        self.x("xdotool", "mousemove", "--window", self.window, str(int(x)), str(int(y)))

    def tap(self, x: float, y: float) -> None:
        self.move(x, y)
        self.x("xdotool", "click", "1")
        time.sleep(0.3)

    def shot(self, name: str, keep: Path) -> np.ndarray:
        """The screen as an array [x, y, rgb] (pygame's order)."""
        path = keep / f"{name}.png"
        self.x("import", "-window", "root", str(path))
        shots = os.environ.get("DOODLES_GUI_SHOTS")
        if shots:
            Path(shots).mkdir(parents=True, exist_ok=True)
            shutil.copy(path, Path(shots) / path.name)
        return pygame.surfarray.array3d(pygame.image.load(str(path)))

    def close(self) -> None:
        if getattr(self, "app", None) is not None:
            self.app.terminate()
            try:
                self.app.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.app.kill()
        if getattr(self, "xvfb", None) is not None:
            self.xvfb.terminate()
            self.xvfb.wait(timeout=10)
            os.close(self.told)


def layout(tmp_path: Path, size: tuple[int, int], three_d: bool = False) -> dict:
    """Where the app puts its buttons in a window of this size (the same code, headless),
    with the "more" row open: name -> rect."""
    app = make_app(tmp_path / "layout", size=size)
    try:
        toolbar = app.draw_screen.toolbar
        if three_d:
            app.draw_screen.toggle_3d()
        toolbar.toggle_more()
        return {b.name: b.rect.copy() for b in toolbar.visible()}
    finally:
        app.close()


def count(shot: np.ndarray, colour, top: int = 0) -> int:
    return int((shot[:, top:] == colour).all(axis=2).sum())


@pytest.fixture
def screen(tmp_path):
    made = []

    def start(size=(1280, 720)):
        s = Screen.__new__(Screen)
        made.append(s)
        s.__init__(size, tmp_path / "home")
        return s

    yield start
    for s in made:
        s.close()


def test_after_the_demo_a_hint_is_shown_and_3d_is_live_before_pen_up(screen, tmp_path):
    s = screen((1280, 720))
    s.resize((1280, 720))
    time.sleep(2.0)                                     # an empty page: the demo plays
    s.tap(640, 400)                                     # the tap that ends the demo
    time.sleep(0.6)
    first = s.shot("hint-1", tmp_path)
    time.sleep(0.5)
    second = s.shot("hint-2", tmp_path)
    top = 130                                           # below the toolbar
    assert count(first, palette.ORANGE, top) > 60 and count(second, palette.ORANGE, top) > 60
    assert (first[:, top:] != second[:, top:]).any(axis=2).sum() > 50   # it moves
    assert count(first, palette.BLUE, top) == 0         # and the tap drew nothing

    rects = layout(tmp_path, (1280, 720))
    s.tap(*rects["more"].center)
    s.tap(*rects["3d"].center)
    s.tap(*rects["more"].center)                        # the second row folds away
    time.sleep(0.5)
    # a chain of four step arcs, drawn slowly with the button held down
    xs = np.linspace(300, 700, 161)
    ys = 560 - 55 * np.abs(np.sin((xs - 300) / 100 * np.pi))
    s.move(xs[0], ys[0])
    s.x("xdotool", "mousedown", "1")
    heads = []
    for k, (x, y) in enumerate(zip(xs, ys)):
        s.move(x, y)
        time.sleep(0.012)
        if k in (8, 160):
            time.sleep(0.4)
            shot = s.shot(f"3d-drawing-{k}", tmp_path)
            head = np.argwhere((shot == (40, 40, 60)).all(axis=2))
            heads.append(head[:, 0].mean() if len(head) else None)
    held = s.shot("3d-before-pen-up", tmp_path)
    s.x("xdotool", "mouseup", "1")
    assert count(held, palette.BLUE, top) > 150         # coloured as read, pen still down
    assert None not in heads and abs(heads[1] - heads[0]) > 40   # it moved meanwhile...
    # ...onto the doodles it performs (x 300-700; shot[x, y]): its head may lean a little
    # behind the first point its feet stand on (297.8 px in one CI run under load, the
    # character just arrived at the stroke's start; 342 px alone)
    assert 300 - HEAD_LEAN_PX <= heads[1] <= 700 + HEAD_LEAN_PX


@pytest.mark.parametrize("size", [(800, 600), (1280, 720), (1920, 1080)])
def test_every_button_is_on_the_screen_at_common_sizes(screen, tmp_path, size):
    s = screen(size)
    s.resize(size)
    s.tap(size[0] // 2, size[1] // 2)                   # the demo ends
    rects = layout(tmp_path, size)
    s.tap(*rects["more"].center)
    time.sleep(0.5)
    shot = s.shot(f"buttons-{size[0]}x{size[1]}", tmp_path)
    assert shot.shape[:2] == size
    assert len(rects) == 16
    for name, rect in rects.items():
        assert pygame.Rect(0, 0, *size).contains(rect), name
        edge = tuple(shot[rect.centerx, rect.y + 1])
        assert edge == palette.PANEL_EDGE, (name, edge)  # its face is drawn where it is
