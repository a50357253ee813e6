"""The app's export button (issue 7): a GIF and a BVH beside the saves, a bar meanwhile."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from app_helpers import draw_stroke, tap_tool, tool
from bvh import Bvh
from PIL import Image

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

from doodles.app import exporter  # noqa: E402
from doodles.render.bvh_mixamo import MIXAMO_NAMES  # noqa: E402

# starts the app's loop: with the long checks (.ci/run; alone: python -m pytest -m app)
pytestmark = pytest.mark.app

STEPS = shapes.stroke(shapes.arc_path(200, 95, 32), shapes.arc_path(295, 95, 32))


press = tap_tool


def test_export_button_writes_gif_and_bvh_with_a_bar(app, tmp_path, monkeypatch):
    fractions: list[float] = []
    real_call = exporter.WindowBar.__call__

    def spy(self, fraction):
        fractions.append(fraction)
        real_call(self, fraction)
    monkeypatch.setattr(exporter.WindowBar, "__call__", spy)
    draw_stroke(app, STEPS)
    press(app, "export")
    gifs, bvhs = sorted(tmp_path.glob("doodle-*.gif")), sorted(tmp_path.glob("doodle-*.bvh"))
    assert len(gifs) == 1 and len(bvhs) == 1 and gifs[0].stem == bvhs[0].stem
    with Image.open(gifs[0]) as gif:
        assert gif.size == exporter.GIF_SIZE and gif.n_frames > 5
        assert gif.info["duration"] == 1000 // exporter.GIF_FPS
    doc = Bvh(bvhs[0].read_text())
    assert doc.nframes > 5 and tuple(doc.get_joints_names()) == MIXAMO_NAMES
    assert fractions and fractions == sorted(fractions) and fractions[-1] == 1.0
    assert app.toast.visible(app.now) and gifs[0].name in app.toast.text


def test_export_button_in_3d_writes_the_3d_bvh_too(app, tmp_path):
    """Issue 18: in 3D the button's BVH is the 3D motion (the root's Yrotation turning
    with the heading), not refused."""
    tap_tool(app, "3d")
    draw_stroke(app, STEPS)
    press(app, "export")
    bvhs = sorted(tmp_path.glob("doodle-*.bvh"))
    assert len(bvhs) == 1 and len(sorted(tmp_path.glob("doodle-*.gif"))) == 1
    doc = Bvh(bvhs[0].read_text())
    assert doc.nframes > 5 and tuple(doc.get_joints_names()) == MIXAMO_NAMES
    assert bvhs[0].name in app.toast.text


def test_export_button_waits_for_a_drawing(app, tmp_path):
    button = tool(app, "export")
    assert not button.enabled()
    exporter.export_now(app, app.draw_screen.work)
    assert app.toast.icon == "hourglass" and not list(tmp_path.glob("doodle-*"))


def test_export_names_never_overwrite(tmp_path):
    gif, bvh = exporter.export_paths(tmp_path)
    gif.write_text("x")
    again = exporter.export_paths(tmp_path)
    assert again[0] != gif and again[0].stem == again[1].stem


def test_a_full_disk_during_export_is_a_friendly_message_and_the_page_stays(
        app, tmp_path, monkeypatch):
    import errno
    import os

    from doodles.io import atomic
    draw_stroke(app, STEPS)
    strokes_before = len(app.draw_screen.work.drawing.strokes)

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(atomic.os, "fsync", full)
    press(app, "export")
    monkeypatch.undo()
    assert app.toast.icon == "sad" and "the disk is full" in app.toast.text
    assert "still here" in app.toast.text and "Traceback" not in app.toast.text
    assert len(app.draw_screen.work.drawing.strokes) == strokes_before
    assert not [p for p in os.listdir(tmp_path) if p.endswith((".gif", ".bvh", "-tmp"))]
    app.frame()                                      # and the app goes on


def test_export_button_of_two_characters_writes_one_film_and_a_bvh_each(app, tmp_path):
    """Issue 18: a scene of two: one GIF with both, doodle-...-1.bvh and -2.bvh."""
    assert app.draw_screen.add_character("stilts")
    work = app.draw_screen.work
    for actor in work.actors:
        x = actor.feet()[0]
        points = shapes.stroke(shapes.arc_path(x, 95, 32))
        work.pen_down(*points[0])
        for p in points[1:]:
            work.pen_move(*p)
        work.pen_up(*points[-1])
    press(app, "export")
    gifs, bvhs = sorted(tmp_path.glob("doodle-*.gif")), sorted(tmp_path.glob("doodle-*.bvh"))
    assert len(gifs) == 1 and [b.stem for b in bvhs] == [gifs[0].stem + "-1",
                                                          gifs[0].stem + "-2"]
    assert all(b.name in app.toast.text for b in bvhs)
    taken = exporter.export_paths(tmp_path, 2)[0]
    gifs[0].unlink()                                   # its -1.bvh still takes the name
    assert exporter.export_paths(tmp_path, 2)[0] != gifs[0] and taken != gifs[0]
