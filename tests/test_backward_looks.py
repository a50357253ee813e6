"""Issue 16: moves drawn leftwards look backwards, and the small pose flaws (outside review).

The 2D character always faces right, so a doodle drawn leftwards moves it backwards (SPEC
section 5). Each check is measured on hand-made Motions both ways (tests/synth_helpers.py),
on the frames the synthesis gives: the trunk's lean, the feet's pitch, the knees and the
hips, in screen px (y down) at the default character (leg 112 px).
"""

from __future__ import annotations

import pytest

from tests.synth_helpers import GROUND_Y, chain, knee_bend_deg, motion, run_once
from tests.test_motion_looks import _lean_deg, _mirrored  # the trunk's lean; leftwards

STEPS = {
    "tiptoe": (("tiptoe", 200, 260, 25, 0.5, 0, 215), ("tiptoe", 260, 320, 25, 0.5, 0, 275),
               ("tiptoe", 320, 380, 25, 0.5, 0, 335)),
    "stomp": (("stomp", 200, 280, 40, 0.6, 0, 265), ("stomp", 280, 360, 40, 0.6, 0, 345),
              ("stomp", 360, 440, 40, 0.6, 0, 425)),
    "walk": (("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6)),
}


def _frames(specs, direction: str):
    return run_once(chain(*(specs if direction == "right" else [_mirrored(s) for s in specs])))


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
    return [f for f in run_once([m]) if f.motion_index == 0]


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
        assert max(knee_bend_deg(f, support) for f in step) <= 8.0
        down = [f for f in step if f.state.startswith("DOWN")]
        assert max(knee_bend_deg(f, swing) for f in down) <= 20.0


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_stiff_walk_swings_a_straight_leg(direction):
    """The swing leg too stays nearly straight: no knee bends more than 35 degrees."""
    specs = (("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6))
    frames = [f for f in _frames(specs, direction) if f.motion == "stiff-walk"]
    assert max(max(knee_bend_deg(f, "l"), knee_bend_deg(f, "r")) for f in frames) <= 35.0


def test_a_cartwheel_turns_the_way_it_travels():
    """The wheel turns towards the travel: clockwise on screen rightwards (the head goes
    right and down), anticlockwise leftwards, so the hands go down on the side it goes to.
    (The turn is WHEEL, up to upside down over the hands, and OVER, down onto the feet:
    the cartwheel goes over on its hands, synth/wheel.py.)"""
    for (x0, x1), sign in (((300, 460), 1.0), ((700, 540), -1.0)):
        frames = [f for f in run_once([motion("cartwheel", x0, x1, 120, 1.2, 1)])
                  if f.motion_index == 0 and f.state in ("WHEEL", "OVER")]
        leans = [_lean_deg(f) for f in frames]
        turned = sum((b - a + 180.0) % 360.0 - 180.0 for a, b in zip(leans, leans[1:]))
        assert sign * turned > 180.0, (x0, x1, turned)


JUMPS = ("jump", "leap", "hop", "jump-stomp")


def _jump_frames(kind: str, direction: str):
    """The frames of the jump-like move of test_motion_looks' chain (a leap after a walk)."""
    from tests.test_motion_looks import moves
    motions = moves(kind, direction)
    index = next(i for i, m in enumerate(motions) if m.kind == kind)
    return [f for f in run_once(motions) if f.motion_index == index]


def _states(frames, *names: str) -> list:
    return [f for f in frames if f.state.startswith(names)]


def _hands_along(frame, sign: float) -> float:
    """The hands' mean x from the shoulders along the travel (px, + the way it goes)."""
    j = frame.joints
    return sign * (0.5 * (j["hand_l"][0] + j["hand_r"][0]) - j["neck"][0])


@pytest.mark.parametrize("kind", JUMPS)
@pytest.mark.parametrize("direction", ["right", "left"])
def test_jumping_backwards_leans_into_the_travel(kind, direction):
    """Leftwards the character (facing right) jumps backwards (outside review: the forward
    jump's upper body, the trunk 18-30 degrees away from the travel at take-off and in
    the air; the leap 27, the hop 21, the jump-stomp 25-27): from the wind-up to the
    touch-down the trunk never leans more than 2 degrees away from the travel, and it
    leans 3 degrees or more into it on average as it pushes off. Forwards the jump is as
    it was: the push-off leans 20 degrees or more forward on average."""
    frames = _jump_frames(kind, direction)
    sign = 1.0 if direction == "right" else -1.0
    launch = [sign * _lean_deg(f) for f in _states(frames, "LAUNCH")]
    if direction == "right":
        assert sum(launch) / len(launch) >= 20.0, launch
        return
    air = _states(frames, "ANTICIPATE", "LAUNCH", "ASCENT", "DESCENT")
    assert min(sign * _lean_deg(f) for f in air) >= -2.0
    assert sum(launch) / len(launch) >= 3.0, launch


@pytest.mark.parametrize("kind", ["jump", "leap", "hop"])
@pytest.mark.parametrize("direction", ["right", "left"])
def test_jumping_backwards_swings_the_arms_the_way_it_goes(kind, direction):
    """A person jumping backwards reaches forward in the crouch and swings the arms back,
    the way the body goes (outside review: leftwards the arms went back in the crouch,
    then 73-80 px forward, away from the travel, in the air): going up, the hands are on
    average at or past the shoulders along the travel, and in the air they are never more
    than 30 px behind them (against the travel). Forwards the arms swing up ahead as
    before (40 px or more ahead on average going up). The jump-stomp keeps its fists at
    the chest both ways (thesis Figure 6.3), so it is not in this check."""
    frames = _jump_frames(kind, direction)
    sign = 1.0 if direction == "right" else -1.0
    ascent = [_hands_along(f, sign) for f in _states(frames, "ASCENT")]
    mean = sum(ascent) / len(ascent)
    if direction == "right":
        assert mean >= 40.0, mean
        return
    assert mean >= 0.0, mean
    air = [_hands_along(f, sign) for f in _states(frames, "ASCENT", "DESCENT")]
    assert min(air) >= -30.0, min(air)


def _still_s(frames, fps: float = 60.0) -> float:
    """The longest time the CoM moves less than 0.1 px along the ground from frame to frame."""
    run_, best = 0, 0
    for a, b in zip(frames, frames[1:]):
        run_ = run_ + 1 if abs(b.com[0] - a.com[0]) < 0.1 else 0
        best = max(best, run_)
    return best / fps


@pytest.mark.parametrize("kind", JUMPS)
def test_a_backward_wind_up_keeps_moving(kind):
    """The synthesis keeps a wind-up's CoM from going back against the travel
    (fsm._toward_travel); the forward crouch, played leftwards, would have, so the CoM was
    held standing still (outside review: the leap's 0.42 s). The backward wind-up sits
    back into the travel and pushes off leaning into it, so its CoM never stands still
    0.1 s from the start of the crouch to the take-off, and never goes back against the
    travel by more than 0.5 px."""
    frames = _states(_jump_frames(kind, "left"), "ANTICIPATE", "LAUNCH")
    assert _still_s(frames) <= 0.1, _still_s(frames)
    x0 = frames[0].com[0]
    assert max(f.com[0] - x0 for f in frames) <= 0.5


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_tiptoe_from_standing_does_not_lurch_against_the_travel(direction):
    """The first tiptoe from standing rolls both feet onto their toes, and the hips follow
    the ankles forward (the way the character faces): leftwards, against the travel
    (outside review: 14-15 px in the first 0.08 s, up to 7 px a frame). The backward DOWN
    keeps the foot in front (about to reach back) low on its toes, so in the first 0.08 s
    the CoM and the hips go at most 3 px against the travel, and no frame of the chain
    moves the CoM more than 2 px against it; forwards they never go back at all."""
    frames = _frames(STEPS["tiptoe"], direction)
    sign = 1.0 if direction == "right" else -1.0
    first = frames[0]
    early = [f for f in frames if f.t <= first.t + 0.08 + 1e-9]
    com = max(-sign * (f.com[0] - first.com[0]) for f in early)
    hips = max(-sign * (f.joints["pelvis"][0] - first.joints["pelvis"][0]) for f in early)
    worst = max(-sign * (b.com[0] - a.com[0]) for a, b in zip(frames, frames[1:])
                if b.motion == "tiptoe")
    bound = 0.1 if direction == "right" else 3.0
    assert com <= bound and hips <= bound, (com, hips)
    assert worst <= (1.0 if direction == "right" else 2.0), worst


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_tiptoe_raises_its_hands_without_flinging_them(direction):
    """The tiptoe's sneaky hands come up in front of the chest. Leftwards the first DOWN
    swung the upper arm 32 degrees forward and then back to 20 and 15, so with the forearm
    passing level the hands flung out ahead of the body and folded back (fifth review F9:
    10.5 px past the pose, median of 26 corpus tiptoes; 13.7 at worst). Over the first
    step the hands reach at most 4 px further ahead of the CoM than they are as it ends."""
    frames = [f for f in _frames(STEPS["tiptoe"], direction) if f.motion_index == 0]

    def ahead(f) -> float:  # the hand furthest the way the character faces, from the CoM
        return max(f.joints["hand_l"][0], f.joints["hand_r"][0]) - f.com[0]

    assert max(ahead(f) for f in frames) - ahead(frames[-1]) <= 4.0


def _retreat_px(frames, sign: float) -> float:
    """The CoM's largest retreat against the travel: how far (px) it falls back from the
    farthest along the travel it has been since the move began (its start included)."""
    best, worst = -float("inf"), 0.0
    for f in frames:
        along = sign * (f.com[0] - frames[0].com[0])
        best = max(best, along)
        worst = max(worst, best - along)
    return worst


def test_a_backward_tiptoe_does_not_rock_forwards_first():
    """Stepping back, the support foot rolls up onto its toes, its ankle going forwards
    (the way the character faces), and the hips followed the feet's midpoint: leftwards
    the CoM went 5-6 px forwards before the step back (sixth outside review F7: median
    4.9 px over 44 corpus tiptoes drawn leftwards, worst 6.3; rightwards 1.1, 2.3). The
    hips of a step back stay behind where it started them (behaviours.hips_over_feet), so
    over each step of a leftward chain from standing the CoM never falls back more than
    1.5 px from its farthest along the travel (rightwards the rise goes with the travel)."""
    frames = _frames(STEPS["tiptoe"], "left")
    for index in range(len(STEPS["tiptoe"])):
        step = [f for f in frames if f.motion_index == index]
        assert _retreat_px(step, -1.0) <= 1.5, (index, _retreat_px(step, -1.0))
