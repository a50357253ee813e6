"""3D strokes (issue 6): where a stroke starts, turns at every gesture, strokes in a row."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapes import arc_chain

from bench.landing3d import measure
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.services.scene import scene_for
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M
from doodles.world.perform3d import simulate_3d
from doodles.world.place3d import MAX_TURN_DEG_PER_S, TURN_MAX_SHARE

# steps zig-zagging across the screen in perspective: near, far, near, far
CORNERS = [(300, 665), (420, 620), (540, 665), (660, 620), (780, 665)]
ZIGZAG = arc_chain(CORNERS, 45, 0.45)
FAR_START = arc_chain([(900, 520), (980, 515)], 25, 0.4)       # a step far from the end
NEAR_START = arc_chain([(790, 668), (860, 668)], 25, 0.4)      # a step beside the end


@pytest.fixture(scope="module")
def character():
    return character_from_dict(load_character("default"), "characters/default.yaml")


def _feet(frame) -> np.ndarray:
    mid = (np.asarray(frame.joints["ankle_l"]) + np.asarray(frame.joints["ankle_r"])) / 2
    return np.array([mid[0], 0.0, mid[2]])


def test_the_character_starts_on_the_pens_first_ground_point(character):
    cam = Camera()
    result = simulate_3d([ZIGZAG], character, scene_for(), cam)
    first = cam.ground_point(*ZIGZAG[0][:2])
    assert np.linalg.norm(_feet(result.frames[0]) - first) < 0.02


def test_a_zigzag_turns_at_every_gesture(character):
    cam = Camera()
    result = simulate_3d([ZIGZAG], character, scene_for(), cam)
    assert [m.kind for m in result.motions] == ["walk"] * 4
    corners = [cam.ground_point(x, y) for x, y in CORNERS]
    for i, (a, b) in enumerate(zip(corners, corners[1:])):
        want = math.degrees(math.atan2(b[2] - a[2], b[0] - a[0]))
        end = result.ends[i]                                  # turned by the time it lands
        assert abs((end.heading_deg - want + 180) % 360 - 180) < 0.5, i
    turns = [abs((result.ends[i + 1].heading_deg - result.ends[i].heading_deg + 180) % 360 - 180)
             for i in range(3)]
    assert min(turns) > 60                                     # real zig-zag turns
    got = measure(result, character, 60)
    assert max(e for e, _, _ in got["landing"]) <= 0.02
    assert got["heading_deg"] <= 30.0


def _max_joint_step_px(frames) -> float:
    """The most any joint moves from one frame to the next, in screen px (PX_PER_M)."""
    names = list(frames[0].joints)
    pts = np.array([[f.joints[n] for n in names] for f in frames])
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=2).max()) * PX_PER_M


@pytest.mark.parametrize("strokes", [(ZIGZAG, FAR_START), (FAR_START, ZIGZAG)],
                         ids=["far ahead", "far behind"])
def test_a_stroke_far_away_is_jumped_to_not_popped(character, strokes):
    """Issue 16: between strokes nothing moves more than the joint-speed limit (40 px in a
    60 fps frame). A 3D stroke far from the character placed it at its start in one frame
    (298 and 599 px); it jumps there, turning towards it, and its move starts where drawn."""
    cam = Camera()
    result = simulate_3d(list(strokes), character, scene_for(), cam)
    assert [p.teleport for p in result.plans] == [True, True]
    assert _max_joint_step_px(result.frames) <= 40.0
    k = len(result.plans[0].motions)
    first = next(f for f in result.frames if f.motion_index == k)
    assert np.linalg.norm(_feet(first) - cam.ground_point(*strokes[1][0][:2])) < 0.05
    jumped = [f for f in result.frames if f.motion is None and f.state is not None
              and f.state.startswith(("ASCENT", "DESCENT"))]
    assert jumped                                   # it got there through the air
    assert max(f.com[1] for f in jumped) > max(f.com[1] for f in result.frames
                                                if f.motion == "walk")


def test_a_stroke_far_away_starts_there_and_one_nearby_carries_on(character):
    cam, scene = Camera(), scene_for()
    far = simulate_3d([ZIGZAG, FAR_START], character, scene, cam)
    assert [p.teleport for p in far.plans] == [True, True]
    first = [f for f in far.frames if f.motion_index == 4][0]
    assert np.linalg.norm(_feet(first) - cam.ground_point(*FAR_START[0][:2])) < 0.05
    near = simulate_3d([ZIGZAG, NEAR_START], character, scene, cam)
    assert [p.teleport for p in near.plans] == [True, False]
    end = near.ends[3]                                          # where the zig-zag left it
    k = next(i for i, f in enumerate(near.frames) if f.motion_index == 4)
    begin, rested = near.frames[k], near.frames[k - 1]
    assert rested.motion is None and rested.state is not None   # the recovery (issue 16)
    stance = [np.linalg.norm(np.subtract(f.joints["ankle_l"], f.joints["ankle_r"]))
              for f in (end, rested, begin)]
    assert stance[0] > 0.2 and stance[1] < 0.2              # landed apart, then stood up
    assert stance[2] == pytest.approx(stance[1], abs=0.03)   # and goes on from there: no pop
    assert np.linalg.norm(np.subtract(begin.joints["pelvis"], rested.joints["pelvis"])) < 0.05
    assert near.placements[4].start == pytest.approx(near.placements[3].end)
    got = measure(near, character, 60)
    assert max(e for e, _, _ in got["landing"]) <= 0.02 and got["heading_deg"] <= 30.0


def test_a_quick_move_with_a_sharp_turn_is_slowed_to_turn_in_time(character):
    # a step right, then a small quick one straight back: a 180 degree turn in 0.06 s
    quick = arc_chain([(500, 640), (600, 640)], 25, 0.4)
    back = [(600 - 50 * k / 12, 640 - 20 * math.sin(math.pi * k / 12), 0.4 + 0.06 * k / 12)
            for k in range(1, 13)]
    result = simulate_3d([tuple(quick) + tuple(back)], character, scene_for(), Camera())
    assert len(result.motions) == 2
    second = [f for f in result.frames if f.motion_index == 1]
    need = 180.0 / MAX_TURN_DEG_PER_S / TURN_MAX_SHARE
    assert second[-1].t - second[0].t >= need - 2 / 60          # slowed, not snapped
    got = measure(result, character, 60)
    assert got["heading_deg"] <= 30.0
    assert max(e for e, _, _ in got["landing"]) <= 0.02
