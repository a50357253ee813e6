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


# Supports (issue 16, review8 N2): a cartwheel is hand, hand, foot, foot on the ground in
# turn (thesis A.4), not a headstand held in the air. A body whose head's drawn circle
# reaches further past its neck than its arms (bobble: 100.6 px on 65.5 px arms) cannot
# have a hand or a foot down as its head passes under its neck (synth/wheel.py:
# _head_tilt), so it goes over in a short flight; every other bundled body never leaves
# the ground. On main bobble was 37-65 frames (0.62-1.08 s) off the ground, its CoM
# going 35-38 px back against the travel; now 7-17 frames (0.12-0.28 s), 2-6 px.
BEAR_PX = 2.0            # a hand, toe or heel this near the ground holds the body up
AIR_MAX_S = 0.3          # ... a body that has to fly over its head: no longer than this
AIR_BACK_PX = 8.0        # ... nor its CoM more than this back against the travel in the air
SLIDE_PX = 1.0           # a hand within BEAR_PX of the ground in two frames moves this little


def _wheel_frames(frames):
    return [f for f in frames if f.state in ("WHEEL", "OVER")]


def _bearing(f, scene) -> float:
    """How high the lowest hand, toe or heel is above the ground (px)."""
    return min(scene.ground_at(f.joints[k][0]) - f.joints[k][1]
               for k in ("hand_l", "hand_r", "toe_l", "toe_r", "heel_l", "heel_r"))


def _head_fits(character) -> bool:
    """Whether the head's drawn circle reaches no further past the neck than the arms."""
    skel = character.skeleton
    r = skel.length("head") * float(character.drawing["head_radius_ratio"])
    return 0.5 * skel.length("head") + r <= (skel.length("upper_arm_l")
                                              + skel.length("lower_arm_l"))


def _air_runs(frames, scene):
    """The cartwheel's runs of frames with nothing within BEAR_PX of the ground."""
    runs, run = [], []
    for f in _wheel_frames(frames):
        if _bearing(f, scene) > BEAR_PX:
            run.append(f)
        elif run:
            runs.append(run)
            run = []
    return runs + ([run] if run else [])


@pytest.mark.parametrize("part", ["card", pytest.param("hand-made", marks=pytest.mark.slow)])
@pytest.mark.parametrize("direction", ["right", "left"])
@pytest.mark.parametrize("name", NAMES)
def test_a_cartwheel_is_held_up_by_its_hands_and_feet_not_flown(name, direction, part):
    """The card's cartwheel (and the hand-made ones, slow run), every frame of the wheel
    (WHEEL, OVER): a hand, toe or heel within BEAR_PX of the ground, but for a body whose
    head does not fit within its arms, which flies over its head for at most AIR_MAX_S,
    its CoM never more than AIR_BACK_PX back against the travel while it does (on main:
    bobble 54/49 frames on the card, 37-65 on the hand-made ones, 35-38 px back)."""
    character = _character(name)
    for label, scene, motions in _cases(direction, part):
        frames, _ = performed(list(motions), character, scene, 60.0, recover=True)
        runs = _air_runs(frames, scene)
        if _head_fits(character):
            assert not runs, (name, label, sum(map(len, runs)), "frames in the air")
            continue
        sign = 1.0 if motions[-1].end[0] >= motions[0].start[0] else -1.0
        for run in runs:
            assert run[-1].t - run[0].t <= AIR_MAX_S, (name, label, run[0].t, run[-1].t)
            along = [sign * f.com[0] for f in run]
            back = max(max(along[:k + 1]) - a for k, a in enumerate(along))
            assert back <= AIR_BACK_PX, (name, label, run[0].t, back)


@pytest.mark.parametrize("part", ["card", pytest.param("hand-made", marks=pytest.mark.slow)])
@pytest.mark.parametrize("direction", ["right", "left"])
@pytest.mark.parametrize("name", NAMES)
def test_a_hand_on_the_ground_does_not_slide(name, direction, part):
    """Every frame of the cartwheel and the recovery: a hand within BEAR_PX of the ground
    in two frames running moves at most SLIDE_PX between them (on main reach's long arms,
    rested on the floor by contact.clear_arms as they swung up through the crouch before
    the wheel, slid 15-18 px a frame for 2 frames: the card R and three hand-made ones)."""
    character = _character(name)
    for label, scene, motions in _cases(direction, part):
        frames, _ = performed(list(motions), character, scene, 60.0, recover=True)
        for a, b in zip(frames, frames[1:]):
            for hand in ("hand_l", "hand_r"):
                low = [scene.ground_at(f.joints[hand][0]) - f.joints[hand][1] for f in (a, b)]
                if max(low) <= BEAR_PX:
                    moved = abs(b.joints[hand][0] - a.joints[hand][0])
                    assert moved <= SLIDE_PX, (name, label, hand, b.t, b.state, moved)
