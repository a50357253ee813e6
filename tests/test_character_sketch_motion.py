"""Drawn characters move like the default one (issue 5; thesis 3.2, Figure 6.27): every
bundled drawn character walks and jumps with its feet on the ground, lands where the
doodle ends and keeps its bones; the scene's thresholds follow its legs; it is drawn with
the child's own strokes, carried by its bones; `main.py character new` builds one."""

from __future__ import annotations

import math
import os

import numpy as np
import pygame
import pytest
from figure_strokes import Figure, strokes

import main
from doodles.character import proportions
from doodles.character.skeleton import END, JOINT_NAMES, START
from doodles.character.sketch import recognise_parts
from doodles.character.sketch_links import full_joints
from doodles.io.character import load_character
from doodles.io.character import read_character as load
from doodles.io.names import CHARACTERS_DIR, known_names
from doodles.io.session import Session, save_session
from doodles.motion.simulate import simulate_motions
from doodles.motion.types import Motion
from doodles.places import user_characters_dir
from doodles.render.draw import SKY, draw_character, draw_scene, drawn_link_points
from doodles.render.gif import render_gif
from doodles.services.scene import scene_for
from doodles.world.goals import airborne_kinds
from tests.synth_helpers import (
    GROUND_Y,
    SCENE,
    ankles_mean_x,
    chain,
    last_frame_of,
    max_sink,
    performed,
    planted_drift,
)

DRAWN = [n for n in known_names(CHARACTERS_DIR)
         if load_character(n).get("drawing", {}).get("strokes")]


def test_at_least_three_drawn_characters_with_very_different_legs():
    legs = {n: load(n).skeleton for n in DRAWN}
    assert len(legs) >= 3
    ratios = [s.length("thigh_l") / s.length("shin_l") for s in legs.values()]
    sizes = [s.leg_length() / s.length("head") for s in legs.values()]
    assert max(ratios) > 3 * min(ratios) and max(sizes) > 3 * min(sizes)


def _moves(character) -> list[Motion]:
    """A jump then two steps, sized to the character's legs (as a child would draw them)."""
    leg = character.skeleton.leg_length()
    step, jump = 0.55 * proportions.max_step_length({"thigh": leg, "shin": 0}), 1.6 * leg
    out, x, t = [], 200.0, 0.0
    for kind, width, height, duration in (("jump", jump, 1.3 * leg, 1.2),
                                          ("walk", step, 0.2 * leg, 0.6),
                                          ("walk", step, 0.2 * leg, 0.6)):
        out.append(Motion(kind, 0, t, t + duration, (x, GROUND_Y), (x + width, GROUND_Y),
                          (x + width / 2, GROUND_Y - height), "right"))
        x, t = x + width, t + duration
    return out


@pytest.mark.parametrize("name", DRAWN)
def test_drawn_characters_walk_and_jump_on_the_ground(name):
    character = load(name)
    motions = _moves(character)
    frames = simulate_motions(motions, character, SCENE, 60)
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    assert np.isfinite(pts).all()
    assert max_sink(frames) <= 1.0                                  # no toe or heel sinks
    assert ankles_mean_x(last_frame_of(frames, 0)) == pytest.approx(motions[0].end[0], abs=3)
    lengths = np.hypot(*(pts[:, list(END)] - pts[:, list(START)]).transpose(2, 0, 1))
    assert np.max(np.abs(lengths / np.array(character.skeleton.lengths) - 1)) <= 0.01
    assert planted_drift(frames, ("walk",)) < 1.0                   # no skating
    skeleton, default = character.skeleton, load("default").skeleton
    size = max(1.0, *(skeleton.length(k) / default.length(k)     # longer limbs sweep further
                      for k in ("upper_arm_l", "lower_arm_l", "thigh_l", "shin_l")))
    assert np.max(np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1))) <= 40.0 * size


@pytest.mark.parametrize("name", DRAWN)
def test_scene_thresholds_follow_the_drawn_legs(name):
    links = load_character(name)["links"]
    scene = scene_for("default", name)
    leg = links["thigh"] + links["shin"]
    assert scene.max_step_length == pytest.approx(2 * leg * math.sin(math.radians(35)))
    assert scene.jump_threshold == pytest.approx(0.75 * leg)


def test_the_drawing_is_carried_by_its_bones():
    """In the drawn pose the stored strokes land back exactly on the child's strokes."""
    from doodles.character.sketch import build_character
    from doodles.character.sketch_links import LINK_JOINTS, _spaced
    drawn, _ = strokes(Figure(), seed=8)
    mapping = build_character(drawn, "C")
    result = recognise_parts(drawn)
    spaced = {p: _spaced(drawn[i]) for p, i in result.parts.items()}
    joints = full_joints(spaced, result.joints)
    placed = np.array([p for kind, lines in mapping["drawing"]["strokes"].items() for line in lines
                       for p in drawn_link_points(line, *(joints[n] for n in LINK_JOINTS[kind]))])
    every = np.concatenate(list(spaced.values()))
    nearest = np.min(np.hypot(*(placed[:, None, :] - every[None, :, :]).transpose(2, 0, 1)), axis=1)
    assert nearest.max() < 0.05 and len(placed) >= len(every)


def test_a_drawn_character_is_drawn_with_its_strokes():
    character = load(DRAWN[0])
    frame = simulate_motions([], character, SCENE, 60)[0]
    surface = pygame.Surface((SCENE.width, SCENE.height))
    draw_scene(surface, SCENE)
    draw_character(surface, frame.joints, character)
    ink = pygame.mask.from_threshold(surface, SKY, (1, 1, 1, 255))
    ink.invert()
    box = ink.get_bounding_rects()
    neck, crown = frame.joints["neck"], frame.joints["head"]
    assert any(r.collidepoint(int(crown[0]), int(crown[1]) + 3) for r in box)
    assert tuple(surface.get_at((int(neck[0]), int(neck[1]) - 400)))[:3] == SKY


def test_render_a_session_naming_a_drawn_character(tmp_path):
    from PIL import Image
    stroke = tuple((200.0 + 4 * i, GROUND_Y - 60 * math.sin(math.pi * i / 40), 0.02 * i)
                   for i in range(41))
    out = tmp_path / "drawn.gif"
    count = render_gif(Session(character=DRAWN[0], strokes=(stroke,)), out, fps=10, size=(320, 180))
    with Image.open(out) as gif:
        assert gif.n_frames == count > 3


def test_cli_character_new(tmp_path, capsys):
    name = f"pytest-{os.getpid()}"
    drawn, _ = strokes(Figure(), seed=9)
    good, six = tmp_path / "seven.yaml", tmp_path / "six.yaml"
    save_session(Session(strokes=tuple(tuple(map(tuple, s)) for s in drawn)), good)
    save_session(Session(strokes=tuple(tuple(map(tuple, s)) for s in drawn[:6])), six)
    target = user_characters_dir() / f"{name}.yaml"
    try:
        assert main.main(["character", "new", str(good), "--name", name]) == 0
        out = capsys.readouterr().out
        assert "head" in out and "lower leg" in out and target.is_file()
        assert load(name).skeleton.length("thigh_l") > 0
    finally:
        target.unlink(missing_ok=True)
    for argv in (["character", "new", str(six), "--name", name],
                 ["character", "new", str(good), "--name", "default"],
                 ["character", "new", str(good), "--name", "../evil"],
                 ["character", "new", str(tmp_path / "none.yaml"), "--name", name]):
        assert main.main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and ":" in err
    assert not target.exists() and load_character("default")["name"] == "Stick"


def _scaled(motions, k: float) -> list[Motion]:
    """The synthesis tests' doodles, stretched to a character's legs (k = its leg / 112 px)."""
    def sx(x: float) -> float:
        return 200 + (x - 200) * k
    return [Motion(m.kind, m.loops, m.start_time, m.end_time, (sx(m.start[0]), GROUND_Y),
                   (sx(m.end[0]), GROUND_Y), (sx(m.apex[0]), GROUND_Y - (GROUND_Y - m.apex[1]) * k),
                   m.direction) for m in motions]


LANDS = airborne_kinds()      # both feet come down where the doodle ends
# every move of the table, back to back (default-character px; _scaled to each character)
EVERY_MOVE = chain(("walk", 200, 290, 30, 0.6), ("tiptoe", 290, 360, 30, 0.6, 0, 305),
                   ("stomp", 360, 450, 40, 0.6, 0, 435), ("jump", 450, 610, 150, 1.2),
                   ("walk", 610, 700, 30, 0.6), ("leap", 700, 900, 150, 1.4),
                   ("hop", 900, 1020, 110, 1.2), ("jump-stomp", 1020, 1160, 160, 1.2),
                   ("stiff-walk", 1160, 1240, 25, 0.6), ("front-flip", 1240, 1440, 220, 2.0, 1),
                   ("back-flip", 1440, 1260, 230, 2.2, 1), ("moonwalk", 1260, 1180, 20, 1.2),
                   ("shuffle", 1180, 1240, 0, 0.5), ("slide", 1240, 1460, 0, 1.2),
                   ("walk", 1460, 1550, 30, 0.6))


def _must_shows(character, motions, what: str) -> None:
    """The synthesis issue's Must shows on one chain: landing, no sinking, no skating, no
    stretching, timing (the drawn time, or slowed only if a body could not do it: runner.py);
    and no hand through the floor (long arms in a crouch)."""
    frames, timings = performed(motions, character, SCENE, 60)   # (the default's: as
    # test_synthesis_moves performs them, the same key)
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    assert np.isfinite(pts).all(), what
    lengths = np.hypot(*(pts[:, list(END)] - pts[:, list(START)]).transpose(2, 0, 1))
    assert np.max(np.abs(lengths / np.array(character.skeleton.lengths) - 1)) <= 0.01, what
    assert max_sink(frames) <= 1.0, what                              # no toe or heel sinks
    hands = max(f.joints[h][1] - SCENE.ground_at(f.joints[h][0])      # screen y: + is below
                for f in frames for h in ("hand_l", "hand_r"))
    assert hands <= 0.0, f"{what}: a hand {hands:.1f} px below the ground"
    assert planted_drift(frames, ("walk", "tiptoe", "stomp", "stiff-walk")) < 1.0, what
    index = np.array([f.motion_index for f in frames])
    for i, m in enumerate(motions):
        rows = np.flatnonzero(index == i)
        shown = (rows[-1] + 1 - rows[0]) / 60.0                       # timing
        played = timings[i].t_end - timings[i].t_begin
        assert shown == pytest.approx(played, abs=1 / 60 + 1e-6), f"{what} #{i} {m.kind}"
        assert played == pytest.approx(m.duration_s) or timings[i].literal.need > 1.0
        if m.kind in LANDS:                                           # lands on the doodle's end
            landed = ankles_mean_x(frames[rows[-1]])
            if m.kind == "leap":              # ... the foot down first (issue 16)
                down = next(frames[r] for r in rows if frames[r].state.startswith("LANDING"))
                landed = frames[rows[-1]].joints[f"ankle_{down.planted[0]}"][0]
            assert landed == pytest.approx(m.end[0], abs=3), f"{what} #{i} {m.kind}"
    late = sum(t.t_end - t.t_begin - m.duration_s for t, m in zip(timings, motions, strict=True))
    assert frames[-1].t == pytest.approx(motions[-1].end_time + late, abs=1 / 60), what


# the default character in the default run; every drawn one with the long checks (the
# drawn ones' walks and jumps on the ground run in the default one, below)
CHARACTER_PARAMS = ["default", *(pytest.param(n, marks=pytest.mark.slow) for n in DRAWN)]


@pytest.mark.parametrize("name", CHARACTER_PARAMS)
def test_every_move_keeps_the_synthesis_must_shows(name):
    """Landing, no sinking, no skating, no stretching, timing (issue 3) for every move of
    the table, each alone, for every drawn character (and the default)."""
    from test_synthesis_moves import AIRBORNE, GROUNDED
    character = load(name)
    k = character.skeleton.leg_length() / 112.0
    moves = {**AIRBORNE, **GROUNDED}
    assert {m.kind for ms in moves.values() for m in ms} >= {m.kind for m in EVERY_MOVE}
    for move, motions in moves.items():
        _must_shows(character, _scaled(motions, k), f"{name} {move}")


@pytest.mark.parametrize("name", CHARACTER_PARAMS)
def test_every_move_in_a_mixed_chain(name):
    """The same Must shows with every move of the table in one chain, each starting from
    wherever the one before left the body (a jump right after a walk, a hop after a leap)."""
    from test_synthesis_moves import MIXED
    character = load(name)
    k = character.skeleton.leg_length() / 112.0
    _must_shows(character, _scaled(EVERY_MOVE, k), f"{name} every move")
    _must_shows(character, _scaled(MIXED, k), f"{name} mixed")


def test_long_arms_never_reach_through_the_floor():
    """A character whose hands hang near its feet crouches to land with its hands over the
    floor, not under it, and not resting on it either (contact.clear_arms: they slid along
    it as the arms swung, 11-18 px a frame; issue 16): the lowest hand at least the 5 cm
    band (0.06 of the leg) and at most twice that above it."""
    character = load("reach")
    assert character.skeleton.length("upper_arm_l") + character.skeleton.length("lower_arm_l") \
        > 0.8 * character.skeleton.leg_length()
    k = character.skeleton.leg_length() / 112.0
    motions = _scaled(chain(("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6)), k)
    frames = simulate_motions(motions, character, SCENE, 60)
    lowest = max(f.joints[h][1] for f in frames for h in ("hand_l", "hand_r"))
    band = 0.06 * character.skeleton.leg_length()
    assert GROUND_Y - 2.0 * band <= lowest <= GROUND_Y - band         # passing over the floor
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])
    assert np.max(np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1))) <= 40.0  # no pop
