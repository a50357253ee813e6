"""A cartwheel is hand, hand, foot, foot (fifth outside review, F3; synth/wheel.py).

It was a star turned in the air above the hat: on the cheat-sheet card no hand came lower
than 62 px above the ground and the hands passed 47-51 px through the hat's top. Now the
hands go down to the ground one after the other and stay where they were put, the body
turns over them with the legs spread, and the feet come down one after the other on the
far side, about the doodle's end. The hat's top is how high the feet go as they pass over
(upside down over the hands), within reach of a body on straight arms.

Measured on hand-made motions (tests/synth_helpers.motion) and on strokes drawn with
tests/shapes.py (a little loop, then a hat) analysed as the app does, both ways, at 60 fps
with the speed governor on (the app's playback).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.synthesis_check import check_frames
from doodles.pipeline import analyze
from tests.shapes import GROUND, hat_path, loop_path, mirror, stroke
from tests.synth_helpers import (
    CHARACTER,
    SCENE,
    bone_errors,
    joints_array,
    max_sink,
    motion,
    performed,
)

DOWN_PX = 1.0            # a foot this close to the ground is on it, a hand this close
HAND_DOWN_PX = 0.6       # (contact.ARM_CLEAR_PX 0.5 keeps every hand that far up)
DRIFT_PX = 0.5           # a hand on the ground moves at most this far while it is down
TOP_PX = 6.0             # the feet at the top within this of the drawn height (in reach)
UPSIDE_DEG = 5.0         # the body is upside down with its trunk this near straight down
STEP_PX = 40.0           # issue 3: no joint faster than this a 60 fps frame
WHEEL = ("WHEEL", "OVER")


def _wheel(frames) -> list:
    return [f for f in frames if f.motion == "cartwheel" and f.state in WHEEL]


def _height(frame, joint: str) -> float:
    return GROUND - frame.joints[joint][1]


def _contacts(frames) -> list[tuple[int, str]]:
    """(frame, limb) of each hand's first touch-down, and of each foot's first touch-down
    after it has left the ground, in order."""
    seen: list[tuple[int, str]] = []
    left = {"l": False, "r": False}
    for k, f in enumerate(frames):
        for s in "lr":
            if (f"hand_{s}" not in (n for _, n in seen)
                    and _height(f, f"hand_{s}") < HAND_DOWN_PX):
                seen.append((k, f"hand_{s}"))
            low = min(_height(f, f"{j}_{s}") for j in ("heel", "toe"))
            if low > 3.0 * DOWN_PX:
                left[s] = True
            elif left[s] and low < DOWN_PX and f"foot_{s}" not in (n for _, n in seen):
                seen.append((k, f"foot_{s}"))
    return seen


def _hand_drift(frames) -> float:
    """The farthest a hand moves from where it touched down while it stays down."""
    worst = 0.0
    for s in "lr":
        put = None
        for f in frames:
            hand = f.joints[f"hand_{s}"]
            if _height(f, f"hand_{s}") < HAND_DOWN_PX:
                put = hand if put is None else put
                worst = max(worst, math.dist(put, hand))
            else:
                put = None
    return worst


def _top(frames) -> float:
    """How high the feet go as they pass over: the higher ankle (the foot that kicked up
    first and leads over) as the body is upside down, its trunk nearest straight down
    (the other, which pushed off last, follows it up and over)."""
    def upside(f) -> float:
        (px, py), (nx, ny) = f.joints["pelvis"], f.joints["neck"]
        return abs(math.degrees(math.atan2(nx - px, ny - py)))   # 0: the neck straight down
    f = min(frames, key=upside)
    assert upside(f) <= UPSIDE_DEG
    return max(_height(f, "ankle_l"), _height(f, "ankle_r"))


CASES = [((300, 460), 220), ((700, 540), 220), ((300, 520), 250), ((650, 430), 200)]


@pytest.mark.parametrize("x,hat", CASES, ids=lambda v: str(v))
def test_a_cartwheel_puts_its_hands_down_then_its_feet(x, hat):
    """Both hands on the ground (within DOWN_PX), one after the other, then the feet one
    after the other; the hands do not move while down; the feet at the top as high as the
    hat (today within reach of the default character: 185-275 px); nothing under the
    ground, bones their length, no joint faster than 40 px a frame, the feet about the
    doodle's end (before: no hand lower than 62 px, no contact on the hands at all)."""
    x0, x1 = x
    m = motion("cartwheel", x0, x1, hat, 1.6, 1)
    frames, _ = performed([m], CHARACTER, SCENE, 60.0, recover=True)
    wheel = _wheel(frames)
    hands = min(min(_height(f, "hand_l"), _height(f, "hand_r")) for f in wheel)
    assert hands < HAND_DOWN_PX
    order = [name.split("_")[0] for _, name in _contacts(wheel)]
    assert order == ["hand", "hand", "foot", "foot"], order
    assert _hand_drift(wheel) <= DRIFT_PX
    assert abs(_top(wheel) - hat) <= TOP_PX
    assert max_sink(frames) <= 1.0 and bone_errors(frames) <= 0.01
    pts = joints_array(frames)
    assert float(np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max()) <= STEP_PX
    end = [f for f in frames if f.motion == "cartwheel"][-1]
    feet = 0.5 * (end.joints["ankle_l"][0] + end.joints["ankle_r"][0])
    assert feet == pytest.approx(x1, abs=3.0)


def test_a_backward_cartwheel_turns_the_other_way_over_its_hands():
    """Leftwards it turns anticlockwise on the screen: the hand that goes down first is
    the one on the left, and the head passes left of the hips on the way down."""
    for (x0, x1), sign in (((300, 460), 1.0), ((700, 540), -1.0)):
        frames, _ = performed([motion("cartwheel", x0, x1, 220, 1.6, 1)], CHARACTER, SCENE,
                              60.0, recover=False)
        wheel = _wheel(frames)
        (k1, first), (k2, second) = _contacts(wheel)[:2]
        assert sign * (wheel[k2].joints[second][0] - wheel[k1].joints[first][0]) > 0.0
        tipping = wheel[k1]                           # the first hand down: head leads
        assert sign * (tipping.joints["head"][0] - tipping.joints["pelvis"][0]) > 0.0


DRAWN = [(120, 120, 400), (200, 160, 400), (240, 200, 600), (160, 140, 250)]


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("hat,width,speed", DRAWN, ids=lambda v: str(v))
def test_a_drawn_cartwheel_goes_over_its_hands(hat, width, speed, way):
    """Drawn (a little loop, then a hat: tests/shapes.py) at several sizes and speeds:
    hand, hand, foot, foot, the hands planted; the feet at the top as high as the hat
    when it is within reach, else as high or as low as the body on its hands reaches."""
    loop = loop_path(200, 1, 25, 40, down=False)
    points = stroke(loop, hat_path(loop[-1][0], width, hat), speed_px_s=speed)
    points = mirror(points) if way == "left" else points
    motions = analyze([points], SCENE).motions
    assert [m.kind for m in motions] == ["cartwheel"]
    frames, _ = performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    wheel = _wheel(frames)
    assert min(min(_height(f, "hand_l"), _height(f, "hand_r")) for f in wheel) < HAND_DOWN_PX
    assert [n.split("_")[0] for _, n in _contacts(wheel)] == ["hand", "hand", "foot", "foot"]
    assert _hand_drift(wheel) <= DRIFT_PX
    reach = (185.0, 275.0)             # the default character's on straight arms
    want = min(max(hat, reach[0]), reach[1])
    assert abs(_top(wheel) - want) <= TOP_PX
    assert max_sink(frames) <= 1.0


# both ways, low to tall hats, 150-220 px long, drawn in 0.8-2.4 s
GRID = [(300, 450, 120, 1.0), (600, 450, 120, 1.0), (300, 520, 250, 1.6), (650, 430, 200, 2.4),
        (520, 300, 180, 0.8)]
BAND_CM, SKATE_M_S, LEG_CM = 5.0, 0.5, 90.0     # bench/synthesis_check.py's foot-skate rule


def _hand_skate(frames) -> int:
    """Frames in which a hand within 5 cm of the ground moves along it faster than 0.5 m/s
    (the foot-skate rule, for the hands a cartwheel stands on)."""
    px_cm = CHARACTER.skeleton.leg_length("l") / LEG_CM
    count = 0
    for s in "lr":
        h = np.array([_height(f, f"hand_{s}") for f in frames])
        x = np.array([f.joints[f"hand_{s}"][0] for f in frames])
        low = (h[1:] < BAND_CM * px_cm) & (h[:-1] < BAND_CM * px_cm)
        count += int((low & (np.abs(np.diff(x)) * 60.0 / (100.0 * px_cm) > SKATE_M_S)).sum())
    return count


@pytest.mark.parametrize("x0,x1,hat,secs", GRID, ids=lambda v: str(v))
def test_a_cartwheel_keeps_every_joint_over_the_floor_and_its_hands_and_feet_still(
        x0, x1, hat, secs):
    """Fifth review F3, what kept wheel20's cartwheel off main: no joint of any frame below
    the ground (a knee went 24-39 px through the floor as a leg came down off the hands),
    the hips never lower than half a leg as it goes over (the body lay on the ground, the
    hips 14-17 px up), no foot or hand sliding along the ground (4-7 and 2-4 frames), at
    its drawn time when drawn in a second or more (the limbs swept 45-86 px a frame: it
    played x1.8-2.1), the feet down within 2 px of the doodle's end. (The governor on.)"""
    m = motion("cartwheel", x0, x1, hat, secs, 1)
    frames, timings = performed([m], CHARACTER, SCENE, 60.0, recover=True)
    pts = joints_array(frames)
    assert float((pts[..., 1] - GROUND).max()) <= 1.0            # every joint, every frame
    wheel = _wheel(frames)
    assert min(_height(f, "pelvis") for f in wheel) >= 0.5 * CHARACTER.skeleton.leg_length("l")
    res = check_frames("cartwheel", [m], frames, SCENE, CHARACTER, 60.0, timings)
    assert res.skate_frames == 0, res.skate_worst
    assert _hand_skate(frames) == 0
    if secs >= 1.0:
        assert timings[0].stretch == 1.0
    end = [f for f in frames if f.motion == "cartwheel"][-1]
    assert 0.5 * (end.joints["ankle_l"][0] + end.joints["ankle_r"][0]) == pytest.approx(x1, abs=2.0)


def _upside(frame) -> float:
    (px, py), (nx, ny) = frame.joints["pelvis"], frame.joints["neck"]
    return abs(math.degrees(math.atan2(nx - px, ny - py)))   # 0: the neck straight down


@pytest.mark.parametrize("x0,x1,hat,secs", [(300, 460, 220, 1.6), (700, 540, 220, 1.6),
                                            (300, 450, 120, 1.0), (520, 300, 180, 0.8)],
                         ids=lambda v: str(v))
def test_a_cartwheel_comes_up_off_its_hands_as_it_went_down_onto_them(x0, x1, hat, secs):
    """Past the top the weight stays on the hands until the foot over first is down, so
    the body comes up out of the turn as it went down into it, its head never lower than
    on the way down (the cheat-sheet card at 1.12 s: handed off the hands onto that foot
    20-30 degrees before it was down, the body crouched like a crab, the top of its head
    11.9-13.0 px off the ground against 14.0-16.4 on the way down)."""
    frames, _ = performed([motion("cartwheel", x0, x1, hat, secs, 1)], CHARACTER, SCENE, 60.0,
                          recover=True)
    wheel = _wheel(frames)
    top = min(range(len(wheel)), key=lambda k: _upside(wheel[k]))
    going_down = min(_height(f, "head") for f in wheel[:top])
    coming_up = min(_height(f, "head") for f in wheel[top:])
    assert coming_up >= going_down, (going_down, coming_up)
