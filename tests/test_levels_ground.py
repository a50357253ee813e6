"""Levels and uneven ground (issue 8): every level plays a walk, a jump and a flip drawn
along its own ground, feet never sink below the LOCAL ground, landings are where the
doodle ends, and a broken level file says which file and which key."""

from __future__ import annotations

import functools
import math
from pathlib import Path

import pytest
import shapes
import yaml

from doodles.errors import DataError
from doodles.io.character import default_character
from doodles.io.level import load_level
from doodles.io.names import LEVELS_DIR, known_names
from doodles.motion.simulate import simulate_motions
from doodles.motion.synth.ik import flat_offsets
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from doodles.world.goals import airborne_kinds, goal_reached

CHARACTER = default_character()
SKELETON = CHARACTER.skeleton
FEET = ("heel_l", "heel_r", "toe_l", "toe_r")

# per level: (gesture, x0, x1, height) doodles, drawn along that level's ground
PLANS = {
    "default": [("arc", 200, 290, 30), ("arc", 290, 500, 150), ("loop", 500, 700, 70)],
    "hills": [("arc", 120, 210, 30), ("arc", 210, 300, 30), ("arc", 300, 520, 150),
              ("arc", 520, 610, 30), ("loop", 610, 820, 70), ("arc", 820, 910, 30),
              ("arc", 910, 1100, 150)],
    "steps": [("arc", 330, 420, 30), ("arc", 420, 500, 30), ("arc", 500, 580, 30),
              ("arc", 580, 680, 120), ("loop", 680, 860, 70), ("arc", 860, 1020, 100),
              ("arc", 1020, 1110, 30)],
    "gap": [("arc", 300, 390, 30), ("arc", 390, 480, 30), ("arc", 480, 650, 150),
            ("arc", 650, 820, 150), ("loop", 820, 1000, 70)],
    "park": [("arc", 150, 240, 30), ("arc", 240, 500, 150), ("arc", 500, 590, 30),
             ("loop", 590, 850, 70)],
}


def along_ground(path, ground_at, base: float = shapes.GROUND):
    """A doodle drawn on flat ground moved onto the local ground: each point rises with
    the ground between the doodle's two ends (the ends sit on the ground)."""
    (xa, _), (xb, _) = path[0], path[-1]
    ga, gb = ground_at(xa), ground_at(xb)
    n = len(path) - 1
    return [(x, y - base + ga + (gb - ga) * i / n) for i, (x, y) in enumerate(path)]


def doodle(kind: str, x0: float, x1: float, height: float, ground_at):
    if kind == "arc":
        path = shapes.arc_path(x0, x1 - x0, height)
    else:   # one up-loop: a back flip
        path = shapes.loop_path(x0, 1, height / 1.2, x1 - x0, down=False)
    return shapes.stroke(along_ground(path, ground_at))


# Six tests read the same levels' plays (the goals test only their motions): each level
# analysed and performed once for the file (issue 11). The tests only read them.
@functools.cache
def played(level: str):
    scene = scene_for(level)
    strokes = [doodle(*spec, scene.ground_at) for spec in PLANS[level]]
    motions = analyze(strokes, scene).motions
    return scene, motions, simulate_motions(motions, CHARACTER, scene)


def sink(frames, scene) -> float:
    """How far any heel or toe ever goes below the local ground (px, + = below)."""
    return max(f.joints[n][1] - scene.ground_at(f.joints[n][0]) for f in frames for n in FEET)


def landing_errors(motions, frames, scene):
    """For each motion: the landing feet's x from the doodle's end, and the lowest foot
    point's height above the local ground at the motion's last frame (px)."""
    out = []
    for i, m in enumerate(motions):
        last = [f for f in frames if f.motion_index == i][-1]
        if m.kind == "leap":                 # the foot down first lands on the end (issue 16)
            down = next(f for f in frames if f.motion_index == i
                        and f.state.startswith("LANDING"))
            sides = down.planted[:1]
            land_x = last.joints[f"ankle_{sides[0]}"][0]
        elif m.kind in airborne_kinds():     # both feet land: their middle is the doodle's end
            sides = ("l", "r")
            land_x = sum(last.joints[f"ankle_{s}"][0] for s in sides) / 2
        else:                        # a step: the swing foot lands, heel first
            sites = {s: last.joints[f"heel_{s}"][0] - flat_offsets(SKELETON, s)[0]
                     for s in ("l", "r")}
            sides = (min(sites, key=lambda s: abs(sites[s] - m.end[0])),)
            land_x = sites[sides[0]]
        names = [f"{part}_{s}" for part in ("heel", "toe") for s in sides]
        gap = min(scene.ground_at(last.joints[n][0]) - last.joints[n][1] for n in names)
        out.append((m.kind, land_x - m.end[0], gap))
    return out


@pytest.mark.parametrize("level", sorted(known_names(LEVELS_DIR)))
def test_every_level_has_a_plan(level: str) -> None:
    assert level in PLANS, f"add a walk, a jump and a flip along levels/{level}.yaml's ground"


# the default level in the default run, every level with the long checks
LEVEL_PARAMS = [pytest.param(name, marks=[pytest.mark.slow] if name != "default" else [])
                for name in sorted(PLANS)]


@pytest.mark.parametrize("level", LEVEL_PARAMS)
def test_every_level_plays_a_walk_a_jump_and_a_flip_on_its_ground(level: str) -> None:
    scene, motions, frames = played(level)
    kinds = {m.kind for m in motions}
    assert "walk" in kinds
    assert kinds & {"jump", "leap"}
    assert kinds & {"back-flip", "front-flip"}
    assert sink(frames, scene) <= 1.0


@pytest.mark.parametrize("level", LEVEL_PARAMS)
def test_every_landing_is_on_the_local_ground_where_the_doodle_ends(level: str) -> None:
    scene, motions, frames = played(level)
    for kind, dx, gap in landing_errors(motions, frames, scene):
        assert abs(dx) <= 3.0, (kind, dx)
        assert -1.0 <= gap <= 3.0, (kind, gap)


def test_hills_landings_within_3px_and_no_foot_sinks() -> None:
    scene, motions, frames = played("hills")
    assert len({round(scene.ground_at(m.end[0])) for m in motions}) >= 5   # really uneven
    errors = landing_errors(motions, frames, scene)
    assert max(abs(dx) for _, dx, _ in errors) <= 3.0
    assert max(abs(gap) for _, _, gap in errors) <= 3.0
    assert sink(frames, scene) <= 1.0


def test_a_jump_into_the_gap_lands_at_its_bottom() -> None:
    scene, motions, frames = played("gap")
    into = next(i for i, m in enumerate(motions) if 560 < m.end[0] < 740)
    assert motions[into].end[1] == 690.0
    last = [f for f in frames if f.motion_index == into][-1]
    for name in FEET:
        x, y = last.joints[name]
        assert 560 < x < 740 and y == pytest.approx(690.0, abs=3.0)


def test_a_walk_steps_up_and_a_jump_drops_down_a_ledge() -> None:
    scene, motions, frames = played("steps")
    ends = [scene.ground_at(m.end[0]) for m in motions]
    assert ends[:3] == [605.0, 580.0, 555.0]          # three walks up three steps
    assert 500.0 in ends and ends[-1] == 630.0          # onto the platform and off it


# --- goals ----------------------------------------------------------------------------

def test_goals_are_reached_by_the_right_doodles() -> None:
    scene, motions, _ = played("gap")
    assert goal_reached(scene.goal, motions) is False    # into the gap, then out: no
    over = analyze([doodle("arc", 480, 820, 160, scene.ground_at)], scene).motions
    assert goal_reached(scene.goal, over)
    park = scene_for("park")
    single = analyze([doodle("loop", 600, 850, 70, park.ground_at)], park).motions
    assert not goal_reached(park.goal, single)           # it asks for a double flip
    double = shapes.stroke(along_ground(shapes.loop_path(600, 2, 58, 120, down=False),
                                        park.ground_at))
    flips = analyze([double], park).motions
    assert [m.loops for m in flips if m.kind in ("front-flip", "back-flip")] == [2]
    assert goal_reached(park.goal, flips)
    hills = scene_for("hills")
    scene, motions, _ = played("hills")
    assert goal_reached(hills.goal, motions)


# --- broken level files ---------------------------------------------------------------

GOOD = yaml.safe_load((LEVELS_DIR / "park.yaml").read_text("utf-8"))
BROKEN = {
    "sky": ({"sky": "blue"}, "sky must be a colour [red, green, blue]"),
    "sky value": ({"sky": [0, 300, 0]}, "sky[1] must be between 0 and 255, not 300"),
    "ground colour": ({"ground_colour": [1, 2]}, "ground_colour must be a colour"),
    "props": ({"props": {"kind": "tree"}}, "props must be a list"),
    "prop kind": ({"props": [{"kind": "rocket", "x": 5}]}, "props[0].kind must be one of"),
    "prop key": ({"props": [{"kind": "tree", "x": 5, "colour": 3}]},
                 "props[0] (tree) has an unknown key 'colour'"),
    "prop missing": ({"props": [{"kind": "cloud", "x": 5}]}, "missing key 'props[0].y'"),
    "prop x": ({"props": [{"kind": "flag", "x": 9000}]}, "props[0].x must be between 0"),
    "prop size": ({"props": [{"kind": "tree", "x": 5, "size": -1}]},
                  "props[0].size must be between 0.1 and 5, not -1"),
    "box text": ({"props": [{"kind": "box", "x": 5, "width": "big", "height": 5}]},
                 "props[0].width must be a number"),
    "boxes overlap": ({"props": [{"kind": "box", "x": 500, "width": 100, "height": 5},
                                 {"kind": "box", "x": 560, "width": 100, "height": 5}]},
                      "two boxes overlap"),
    "goal kind": ({"goal": {"kind": "win"}}, "goal.kind must be one of reach, jump_over"),
    "goal missing": ({"goal": {"kind": "reach"}}, "missing key 'goal.x'"),
    "goal order": ({"goal": {"kind": "jump_over", "from_x": 700, "to_x": 600}},
                   "goal.from_x must be less than goal.to_x"),
    "goal loops": ({"goal": {"kind": "flip_onto", "from_x": 1, "to_x": 9, "loops": 1.5}},
                   "goal.loops must be a whole number"),
    "goal not mapping": ({"goal": [1]}, "goal must be a mapping"),
}


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_a_broken_level_names_the_file_and_the_key(tmp_path: Path, case: str) -> None:
    change, expected = BROKEN[case]
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump({**GOOD, **change}), encoding="utf-8")
    with pytest.raises(DataError) as caught:
        load_level("broken", tmp_path)
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and expected in message
    assert "\n" not in message


def test_a_box_is_solid_ground() -> None:
    level = load_level("park")
    scene = scene_for("park")
    assert level.ground == ((0.0, 620.0), (1280.0, 620.0))
    assert scene.ground_at(850) == 570.0 and scene.ground_at(700) == 620.0
    assert scene.to_json()["ground"][1:5] == [[760, 620], [760, 570], [940, 570], [940, 620]]
    assert math.isclose(scene.ground_at(760), 570.0)


# --- the app: level thumbnails and the goal's burst -------------------------------------

def one_stroke(level: str, plan) -> list:
    scene = scene_for(level)
    path: list = []
    for kind, x0, x1, height in plan:
        piece = (shapes.arc_path(x0, x1 - x0, height) if kind == "arc"
                 else shapes.loop_path(x0, 1, height / 1.2, x1 - x0, down=False))
        piece = along_ground(piece, scene.ground_at)
        path += piece if not path else piece[1:]
    return shapes._timed(path)


@pytest.fixture
def app(tmp_path: Path):
    from app_helpers import make_app
    app = make_app(tmp_path)
    yield app
    app.close()


def test_the_level_sheet_shows_a_thumbnail_of_every_level(app) -> None:
    from doodles.render.props import BOX
    sheet = app.screens["level"]
    sheet.load()
    assert sheet.levels == sorted(known_names(LEVELS_DIR))
    titles = [title for _, title in sheet.pictures]
    assert {"Meadow", "Hills", "Steps", "Gap", "Park"} <= set(titles)
    assert all(picture is not None for picture, _ in sheet.pictures)
    park = sheet.pictures[sheet.levels.index("park")][0]
    import pygame
    colours = {tuple(c) for c in pygame.surfarray.array3d(park).reshape(-1, 3)}
    assert BOX in colours                       # the box is in the picture


def test_reaching_the_goal_bursts_stars_once(app) -> None:
    from app_helpers import draw_stroke, settle
    screen = app.draw_screen
    screen.choose_level("gap")
    draw_stroke(app, one_stroke("gap", [("arc", 300, 390, 30), ("arc", 390, 480, 30)]))
    settle(app)
    assert screen.cheer.count == 0              # two steps: the gap is still ahead
    draw_stroke(app, one_stroke("gap", [("arc", 480, 820, 170)]))
    for _ in range(30):                         # the burst comes as the jump lands
        app.frame()
        if screen.cheer.pieces:
            break
    settle(app)
    assert screen.cheer.count == 1
    screen.replay()
    settle(app)
    assert screen.cheer.count == 1              # once per drawing, not per replay


def test_a_stroke_that_ends_in_the_pit_says_how_to_get_out(app) -> None:
    """The third outside review of issue 16: a leap that ended in the gap left the
    character in the pit with no word. A stroke ending there says how to get out; one
    that clears the gap, or ends before it, says nothing of the kind."""
    from app_helpers import draw_stroke, settle

    from doodles.app.draw_screen import PIT_HINT
    screen = app.draw_screen
    screen.choose_level("gap")
    app.toast.hide()
    draw_stroke(app, one_stroke("gap", [("arc", 300, 390, 30), ("arc", 390, 480, 30)]))
    settle(app)
    assert not (app.toast.visible(app.now) and app.toast.text == PIT_HINT)   # before it
    draw_stroke(app, one_stroke("gap", [("arc", 480, 640, 60)]))             # into it
    for _ in range(300):                  # said as that move begins, seen as it lands
        app.frame()
        if app.toast.visible(app.now) and app.toast.text == PIT_HINT:
            break
    assert app.toast.text == PIT_HINT and app.draw_screen.work.performer.busy
    settle(app)
    assert app.toast.visible(app.now) and app.toast.text == PIT_HINT     # still, in the pit
    app.toast.hide()
    screen.choose_level("gap")                                   # a fresh page: over it
    draw_stroke(app, one_stroke("gap", [("arc", 300, 800, 170)]))
    app.frame()
    assert not (app.toast.visible(app.now) and app.toast.text == PIT_HINT)


@pytest.mark.parametrize("level", known_names(LEVELS_DIR))
def test_heights_at_is_height_at_to_the_last_bit(level: str) -> None:
    """The ground under every point of a doodle at once (motion/doodle.py asks it for
    every point of every doodle, the live reading again at every reading): the same
    numbers as asking point by point, on every level's profile (boxes, steps, hills),
    beyond both ends, on its own corners and at whole and fractional pixels."""
    import numpy as np

    from doodles.world.ground import height_at, heights_at
    profile = scene_for(level).ground
    lo, hi = profile[0][0] - 50.0, profile[-1][0] + 50.0
    xs = np.concatenate([np.linspace(lo, hi, 4001), np.round(np.linspace(lo, hi, 997)),
                         np.array([x for x, _ in profile])])
    want = np.array([height_at(profile, float(x)) for x in xs])
    got = heights_at(profile, xs)
    assert got.dtype == want.dtype and np.array_equal(got.view(np.int64), want.view(np.int64))
