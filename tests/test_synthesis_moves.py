"""What the moves must show (issue 3): feet land where the doodle ends, nothing sinks,
planted feet stay planted, bones keep their length, timing is the drawing's."""

from __future__ import annotations

import math

import numpy as np
import pytest

from doodles.character.skeleton import LINK
from doodles.motion.synth.registry import default_controllers
from tests.synth_helpers import (
    GROUND_Y,
    ankles_mean_x,
    bone_errors,
    chain,
    joints_array,
    knee_bend_deg,
    last_frame_of,
    max_sink,
    max_step,
    motion,
    planted_drift,
    run,
    run_once,
)

AIRBORNE = {
    "jump": chain(("jump", 200, 400, 180, 1.2)),
    "leap": chain(("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6)),
    "hop": chain(("hop", 200, 330, 120, 1.2)),
    "jump-stomp": chain(("jump-stomp", 200, 360, 170, 1.2)),
    "front-flip": chain(("front-flip", 200, 420, 220, 2.0, 1)),
    "back-flip": chain(("back-flip", 600, 380, 240, 2.4, 2)),
    "backwards-jump": chain(("jump", 600, 450, 150, 1.2)),
    # the two motions that are data alone (issue 15)
    "skip": chain(("skip", 200, 350, 50, 1.1)),
    "cartwheel": chain(("cartwheel", 200, 360, 120, 1.9, 1)),
    "backwards-cartwheel": chain(("cartwheel", 600, 430, 130, 1.9, 1)),
}
GROUNDED = {
    "walk": chain(("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6),
                  ("walk", 380, 470, 30, 0.6)),
    "tiptoe": chain(("tiptoe", 200, 270, 30, 0.6, 0, 215), ("tiptoe", 270, 340, 30, 0.6, 0, 285)),
    "stomp": chain(("stomp", 200, 290, 40, 0.6, 0, 275), ("stomp", 290, 380, 40, 0.6, 0, 365)),
    "stiff-walk": chain(("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6)),
    "walk-back": chain(("walk", 500, 420, 30, 0.6), ("walk", 420, 340, 30, 0.6)),
    "moonwalk": chain(("moonwalk", 500, 420, 20, 1.2), ("moonwalk", 420, 340, 20, 1.2)),
    "shuffle": chain(("shuffle", 200, 260, 0, 0.5), ("shuffle", 260, 320, 0, 0.5)),
    "slide": chain(("slide", 200, 450, 0, 1.2), ("slide", 450, 700, 0, 1.2)),
}
MIXED = chain(("walk", 200, 290, 30, 0.6), ("jump", 290, 450, 150, 1.2),
              ("slide", 450, 650, 0, 1.0),
              ("walk", 650, 740, 30, 0.6), ("front-flip", 740, 900, 200, 2.0, 1),
              ("moonwalk", 900, 830, 20, 1.0), ("hop", 830, 950, 100, 1.2),
              ("tiptoe", 950, 1010, 25, 0.6, 0, 960), ("stiff-walk", 1010, 1090, 25, 0.6))
ALL = {**AIRBORNE, **GROUNDED, "mixed": MIXED}


@pytest.mark.parametrize("name", sorted(AIRBORNE))
def test_feet_land_where_the_doodle_ends(name):
    frames = run_once(AIRBORNE[name])
    for i, m in enumerate(AIRBORNE[name]):
        if m.kind == "leap":                  # the foot down first: tests/test_motion_as_drawn
            continue
        if m.kind not in ("walk",):
            assert ankles_mean_x(last_frame_of(frames, i)) == pytest.approx(m.end[0], abs=3)


def test_feet_land_where_the_doodle_ends_in_a_chain():
    frames = run_once(MIXED)
    for i, m in enumerate(MIXED):
        if m.kind in ("jump", "hop", "front-flip"):
            assert ankles_mean_x(last_frame_of(frames, i)) == pytest.approx(m.end[0], abs=3)


@pytest.mark.parametrize("name", sorted(ALL))
def test_sound_frames(name):
    frames = run_once(ALL[name])
    pts = joints_array(frames)
    assert np.isfinite(pts).all() and np.isfinite([f.com for f in frames]).all()
    assert max_sink(frames) <= 1.0                       # no toe or heel > 1 px underground
    assert bone_errors(frames) <= 0.01                   # bones within 1 %
    assert max_step(frames) <= 40.0                      # no joint jumps > 40 px at 60 fps


@pytest.mark.parametrize("name", ["walk", "tiptoe", "stomp", "stiff-walk", "walk-back"])
def test_planted_feet_stay_planted(name):
    frames = run_once(GROUNDED[name])
    assert any(len(f.planted) == 1 for f in frames)     # a foot really swings
    assert planted_drift(frames, ("walk", "tiptoe", "stomp", "stiff-walk")) < 1.0


def test_walk_steps_land_on_the_arc_ends_and_alternate():
    motions = GROUNDED["walk"]
    frames = run_once(motions)
    swings = []
    for i, m in enumerate(motions):
        end = last_frame_of(frames, i)
        swing = "l" if end.state.endswith("LEFT") else "r"
        swings.append(swing)
        heel_x = end.joints[f"heel_{swing}"][0]     # heel strike: the heel is on the ground
        flat_ankle_x = heel_x + 12 * math.sin(math.radians(15))
        assert flat_ankle_x == pytest.approx(m.end[0], abs=1.0)
        assert end.state.startswith("CONTACT")
    assert swings[0] != swings[1] != swings[2]


def test_walk_hips_over_the_feet_midpoint():
    frames = run_once(GROUNDED["walk"])
    for f in frames:
        if f.state.startswith("DOWN"):        # the first state eases in from the last pose
            continue
        mid = (f.joints["ankle_l"][0] + f.joints["ankle_r"][0]) / 2
        assert f.joints["pelvis"][0] == pytest.approx(mid, abs=1e-6)


def test_swing_foot_lifts_as_high_as_the_arc():
    low = run_once(chain(("walk", 200, 290, 15, 0.6)))
    high = run_once(chain(("walk", 200, 290, 45, 0.6)))
    lift = [min(f.joints[a][1] for f in fr for a in ("ankle_l", "ankle_r")) for fr in (low, high)]
    assert lift[0] - lift[1] > 20                         # screen y: smaller is higher


@pytest.mark.parametrize("name", ["jump", "jump-stomp"])
def test_feet_clear_the_apex(name):
    """config.yaml motion.jump_apex: feet (issue 16): at the CoM's peak the body's lowest
    point is at the drawn apex (the thesis's reading: tests/test_motion_as_drawn.py)."""
    motions = AIRBORNE[name]
    top = min(run_once(motions), key=lambda f: f.com[1])
    assert max(p[1] for p in top.joints.values()) == pytest.approx(motions[-1].apex[1], abs=3)


@pytest.mark.parametrize("name", ["front-flip", "back-flip"])
def test_com_peaks_at_the_apex(name):
    motions = AIRBORNE[name]
    frames = run_once(motions)
    assert min(f.com[1] for f in frames) == pytest.approx(motions[-1].apex[1], abs=5)


def test_low_apex_is_raised_above_take_off():
    frames = run_once(chain(("jump", 200, 400, 10, 1.2)))     # apex below the standing CoM
    assert min(f.com[1] for f in frames) < frames[0].com[1] - 5     # still goes up


def test_motion_lasts_as_long_as_its_doodle_and_speed_scales():
    slow = run_once(chain(("jump", 200, 400, 40, 1.2)))
    fast = run_once(chain(("jump", 200, 400, 40, 0.6)))
    assert (slow[-1].t == pytest.approx(1.2, abs=1 / 60)
            and fast[-1].t == pytest.approx(0.6, abs=1 / 60))
    def first(frames, state):
        return next(f.t for f in frames if f.state == state)
    assert first(fast, "LANDING") == pytest.approx(first(slow, "LANDING") / 2, abs=2 / 60)


def test_chain_plays_back_to_back_without_pops():
    frames = run_once(MIXED)
    total = sum(m.duration_s for m in MIXED)
    assert frames[-1].t == pytest.approx(total, abs=1 / 60)
    assert all(f.motion is not None for f in frames)
    boundaries = [k for k in range(1, len(frames))
                  if frames[k].motion_index != frames[k - 1].motion_index]
    assert len(boundaries) == len(MIXED) - 1
    pts = joints_array(frames)
    typical = np.median(np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max(axis=1))
    for k in boundaries:                          # no bigger jump at a hand-over than inside
        assert np.hypot(*(pts[k] - pts[k - 1]).T).max() < max(3 * typical, 12.0)


def test_flip_spins_once_per_loop_at_the_drawn_rate():
    for loops in (1, 2, 3):
        m = motion("back-flip", 200, 420, 240, 1.0 + loops * 0.6, loops=loops)
        frames = run_once([m])
        # the body's turn: the angle of the pelvis->neck line, unwrapped
        ang = np.unwrap([math.atan2(f.joints["neck"][0] - f.joints["pelvis"][0],
                                    -(f.joints["neck"][1] - f.joints["pelvis"][1]))
                         for f in frames])
        assert ang[-1] - ang[0] == pytest.approx(-2 * math.pi * loops, abs=0.05)   # backward
        spin = [f for f in frames if f.state == "SPIN"]
        assert spin and frames.index(spin[-1]) < next(i for i, f in enumerate(frames)
                                                      if f.state == "UNCURL")
    front = run_once([motion("front-flip", 200, 420, 240, 1.6, loops=1)])
    ang = np.unwrap([math.atan2(f.joints["neck"][0] - f.joints["pelvis"][0],
                                -(f.joints["neck"][1] - f.joints["pelvis"][1])) for f in front])
    assert ang[-1] - ang[0] == pytest.approx(2 * math.pi, abs=0.05)


def test_flip_tucks_and_jump_crouches():
    frames = run_once(AIRBORNE["front-flip"])
    spin = [f for f in frames if f.state == "SPIN"]
    knee_to_chest = min(math.dist(f.joints["knee_l"], f.joints["chest"]) for f in spin)
    assert knee_to_chest < 35                              # tucked into a ball
    jump = run_once(AIRBORNE["jump"])
    stand_hip = jump[0].joints["pelvis"][1]
    crouch = max(f.joints["pelvis"][1] for f in jump if f.state == "ANTICIPATE")
    assert crouch - stand_hip > 25                          # crouches before the take-off


def test_walk_styles_differ_visibly():
    keys = default_controllers()
    for a, b in (("walk", "tiptoe"), ("walk", "stomp"), ("tiptoe", "stomp")):
        names = [s.name for s in keys[a].states if s.name in {t.name for t in keys[b].states}]
        ka = np.array([keys[a].keyframes[s.keyframe] for s in keys[a].states if s.name in names])
        kb = np.array([keys[b].keyframes[s.keyframe] for s in keys[b].states if s.name in names])
        assert len(names) == 4                       # DOWN, PASSING, UP, CONTACT
        assert np.abs(ka - kb).max() > 20
    tiptoe = run_once(GROUNDED["tiptoe"])
    heels_up = [f.joints["heel_r"][1] < GROUND_Y - 4 or f.joints["heel_l"][1] < GROUND_Y - 4
                for f in tiptoe]
    assert all(heels_up[5:])                                # a tiptoe never puts a heel down


def test_stiff_walk_keeps_legs_straight():
    """Straight, or nearly: the support leg straight, the swing leg giving at most a tenth
    of its length at the knee so its foot clears the ground (issue 16)."""
    frames = run_once(GROUNDED["stiff-walk"])
    for f in frames[10:]:
        for side in "lr":
            hip_ankle = math.dist(f.joints["pelvis"], f.joints[f"ankle_{side}"])
            assert hip_ankle > (0.97 if side in f.planted else 0.89) * 112


@pytest.mark.parametrize("length, lift, duration", [(90, 30, 0.6), (60, 15, 0.5), (110, 40, 0.8),
                                                    (80, 20, 1.2)])
def test_stiff_walk_swings_a_straight_leg_forward(length, lift, duration):
    """Thesis A.3: both legs straight. The knee gives at passing, where a straight leg's foot
    would scuff (hips at the support leg's full reach), but not while the foot reaches ahead
    to its contact: there the leg is straight, as a stiff walk's is. A fixed give bent it
    33 degrees all the way (issue 16, fourth review F6), which read as a walk."""
    motions = chain(*[("stiff-walk", 200 + k * length, 200 + (k + 1) * length, lift, duration)
                      for k in range(3)])
    bends = []
    for f in run_once(motions):
        swing = [s for s in "lr" if s not in f.planted]
        if f.motion == "stiff-walk" and len(swing) == 1 \
                and f.joints[f"ankle_{swing[0]}"][0] > f.joints["pelvis"][0] + 10:
            bends.append(knee_bend_deg(f, swing[0]))
    assert len(bends) > 10
    # a knee bent under about 20 degrees reads as straight (the old give: 33)
    assert np.median(bends) < 20.0


def test_moonwalk_lifts_a_heel_and_drags_backwards():
    frames = run_once(GROUNDED["moonwalk"])
    ends = [a for a, b in zip(frames, frames[1:], strict=False)
            if a.state.startswith("LIFT") and a.state != b.state]
    assert len(ends) == 4
    assert all(min(f.joints["heel_l"][1], f.joints["heel_r"][1]) < GROUND_Y - 5 for f in ends)
    drag = [f for f in frames if f.state.startswith("DRAG")]
    assert all(max(f.joints["toe_l"][1], f.joints["toe_r"][1]) == pytest.approx(GROUND_Y, abs=0.5)
               for f in drag)
    toe_flat_dx = 14 + 12 * math.sin(math.radians(195))      # a foot's site from its toe tip
    toes = (frames[-1].joints["toe_l"][0] + frames[-1].joints["toe_r"][0]) / 2
    assert toes - toe_flat_dx == pytest.approx(340, abs=1)
    assert frames[-1].joints["head"][0] < frames[0].joints["head"][0] - 100    # went backwards


def test_slide_glides_on_one_foot():
    frames = run_once(GROUNDED["slide"])
    glide = [f for f in frames if f.state.startswith("GLIDE")]
    assert all(len(f.planted) == 1 for f in glide)
    assert max(min(f.joints["heel_l"][1], f.joints["heel_r"][1]) for f in glide) < GROUND_Y - 15
    assert {f.state.split("_")[0] for f in frames} == {"PREP", "PUSH", "GLIDE"}


def test_replay_is_bit_identical():
    # A fresh synthesis against the run's shared one (synth_helpers.performed: made in
    # this process or another, or fresh here if none has been): the same bits either way,
    # and one synthesis fewer when test_character_sketch_motion made it (issue 11).
    a, b = run(MIXED), run_once(MIXED)
    assert [f.to_json() for f in a] == [f.to_json() for f in b]
    assert joints_array(a).tobytes() == joints_array(b).tobytes()


def test_character_always_faces_right():
    frames = run_once(GROUNDED["walk-back"] + [])
    for f in frames:                                        # knees bend forward (+x)
        for side in "lr":
            hip, knee, ankle = (f.joints[n] for n in ("pelvis", f"knee_{side}", f"ankle_{side}"))
            cross = ((knee[0] - hip[0]) * (ankle[1] - hip[1])
                     - (knee[1] - hip[1]) * (ankle[0] - hip[0]))
            assert cross >= -1e-6


def test_no_motions_gives_one_resting_frame():
    frames = run_once([])
    assert len(frames) == 1 and frames[0].motion is None and frames[0].state is None


def test_heel_channel_is_foot_pitch():
    assert LINK["heel_l"] < LINK["toe_l"]
