"""A cartwheel keeps every joint of every bundled character above the ground (issue 16).

wheel22's cartwheel over the hands was made for the default character's proportions: a
body whose head is longer than its arms (bobble: head 109 px, arms 66) put its head 60 px
into the ground upside down on its hands; one whose arms are twice its legs (reach: 178
against 94) bent its elbows 47-77 px through the floor; thighs put its head 6-11 px in.
Now the hips are never lower than keeps the trunk, the head's drawn circle and the
planted arms' elbows above the ground (synth/wheel.py: _trunk_floor, _kept_up), and a
hand leaving lifts as much as keeps its elbow up (_elbow_up): a body that cannot stand on
its hands turns with them just off the ground.

And it is a cartwheel on the hands for every body, both ways (seventh outside review F1:
bobble never got a hand within 31 px of the ground and rested on its big head; stilts had
both hands down in 1 of 7 cartwheels; thighs leftwards went over on its head, a hand held
at 20.5 px): frames with both hands on the ground, and none with the head's circle on it
while both hands are up (synth/wheel.py: _reached, and _flight for a head longer than
the arms).

Measured on hand-made motions (tests/synth_helpers.motion) and the cartwheel card's
doodle (up-loop + hat, analysed: bench/contact_sheet.from_card) on flat ground, both
ways, at 60 fps with the governor on; the five characters are
doodles/data/characters/*.yaml.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from bench.contact_sheet import from_card
from doodles.io.character import read_character
from tests.synth_helpers import SCENE, motion, performed

SINK_PX = 0.5            # no joint more than this under the ground in any frame
NAMES = sorted(p.stem for p in (Path(__file__).parents[1] / "doodles" / "data"
                                / "characters").glob("*.yaml"))
# both ways, a tall hat and a low one, slow and quick
CASES = [(300, 460, 220, 1.6), (700, 540, 220, 1.6), (600, 450, 120, 1.0),
         (650, 430, 200, 2.4), (520, 300, 180, 0.8)]
DOWN_PX = 2.0            # a hand this near the ground is down on it
HEAD_PX = 6.0            # the head's circle this near it, with both hands up ...
UP_PX = 10.0             # ... more than this, is the head holding the body up


@cache
def _character(name):
    return read_character(name)


@cache
def _card(direction):
    """The cartwheel card's doodle as the app analyses it: (scene, motions)."""
    _, scene, _, motions = from_card("cartwheel", direction)
    return scene, tuple(motions)


def _cases(direction, part):
    """(label, scene, motions) of the cartwheels here going that way: the card's doodle
    ("card") or the hand-made CASES ("hand-made")."""
    if part == "card":
        return [(f"card {direction}", *_card(direction))]
    return [(str(case), SCENE, (motion("cartwheel", *case, 1),)) for case in CASES
            if (case[1] >= case[0]) == (direction == "right")]


# The default run (issue 11: under 90 s) tries each body on one case, the one that put it
# under the ground before (b42c0c5: bobble's head 60.5 px and reach's elbow 65.3 px under
# in the quick low one, thighs' head 11.7 px in the slow tall one; default and stilts
# never went under: the quick one); .ci/run's slow run tries every body on the rest.
QUICK = {"thighs": CASES[3]}
QUICK_CASE = CASES[2]
BODY_CASES = [pytest.param(name, case, id=f"{name}-{case[0]}-{case[1]}-{case[2]}-{case[3]}",
                           marks=() if case == QUICK.get(name, QUICK_CASE) else pytest.mark.slow)
              for name in NAMES for case in CASES]


def _sink(frames) -> tuple[float, str]:
    return max((y - SCENE.ground_at(x), name) for f in frames
               for name, (x, y) in f.joints.items())


def _head_circle_low(f, character, scene) -> float:
    """How far the bottom of the head's drawn circle is above the ground (px)."""
    r = character.skeleton.length("head") * float(character.drawing["head_radius_ratio"])
    (nx, ny), (hx, hy) = f.joints["neck"], f.joints["head"]
    cx, cy = 0.5 * (nx + hx), 0.5 * (ny + hy)
    return scene.ground_at(cx) - (cy + r)


def _head_sink(frames, character) -> float:
    """How far the head's drawn circle (about the middle of its link, render/draw.py)
    goes under the ground (screen px, y down)."""
    r = character.skeleton.length("head") * float(character.drawing["head_radius_ratio"])
    worst = -1e9
    for f in frames:
        (nx, ny), (hx, hy) = f.joints["neck"], f.joints["head"]
        cx, cy = 0.5 * (nx + hx), 0.5 * (ny + hy)
        worst = max(worst, cy + r - SCENE.ground_at(cx))
    return worst


@pytest.mark.parametrize(("name", "case"), BODY_CASES)
def test_no_joint_of_any_character_goes_under_the_ground_in_a_cartwheel(name, case):
    """Every joint of every frame (the cartwheel and the recovery after it) at most
    SINK_PX under the ground, nor the head's drawn circle, for each bundled character,
    cartwheels both ways (before: bobble's head 60-61 px under, its circle 57-59, reach's
    elbows 46-66 px, thighs' head 11.7 px)."""
    character = read_character(name)
    assert len(NAMES) >= 5
    x0, x1, hat, secs = case
    frames, _ = performed([motion("cartwheel", x0, x1, hat, secs, 1)], character, SCENE,
                          60.0, recover=True)
    sink, joint = _sink(frames)
    assert sink <= SINK_PX, (name, case, joint, sink)
    assert _head_sink(frames, character) <= SINK_PX, (name, case)


@pytest.mark.parametrize("name,direction", [(n, d) for n in NAMES for d in ("right", "left")])
def test_no_joint_goes_under_the_ground_in_the_card_cartwheel(name, direction):
    """The card's doodle (its analysed up-loop and hat, not a hand-made motion): every
    joint and the head's circle at most SINK_PX under the ground, the recovery too (on
    main 092c21d thighs rightwards knelt 7.1 px through the floor in the REACH crouch
    before the wheel, seventh review F2: contact.keep_planted now keeps knees up)."""
    character = _character(name)
    scene, motions = _card(direction)
    frames, _ = performed(list(motions), character, scene, 60.0, recover=True)
    sink, joint = max((y - scene.ground_at(x), j) for f in frames
                      for j, (x, y) in f.joints.items())
    assert sink <= SINK_PX, (name, direction, joint, sink)
    assert max(-_head_circle_low(f, character, scene) for f in frames) <= SINK_PX


# the card's doodle in the default run, the hand-made ones (the body grid's) in the slow run
@pytest.mark.parametrize("part", ["card", pytest.param("hand-made", marks=pytest.mark.slow)])
@pytest.mark.parametrize("direction", ["right", "left"])
@pytest.mark.parametrize("name", NAMES)
def test_every_body_cartwheels_on_its_hands_not_its_head(name, direction, part):
    """Each cartwheel, the card's and the hand-made ones, has frames with both hands within
    DOWN_PX of the ground, and none with the head's circle within HEAD_PX of it while both
    hands are more than UP_PX up (on main: bobble 0 frames on both hands in all seven and
    11-75 on its head; stilts 0 on both hands in six; thighs leftwards, the card 0 and 6
    on its head, the 2.4 s one 14 on its head)."""
    character = _character(name)
    for label, scene, motions in _cases(direction, part):
        frames, _ = performed(list(motions), character, scene, 60.0, recover=True)
        both = on_head = 0
        for f in frames:
            up = [scene.ground_at(f.joints[h][0]) - f.joints[h][1] for h in ("hand_l", "hand_r")]
            both += max(up) <= DOWN_PX
            on_head += (min(up) > UP_PX
                        and _head_circle_low(f, character, scene) <= HEAD_PX)
        assert both > 0, (name, label, "never on both hands")
        assert on_head == 0, (name, label, on_head, "frames on its head")


HEAD_OFF_LEG = 0.05      # with a hand down, the head's circle at least this share of the
                         # leg off the floor (synth/wheel.py keeps it 0.1 of the leg)


@pytest.mark.parametrize("direction", ["right", "left"])
@pytest.mark.parametrize("name", NAMES)
def test_the_head_stays_off_the_floor_while_the_hands_are_down(name, direction):
    """The card's cartwheel: in no frame with a hand within DOWN_PX of the ground is the
    head's drawn circle within HEAD_OFF_LEG of the leg of it (on main 092c21d reach
    rightwards brushed the floor with it between its hands, 1.0 px, a tumble onto its
    head rather than a wheel over its hands: review7 F1)."""
    character = _character(name)
    scene, motions = _card(direction)
    frames, _ = performed(list(motions), character, scene, 60.0, recover=True)
    low = min(_head_circle_low(f, character, scene) for f in frames
              if min(scene.ground_at(f.joints[h][0]) - f.joints[h][1]
                     for h in ("hand_l", "hand_r")) <= DOWN_PX)
    assert low >= HEAD_OFF_LEG * character.skeleton.leg_length("r"), (name, direction, low)
