"""Render and export of a scene of several characters (issue 18, Deliver 5) and the doodle
drawn in the film as the app draws it (issue 16)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

sys.path.insert(0, str(Path(__file__).parent))
import shapes  # noqa: E402

from doodles.io.level import load_level  # noqa: E402
from doodles.io.session import Session, character_session  # noqa: E402
from doodles.render.doodle import CAST_COLOURS, WHITE, style_for  # noqa: E402
from doodles.render.draw import GROUND_EDGE  # noqa: E402
from doodles.render.export import (  # noqa: E402
    cast_frames,
    export_session,
    session_frames,
)
from doodles.render.frames import scene_palette  # noqa: E402
from doodles.render.pictures import session_pictures  # noqa: E402

SIZE = (640, 360)          # half the default level's 1280 x 720
STARTS = load_level("default").cast_starts(2)


def steps_from(x: float, t0: float, steps: int = 2):
    points = shapes.stroke(*(shapes.arc_path(x + 90 * k, 90, 30) for k in range(steps)))
    return tuple((float(px), float(py), float(t + t0)) for px, py, t in points)


def two_of_them() -> Session:
    """default walks two steps from its start, stilts three from its own, drawn at once."""
    return Session(level="default", character="default", mode="2d",
                   strokes=(steps_from(STARTS[0], 0.0), steps_from(STARTS[1], 0.2, 3)),
                   version=2, characters=("default", "stilts"), drives=(0, 1))


def rgb_frames(path: Path) -> list[np.ndarray]:
    with Image.open(path) as gif:
        out = []
        for k in range(gif.n_frames):
            gif.seek(k)
            out.append(np.asarray(gif.convert("RGB")))
        return out


def colour_near(frame: np.ndarray, x: float, y: float, colour, r: int = 6) -> bool:
    """Is `colour` within r px of scene point (x, y) in a SIZE frame?"""
    cx, cy = int(x / 2), int(y / 2)
    patch = frame[max(0, cy - r):cy + r, max(0, cx - r):cx + r].reshape(-1, 3)
    return bool((patch == np.array(colour)).all(axis=1).any())


def test_each_character_performs_its_own_strokes_from_its_own_start():
    parts = cast_frames(two_of_them(), 25)
    assert [p.name for p in parts] == ["default", "stilts"]
    assert [p.strokes for p in parts] == [(0,), (1,)]
    for part, start, steps in zip(parts, STARTS, (2, 3)):
        kinds = [f.motion for f in part.frames if f.motion]
        assert kinds and set(kinds) == {"walk"}
        first = part.frames[0].joints
        assert (first["ankle_l"][0] + first["ankle_r"][0]) / 2 == pytest.approx(start, abs=3)
        last = part.frames[-1].joints
        feet = (last["ankle_l"][0] + last["ankle_r"][0]) / 2
        assert feet == pytest.approx(start + 90 * steps, abs=15)
    # the same frames as each character's own session performed alone
    alone = session_frames(character_session(two_of_them(), 1), 25)[0]
    assert [f.joints for f in alone] == [f.joints for f in parts[1].frames]


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_the_gif_draws_every_character_with_its_ring(tmp_path: Path):
    session = two_of_them()
    result = export_session(session, tmp_path / "two.gif", 25, SIZE)
    parts = cast_frames(session, 25)
    assert result.frames == max(len(p.frames) for p in parts)
    frames = rgb_frames(tmp_path / "two.gif")
    assert len(frames) == result.frames
    palette = {tuple(c) for c in scene_palette([p.character for p in parts], parts[0].scene)}
    for frame in (frames[0], frames[-1]):       # the rings, tags and both figures: exact
        assert {tuple(c) for c in np.unique(frame.reshape(-1, 3), axis=0)} <= palette
    for k in (0, len(frames) - 1):
        for i, part in enumerate(parts):
            joints = part.frames[min(k, len(part.frames) - 1)].joints
            x = (joints["ankle_l"][0] + joints["ankle_r"][0]) / 2
            y = max(joints["toe_l"][1], joints["toe_r"][1])
            ring = CAST_COLOURS[i]
            assert colour_near(frames[k], x + 30, y, ring, 8), (k, i)    # its ring's side
            figure = tuple(part.character.drawing["colour"])
            neck = joints["neck"]
            assert colour_near(frames[k], neck[0], neck[1], figure, 4), (k, i)


def test_the_gif_draws_the_doodle_in_the_apps_colours_and_markers(tmp_path: Path):
    session = two_of_them()
    export_session(session, tmp_path / "two.gif", 25, SIZE)
    first = rgb_frames(tmp_path / "two.gif")[0]
    arc = style_for("arc").colour
    top = (STARTS[1] + 45, 590)                       # the top of stilts' first arc
    assert colour_near(first, *top, arc, 4)
    assert (first.reshape(-1, 3) == np.array(WHITE)).all(axis=1).sum() > 20   # markers


def test_a_line_doodle_along_the_ground_shows_against_its_edge(tmp_path: Path):
    """A line drawn on the ground itself (a slide): its colour, white edge and bar
    markers are drawn over the ground's edge line, not lost in it."""
    y = 620.0
    line = tuple((300.0 + 6 * k, y, 0.012 * k) for k in range(60))
    session = Session(strokes=(line,))
    pictures = session_pictures(session, 10, SIZE)
    image = next(iter(pictures.indexed())).convert("RGB")
    frame = np.asarray(image)
    row = frame[int(y / 2) - 2:int(y / 2) + 3, int(320 / 2):int(600 / 2)].reshape(-1, 3)
    colour = style_for("line").colour
    assert (row == np.array(colour)).all(axis=1).sum() > 40
    assert (row == np.array(WHITE)).all(axis=1).sum() > 20
    edge = (row == np.array(GROUND_EDGE)).all(axis=1).mean()
    assert edge < 0.1


def test_one_bvh_per_character(tmp_path: Path):
    session = two_of_them()
    result = export_session(session, tmp_path / "two.bvh", 30)
    assert [p.name for p in result.paths] == ["two-1.bvh", "two-2.bvh"]
    parts = cast_frames(session, 30)
    for path, part in zip(result.paths, parts):
        text = path.read_text()
        frames = int(text.split("Frames:")[1].split()[0])
        assert frames == len(part.frames) + 1          # and the T-pose first
        assert "Hips" in text and "LeftUpLeg" in text


@pytest.mark.slow    # with the long checks: a sibling runs in the default one
def test_the_mp4_of_two_has_every_frame(tmp_path: Path):
    pytest.importorskip("imageio_ffmpeg", reason="the mp4 extra is not installed")
    from doodles.render.mp4 import mp4_frame_count
    session = two_of_them()
    result = export_session(session, tmp_path / "two.mp4", 30, SIZE)
    assert result.frames == max(len(p.frames) for p in cast_frames(session, 30))
    assert mp4_frame_count(tmp_path / "two.mp4") == result.frames


def test_the_3d_film_of_a_scene_of_several_plays_its_first_character(tmp_path: Path):
    session = Session(level="default", character="default", mode="3d",
                      strokes=two_of_them().strokes, version=2,
                      characters=("default", "stilts"), drives=(0, 1))
    pictures = session_pictures(session, 10, (320, 180))
    assert pictures.count > 5
    assert len(pictures.result.plans) == 2      # both strokes, by the one 3D character



def test_a_character_with_no_stroke_stands_at_its_own_start():
    session = Session(strokes=(steps_from(STARTS[0], 0.0),), version=2,
                      characters=("default", "stilts"), drives=(0,))
    parts = cast_frames(session, 25)
    joints = parts[1].frames[0].joints
    assert len(parts[1].frames) == 1
    assert (joints["ankle_l"][0] + joints["ankle_r"][0]) / 2 == pytest.approx(STARTS[1], abs=2)
