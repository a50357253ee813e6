"""The hop's tuck (behaviours.tuck) does not make the hop faster than a body can move.

Issue 16 / review 5 F4: the feet are tucked up over the hat's whole bar. Tucked as fast as
a leg per 0.15 s from take-off to touch-down, on top of the flight's own speed, the feet
and knees went 41-78 px a frame where the untucked hop stayed under 40 (a free foot also
jumped 16-18 px as its lift began in the push-off), and the speed governor slowed 12 more
corpus hops (x1.01-x1.15, drawn in 0.45-1.4 s) and the fast ones more (stress 181 x1.64 ->
x1.85, its landing then 3.3 px short). The tuck is now planned under the limit: its lift
grows only as fast as keeps the foot's climb within TUCK_SPEED_PX_S (none at take-off and
touch-down), the free foot is held no higher than the landing can let down.

Measured as the governor measures (runner.Run: the need is the literal plan's fastest
joint over the 40 px a frame limit, with its margins): the same hop with its drawn top
known (tucked) and not (Motion.top None: no tuck) on hats of tests/shapes.py hat_path, both
ways, at three pen speeds.
"""

from __future__ import annotations

import dataclasses

import pytest

from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from tests.shapes import hat_path, mirror, stroke
from tests.synth_helpers import CHARACTER, SCENE, sweep

HATS = ((60, 40), (100, 60), (80, 60), (140, 50))     # (width, height) px
SPEEDS = (300.0, 600.0, 900.0)                        # pen px/s
STRETCH_SLACK = 0.03   # a hop slowed untucked may be slowed this share more tucked


def _timing(shape, speed: float, way: str, tucked: bool):
    points = stroke(hat_path(300, *shape), speed_px_s=speed)
    if way == "left":
        points = mirror(points)
    motions = analyze([points], SCENE).motions
    assert [m.kind for m in motions] == ["hop"] and motions[0].top is not None
    if not tucked:
        motions = [dataclasses.replace(motions[0], top=None)]
    frames, timings = perform(motions, CHARACTER, SCENE, 60.0)
    return timings[0]


# (a wide, low hat hopped backwards, drawn fast, had its landing knee faster than untucked,
# the governor's need 0.98 -> 1.09, a strict xfail until hat23: the backward hop's ascent
# key keeps the hopping foot under the hips, so the reach for the landing is shorter)
# (jj23's held landing foot, no farther from the hips than keyed, makes it so too.)
CASES = [(shape, speed, way)
         for shape in HATS for speed in SPEEDS for way in ("right", "left")]


# every hat both ways at the fastest pen (where the governor works hardest, and where the
# backward hop above failed) in the default run; the slower pens with the long checks
@pytest.mark.parametrize("shape,speed,way", sweep(CASES, lambda shape, speed, way:
                                                   speed == max(SPEEDS)))
def test_the_tuck_does_not_make_a_hop_too_fast(shape, speed, way):
    """A hop the governor leaves at its drawn time untucked it leaves there tucked too;
    one it slows anyway it slows at most STRETCH_SLACK more."""
    tucked = _timing(shape, speed, way, True)
    plain = _timing(shape, speed, way, False)
    if plain.stretch == 1.0:
        assert tucked.stretch == 1.0, (tucked.literal.need, plain.literal.need)
    else:
        assert tucked.stretch <= plain.stretch * (1.0 + STRETCH_SLACK), (
            tucked.stretch, plain.stretch)


# corpus hops the governor keeps at their drawn time untucked (main), which hat20's tuck
# slowed x1.01-x1.15 (tests/corpus/tuning; the session and the hop's index), and slow
# hops (drawn in 1.9-3.3 s) that hat21's tuck slowed to x5.1-x8: its free foot, tucked over
# the hips plant_feet had put over the landing foot, stayed there as the landing moved the
# hips 30-36 px back (the CoM on its way) and jumped to them as the tuck ended (33 px in an
# instant; fsm._com_at): a jump no slowing shrinks (tests/corpus/<split>)
KEPT = (("tuning", "073_hop_right_1.json", 0), ("tuning", "077_hop_left_2.json", 0),
        ("tuning", "180_hops_right_0.json", 0), ("tuning", "258_odd-zigzag_0.json", 2),
        ("stress", "073_hop_right_1.json", 0), ("stress", "180_hops_right_0.json", 0),
        ("stress", "180_hops_right_0.json", 1), ("stress", "238_random-chain_right_16.json", 1),
        ("heldout", "200_fig6.18-step-leap-flip-shuffle-hop_right_2.json", 4))


@pytest.mark.parametrize("split,name,index", KEPT)
def test_a_corpus_hop_drawn_at_a_body_s_speed_keeps_its_time_tucked(split, name, index):
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.io.session import load_session
    from doodles.services.scene import scene_for

    session = load_session(f"tests/corpus/{split}/{name}")
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character), "default")
    motions = analyze(session.strokes, scene).motions
    assert motions[index].kind == "hop" and motions[index].top is not None
    _, timings = perform(motions, character, scene, 60.0)
    assert timings[index].stretch == 1.0, (timings[index].stretch, timings[index].literal.need)
