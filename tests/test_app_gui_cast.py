"""Issue 18 through a real X server (Xvfb, on a display it picks) and real pointer input:
two characters in the scene ("add" on the character sheet), a stroke drawn from each one's feet by
/work/shared/tools/xdraw.py's way of drawing (xdotool, each point at its time), both move;
the scene is saved (Ctrl+S, session version 2), the app is closed and started again, the
page is back, and the replay button plays it the same: each character ends where it did.

Slow (an app start per run): .ci/run runs it with the slow checks. It needs Xvfb, xdotool
and ImageMagick's import (apt-get install -y xvfb xdotool imagemagick). The screenshots
are kept in $DOODLES_GUI_SHOTS when it is set.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest
import test_app_gui as gui
from app_helpers import make_app
from test_app_gui import TOOLS, Screen, layout  # noqa: F401 - TOOLS: the skip's reason

from doodles.io.level import load_level
from doodles.io.session import load_session
from doodles.render.doodle import CAST_COLOURS

pytestmark = gui.pytestmark
SIZE = (1280, 720)    # the default level's own size: window px are scene px
STARTS = load_level("default").cast_starts(2)
STEP = 90.0


def steps_from(x0: float, steps: int, t0: float) -> list[tuple[float, float, float]]:
    """A chain of step arcs from x0, drawn as a hand would (12 ms a point)."""
    points: list[tuple[float, float, float]] = []
    t = t0
    for k in range(steps):
        for i in range(31):
            u = i / 30
            x, y = x0 + STEP * k + STEP * u, 620 - 30 * math.sin(math.pi * u)
            if points and (round(x), round(y)) == points[-1][:2]:
                continue
            points.append((round(x), round(y), round(t, 3)))
            t += 0.012
    return points


def draw(s: Screen, points) -> None:
    """One stroke, as xdraw.py draws it: one xdotool chain, each point at its own time."""
    args = ["xdotool", "mousemove", "--sync", str(points[0][0]), str(points[0][1]),
            "mousedown", "1"]
    for prev, p in zip(points, points[1:]):
        args += ["sleep", f"{max(0.0, p[2] - prev[2]):.4f}", "mousemove", str(p[0]),
                 str(p[1])]
    s.x(*args, "mouseup", "1", timeout=60)


def tags(shot: np.ndarray) -> list[float | None]:
    """The x of each character's name tag (its colour, between the toolbar and the
    ground), or None where it is not on the screen."""
    out: list[float | None] = []
    band = shot[:, 200:370]      # over the heads (the hint's pencil is lower)
    for colour in CAST_COLOURS[:2]:
        xs = np.argwhere((band == colour).all(axis=2))[:, 0]
        out.append(float(np.median(xs)) if len(xs) > 30 else None)
    return out


def settled(s: Screen, name: str, keep: Path, wait_s: float = 8.0) -> np.ndarray:
    """A shot once two in a row are the same (the characters have stopped)."""
    last = s.shot(name, keep)
    end = time.monotonic() + wait_s
    while time.monotonic() < end:
        time.sleep(0.5)
        shot = s.shot(name, keep)
        if np.array_equal(shot, last):
            return shot
        last = shot
    return last


def sheet_rects(tmp_path: Path) -> tuple:
    """Where the character sheet puts its "add" button and the stilts card (headless)."""
    app = make_app(tmp_path / "sheet", size=SIZE)
    try:
        app.switch("characters")
        app.frame()
        sheet = app.screens["characters"]
        return sheet.add_rect.center, sheet.cards[sheet.names.index("stilts") + 1].center
    finally:
        app.close()


def test_two_characters_drawn_saved_reopened_and_replayed_the_same(tmp_path):
    home = tmp_path / "home"
    rects = layout(tmp_path, SIZE)
    add, stilts = sheet_rects(tmp_path)
    s = Screen(SIZE, home)
    try:
        s.resize(SIZE)
        time.sleep(2.0)                                  # an empty page: the demo plays
        s.tap(640, 400)                                  # the tap that ends the demo
        s.tap(*rects["more"].center)
        s.tap(*rects["character"].center)
        s.tap(*add)
        s.tap(*stilts)                                   # stilts joins the scene
        before = s.shot("cast-before", tmp_path)
        assert tags(before) == pytest.approx(STARTS, abs=12)
        draw(s, steps_from(STARTS[0], 3, 0.0))           # from default's feet
        time.sleep(1.5)
        draw(s, steps_from(STARTS[1], 3, 0.0))           # from stilts' feet
        after = settled(s, "cast-after", tmp_path)
        moved = tags(after)
        assert moved == pytest.approx([x + 3 * STEP for x in STARTS], abs=15)   # both
        s.x("xdotool", "key", "ctrl+s")
        time.sleep(1.5)
    finally:
        s.close()
    saved = sorted((home / "sessions").glob("doodle-*.yaml"))
    assert len(saved) == 1
    session = load_session(saved[0])
    assert session.version == 2 and session.cast == ("default", "stilts")
    assert session.drives == (0, 1)

    s = Screen(SIZE, home)                               # started again: the page is back
    try:
        s.resize(SIZE)
        back = settled(s, "cast-reopened", tmp_path)
        assert tags(back) == pytest.approx(moved, abs=2)
        s.tap(*rects["replay"].center)
        time.sleep(0.2)
        during = s.shot("cast-replaying", tmp_path)      # both back at their first moves
        assert all(x is not None and x < m - STEP / 2 for x, m in zip(tags(during), moved))
        replayed = settled(s, "cast-replayed", tmp_path)
        assert tags(replayed) == pytest.approx(moved, abs=2)
    finally:
        s.close()
