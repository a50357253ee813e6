"""Draw your own character (issue 5, thesis 3.2 "Character Sketching"): seven strokes in
any order and pose become the parts, joints and links of a 16-link character."""

from __future__ import annotations

import numpy as np
import pytest
from figure_strokes import PARTS, POSES, WARNED, Figure, strokes

from doodles.character.model import character_from_dict
from doodles.character.sketch import SketchProblem, build_character, drawing_height, recognise_parts
from doodles.character.sketch_links import TOE_SHARE, full_joints, link_of_points
from doodles.character.strokebox import oriented_box
from doodles.errors import DataError
from doodles.io.character import load_character, new_character_path, save_character

SEEDS = range(4)
CHECKED_JOINTS = ("neck", "pelvis", "elbow", "hand", "knee", "ankle")


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("pose", sorted(POSES))
def test_parts_and_joints_of_shuffled_noisy_drawings(pose, seed):
    drawn, truth = strokes(POSES[pose], seed=seed)
    result = recognise_parts(drawn)
    assert result.ok, result.problems
    assert {part: truth[i] for part, i in result.parts.items()} == {p: p for p in truth}
    height = drawing_height(result.boxes)
    want = POSES[pose].joints()
    for name in CHECKED_JOINTS:
        assert np.hypot(*(np.array(result.joints[name]) - want[name])) <= 0.05 * height, name
    spaced = {p: result.boxes[i].points for p, i in result.parts.items()}
    full = full_joints(spaced, result.joints)
    for name in ("head", "toe"):
        assert np.hypot(*(full[name] - want[name])) <= 0.05 * height, name


def test_drawing_order_plays_no_part():
    drawn, _ = strokes(Figure(), seed=3)
    a = build_character(drawn, "A")["links"]
    b = build_character(drawn[::-1], "A")["links"]
    c = build_character([list(reversed(s)) for s in drawn], "A")["links"]
    for k in a:
        assert a[k] == pytest.approx(b[k], rel=1e-9) and a[k] == pytest.approx(c[k], rel=0.02)


def test_links_follow_the_drawing():
    figure = POSES["long-thighs"]
    links = build_character(strokes(figure, seed=1)[0], "T")["links"]
    assert links["thigh"] / links["shin"] == pytest.approx(figure.thigh / figure.shin, rel=0.15)
    assert links["pelvis"] == links["belly"] == links["chest"]        # body in three
    assert links["thigh"] > 4 * links["shin"]


def test_a_character_drawn_facing_left_faces_right():
    drawn, _ = strokes(Figure(), seed=2)
    flipped = [[(1000 - x, y, t) for x, y, t in s] for s in drawn]
    a, b = build_character(drawn, "A")["links"], build_character(flipped, "A")["links"]
    for k in a:
        assert b[k] == pytest.approx(a[k], rel=0.03, abs=0.5)


def test_the_foot_is_split_heel_and_toe():
    drawn, truth = strokes(Figure(), seed=0)
    result = recognise_parts(drawn)
    spaced = {p: result.boxes[i].points for p, i in result.parts.items()}
    joints = full_joints(spaced, result.joints)
    labels = link_of_points("foot", spaced["foot"], joints)
    assert {"heel", "toe"} == set(labels)
    share = labels.count("toe") / len(labels)
    assert share == pytest.approx(TOE_SHARE, abs=0.08)


@pytest.mark.parametrize("pose,words", [("arms-against-head", "close to the head"),
                                        ("arms-straight-down", "straight down")])
@pytest.mark.parametrize("seed", SEEDS)
def test_the_poses_the_thesis_warns_about(pose, words, seed):
    drawn, _ = strokes(WARNED[pose], seed=seed)
    result = recognise_parts(drawn)
    assert not result.ok and words in result.problems[0]
    with pytest.raises(SketchProblem, match=words):
        build_character(drawn, "W")


def _scribble(seed: int, count: int) -> list:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        pts = np.cumsum(rng.normal(0, 25, (40, 2)), axis=0) + rng.uniform(100, 700, 2)
        out.append([(float(x), float(y), 0.01 * i) for i, (x, y) in enumerate(pts)])
    return out


def _not_a_body() -> dict:
    drawn, truth = strokes(Figure(), seed=5)
    return {
        "nothing": ([], "seven strokes"),
        "six strokes": ([s for s, p in zip(drawn, truth, strict=True) if p != "foot"],
                        "Still to draw: foot"),
        "eight strokes": (drawn + drawn[:1], "take one away"),
        "one scribble": (_scribble(1, 1), "Still to draw"),
        "seven scribbles": (_scribble(2, 7), "doesn't"),
        "a dot": (drawn[:6] + [[(300.0, 300.0, 0.0), (300.5, 300.0, 0.1)]], "dot"),
        "parts apart": ([[(x + (400 if p == "head" else 0), y, t) for x, y, t in s]
                         for s, p in zip(drawn, truth, strict=True)], "doesn't touch"),
    }


@pytest.mark.parametrize("case", sorted(_not_a_body()))
def test_drawings_that_are_not_a_body_get_a_friendly_message(case):
    drawn, words = _not_a_body()[case]
    result = recognise_parts(drawn)
    assert not result.ok and words in " ".join(result.problems)
    assert all(len(p) < 200 and "\n" not in p for p in result.problems)
    with pytest.raises(SketchProblem):
        build_character(drawn, "X")


@pytest.mark.parametrize("seed", range(12))
def test_seven_random_scribbles_never_become_a_character(seed):
    with pytest.raises(SketchProblem):
        build_character(_scribble(100 + seed, 7), "X")


@pytest.mark.parametrize("gone", PARTS)
@pytest.mark.parametrize("pose", ["arms-out", "legs-apart", "big-head"])
def test_six_parts_say_which_one_is_missing(pose, gone):
    """For the app's silhouette hint: what is still to draw, and (with the body drawn, so
    the topology can place them) which stroke is which."""
    drawn, truth = strokes(POSES[pose], seed=1)
    keep = [i for i, p in enumerate(truth) if p != gone]
    result = recognise_parts([drawn[i] for i in keep])
    assert result.missing == (gone,) and not result.ok
    if gone != "body":
        assert {p: truth[keep[i]] for p, i in result.parts.items()} == {p: p for p in result.parts}


def test_oriented_box_major_axis():
    pts = [(100 + 50 * np.cos(a), 200 + 10 * np.sin(a)) for a in np.linspace(0, 6.28, 50)]
    rot = [(x * 0.6 - y * 0.8, x * 0.8 + y * 0.6) for x, y in pts]
    box = oriented_box(rot)
    assert box.half_major == pytest.approx(50, abs=1) and box.half_minor == pytest.approx(10, abs=1)
    assert abs(box.axis @ np.array([0.6, 0.8])) == pytest.approx(1.0, abs=1e-3)


def test_save_and_load_round_trip(tmp_path):
    mapping = build_character(strokes(Figure(), seed=6)[0], "Zed")
    save_character(mapping, tmp_path / "zed.yaml")
    loaded = load_character("zed", tmp_path)
    character = character_from_dict(loaded)
    assert loaded["links"] == mapping["links"] and character.name == "Zed"
    assert set(character.drawing["strokes"]) == set(mapping["drawing"]["strokes"])


def test_bad_drawn_strokes_are_data_errors(tmp_path):
    mapping = build_character(strokes(Figure(), seed=6)[0], "Zed")
    mapping["drawing"]["strokes"]["elbow"] = [[[0, 0], [1, 1]]]
    with pytest.raises(DataError, match="drawing.strokes.elbow"):
        save_character(mapping, tmp_path / "zed.yaml")
    assert not (tmp_path / "zed.yaml").exists()


@pytest.mark.parametrize("name", ["default", "../x", "a/b", ""])
def test_new_character_names_are_plain_and_not_the_default(name):
    with pytest.raises(DataError):
        new_character_path(name)
