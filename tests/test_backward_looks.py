"""Issue 16: moves drawn leftwards look backwards, and the small pose flaws (outside review).

The 2D character always faces right, so a doodle drawn leftwards moves it backwards (SPEC
section 5). Each check is measured on hand-made Motions both ways (tests/synth_helpers.py),
on the frames the synthesis gives: the trunk's lean, the feet's pitch, the knees and the
hips, in screen px (y down) at the default character (leg 112 px).
"""

from __future__ import annotations

import math

import pytest

from tests.synth_helpers import GROUND_Y, chain, motion, run
from tests.test_motion_looks import _lean_deg, _mirrored  # the trunk's lean; leftwards

STEPS = {
    "tiptoe": (("tiptoe", 200, 260, 25, 0.5, 0, 215), ("tiptoe", 260, 320, 25, 0.5, 0, 275),
               ("tiptoe", 320, 380, 25, 0.5, 0, 335)),
    "stomp": (("stomp", 200, 280, 40, 0.6, 0, 265), ("stomp", 280, 360, 40, 0.6, 0, 345),
              ("stomp", 360, 440, 40, 0.6, 0, 425)),
    "walk": (("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6)),
}


def _frames(specs, direction: str):
    return run(chain(*(specs if direction == "right" else [_mirrored(s) for s in specs])))


def _knee_bend_deg(frame, side: str) -> float:
    """The angle between thigh and shin (0: a straight leg)."""
    h, k, a = (frame.joints[n] for n in ("pelvis", f"knee_{side}", f"ankle_{side}"))
    thigh = math.atan2(k[0] - h[0], k[1] - h[1])
    shin = math.atan2(a[0] - k[0], a[1] - k[1])
    return abs(math.degrees((thigh - shin + math.pi) % (2 * math.pi) - math.pi))


def _hips(frame) -> float:
    return GROUND_Y - frame.joints["pelvis"][1]


def _sides(frames, index: int) -> tuple[str, str]:
    """(support, swing) of step `index`: the foot planted while the other passes it."""
    passing = next(f for f in frames if f.motion_index == index
                   and f.state.startswith("PASSING"))
    (support,) = passing.planted
    return support, "l" if support == "r" else "r"


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_tiptoe_is_light(direction):
    """An airy tiptoe, not a crouched sneak (outside review: the trunk 13-16 degrees
    forward, the hips down to 99 px of 123): the trunk stays within 6 degrees of upright,
    the hips never drop more than 8 px below standing, and the support foot is up on its
    toes (its heel 8 px or more above its toe) as the other foot passes it."""
    every = _frames(STEPS["tiptoe"], direction)
    standing = _hips(every[0])                   # a run starts from the standing pose
    frames = [f for f in every if f.motion_index in (1, 2)]
    assert max(abs(_lean_deg(f)) for f in frames) <= 6.0
    assert min(_hips(f) for f in frames) >= standing - 8.0
    for index in (1, 2):
        support, _ = _sides(frames, index)
        for f in (f for f in frames if f.motion_index == index
                  and f.state.startswith(("PASSING", "UP"))):
            assert f.joints[f"toe_{support}"][1] - f.joints[f"heel_{support}"][1] >= 8.0, f.t


@pytest.mark.parametrize("kind", ["tiptoe", "stomp", "walk"])
@pytest.mark.parametrize("direction", ["right", "left"])
def test_stepping_backwards_puts_the_weight_back_and_the_toe_first(kind, direction):
    """Leftwards the character steps backwards (outside review: tiptoe and stomp reused
    the forward poses, the trunk 13-31 degrees forward, away from the travel): the trunk
    leans into the travel on average (1 degree or more; forwards it leans no way but
    forwards), and the foot reaching back comes down toe first (its heel 3 px or more above
    its toe half-way through CONTACT)."""
    frames = _frames(STEPS[kind], direction)
    sign = 1.0 if direction == "right" else -1.0
    step = [f for f in frames if f.motion_index == 1]
    lean = sign * sum(_lean_deg(f) for f in step) / len(step)
    assert lean >= (0.0 if direction == "right" else 1.0), lean
    if direction == "left":
        _, swing = _sides(frames, 1)
        contact = [f for f in step if f.state.startswith("CONTACT")]
        before = contact[len(contact) // 2]
        assert before.joints[f"toe_{swing}"][1] - before.joints[f"heel_{swing}"][1] > 3.0


def test_a_stomp_lifts_before_it_drops():
    """The knee is hauled up and the body drops INTO the footfall, not before the lift
    (outside review: the first stomp of a stroke squatted 38 px before its foot left the
    ground): until the swing foot leaves the ground the CoM stays within 5 px of
    standing; after the foot lands it goes 12 px or more lower than that, both ways."""
    for direction in ("right", "left"):
        frames = _frames(STEPS["stomp"], direction)
        standing = GROUND_Y - frames[0].com[1]
        _, swing = _sides(frames, 0)
        first = [f for f in frames if f.motion_index == 0]
        lifted = next(k for k, f in enumerate(first) if swing not in f.planted)
        before = min(GROUND_Y - f.com[1] for f in first[:lifted])
        landed = [f for f in first[lifted:] if swing in f.planted]
        after = min(GROUND_Y - f.com[1] for f in landed)
        assert before >= standing - 5.0, (direction, standing, before)
        assert after <= before - 12.0, (direction, before, after)


def _skip(direction: str):
    m = motion("skip", 300, 440, 50, 0.7) if direction == "right" \
        else motion("skip", 700, 560, 50, 0.7)
    return [f for f in run([m]) if f.motion_index == 0]


def test_a_backward_skip_keeps_its_knee_in():
    """Skipping forwards the free knee is driven high in front (45 px or more ahead of
    the hips as it drives and floats); skipping backwards (outside review: the same poses,
    the knee thrown 54-56 px forward while the body went back) the foot is tucked up
    behind and no knee is more than 32 px ahead of the hips, the trunk leaning into the
    travel."""
    for direction, sign in (("right", 1.0), ("left", -1.0)):
        frames = _skip(direction)
        for state in ("DRIVE", "FLOAT"):
            f = [f for f in frames if f.state == state][-1]
            ahead = max(f.joints[f"knee_{s}"][0] for s in ("l", "r")) - f.joints["pelvis"][0]
            assert (ahead >= 45.0) if direction == "right" else (ahead <= 32.0), (state, ahead)
            assert sign * _lean_deg(f) > 2.0, (direction, state)


def _leap_spread(direction: str) -> float:
    specs = (("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6))
    frames = [f for f in _frames(specs, direction) if f.motion_index == 1]
    top = min(frames, key=lambda f: f.com[1])
    return abs(top.joints["ankle_l"][0] - top.joints["ankle_r"][0])


def test_a_backward_leap_opens_its_legs():
    """At the top of the leap the feet are far apart both ways (outside review: leftwards
    they were 104 px apart, forwards 200 px): leftwards at least 150 px and at least 0.75
    of the forward leap's."""
    right, left = _leap_spread("right"), _leap_spread("left")
    assert left >= 150.0 and left >= 0.75 * right, (left, right)


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_stiff_walk_keeps_its_support_leg_straight(direction):
    """Stiff = straight legs: the support leg stays within 8 degrees of straight the
    whole step, both ways, and the foot behind rolls onto its toes with the knee bent 20
    degrees at most (27 before)."""
    specs = (("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6))
    frames = _frames(specs, direction)
    for index in (0, 1):
        support, swing = _sides(frames, index)
        step = [f for f in frames if f.motion_index == index]
        assert max(_knee_bend_deg(f, support) for f in step) <= 8.0
        down = [f for f in step if f.state.startswith("DOWN")]
        assert max(_knee_bend_deg(f, swing) for f in down) <= 20.0


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_stiff_walk_swings_a_straight_leg(direction):
    """The swing leg too stays nearly straight: no knee bends more than 35 degrees."""
    specs = (("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6))
    frames = [f for f in _frames(specs, direction) if f.motion == "stiff-walk"]
    assert max(max(_knee_bend_deg(f, "l"), _knee_bend_deg(f, "r")) for f in frames) <= 35.0


def test_a_cartwheel_turns_the_way_it_travels():
    """The wheel turns towards the travel: clockwise on screen rightwards (the head goes
    right and down), anticlockwise leftwards, so the hands go down on the side it goes to."""
    for (x0, x1), sign in (((300, 460), 1.0), ((700, 540), -1.0)):
        frames = [f for f in run([motion("cartwheel", x0, x1, 120, 1.2, 1)])
                  if f.motion_index == 0 and f.state == "WHEEL"]
        leans = [_lean_deg(f) for f in frames]
        turned = sum((b - a + 180.0) % 360.0 - 180.0 for a, b in zip(leans, leans[1:]))
        assert sign * turned > 180.0, (x0, x1, turned)
