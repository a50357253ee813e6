"""The analyser on uneven ground (issue 8): doodles drawn along hills and steps read as
they do on flat ground; an apex is measured above the ground under it."""

from __future__ import annotations

import pytest
from shapes import GROUND, arc_path, fed, loop_path, polyline_path, stroke

from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from doodles.sketch.analyzer import analyze_stroke


def on_ground(points, scene):
    """Lay a doodle drawn on flat ground (y = GROUND) onto the level's ground."""
    return [[x, y + scene.ground_at(x) - GROUND, t] for x, y, t in points]


def lay(path, scene):
    """Tilt one doodle's path so that it starts and ends on the level's ground, as a
    child draws a step from one foothold to the next (over a step's edge too)."""
    (xa, _), (xb, _) = path[0], path[-1]
    ya, yb = scene.ground_at(xa) - GROUND, scene.ground_at(xb) - GROUND
    return [(x, y + ya + (yb - ya) * (x - xa) / ((xb - xa) or 1.0)) for x, y in path]


def motions(points, scene):
    return [(m.kind, m.loops) for m in analyze([points], scene).motions]


@pytest.mark.parametrize("level", ["hills", "steps", "default"])
def test_steps_along_the_ground_are_walks(level):
    scene = scene_for(level)
    x = 230.0
    steps = [lay(arc_path(x + 90 * k, 90, 40), scene) for k in range(6)]
    kinds = motions(stroke(*steps), scene)
    assert kinds == [("walk", 0)] * 6


def test_a_line_along_a_slope_is_a_slide_and_a_big_arc_a_jump():
    scene = scene_for("hills")
    flat = polyline_path([(300, GROUND), (560, GROUND)])
    assert motions(on_ground(stroke(flat), scene), scene) == [("slide", 0)]
    jump = arc_path(300, 260, 160)
    assert motions(on_ground(stroke(jump), scene), scene) == [("jump", 0)]


def test_a_flip_over_a_hill_is_a_flip():
    scene = scene_for("hills")
    flip = loop_path(400, 2, 45, 60, down=True)
    assert motions(on_ground(stroke(flip), scene), scene) == [("front-flip", 2)]


def test_incremental_equals_batch_on_a_hill():
    scene = scene_for("hills")
    points = on_ground(stroke(arc_path(230, 90, 40), arc_path(320, 90, 40),
                              polyline_path([(410, GROUND), (520, GROUND)]),
                              arc_path(520, 240, 150)), scene)
    _, seen = fed(points)
    assert tuple(seen) == analyze_stroke(points).gestures
    assert [g.kind for g in seen] == ["arc", "arc", "line", "arc"]


def test_apex_is_measured_above_the_local_ground():
    """A step up a ledge: its highest point on screen is near its end, but its apex above
    the ground is where the pen was highest over the ground under it."""
    scene = scene_for("steps")
    path = lay(arc_path(560, 120, 40), scene)          # from 555 up the ledge to 500
    (m,) = analyze([stroke(path)], scene).motions
    assert scene.ground_at(m.apex[0]) - m.apex[1] < scene.jump_threshold
