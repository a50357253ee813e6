"""The way to a far stroke's start is a run of real bounds (fifth review, F8).

It was one jump of any length: 900 px in one flight, the flight's two keys spread over up
to a second, so the body's shape changed 0.10-0.18 px per px it flew (bench/travel_check.py
shape/px) where a drawn jump's changes 0.31-0.37 (tuning 018_jump_right_0, 021_jump_left_0):
a cut-out thrown across the screen; and stretched so long, its wind-up was over before the
push (the pelvis only rose in the 0.2 s before lift-off). Now each bound is within a body's
reach (timeline.BOUND_LEGS), winds up right before it pushes, and moves like a drawn jump;
the feet land on the stroke's start; nothing moves more than 40 px a 60 fps frame.
"""

from __future__ import annotations

import numpy as np
import pytest
from synth_helpers import CHARACTER

from bench.travel_check import flights, measure, step_pair, travels
from doodles.motion.simulate import perform
from doodles.motion.timeline import BOUND_LEGS
from doodles.world.scene import flat_scene

LEG = CHARACTER.skeleton.leg_length("l")
DRAWN_JUMP_SHAPE = 0.3      # shape/px of a drawn jump (tuning 018 and 021: 0.31, 0.37)


@pytest.mark.parametrize("way", [1, -1], ids=["right", "left"])
@pytest.mark.parametrize("distance", [300, 600, 900])
def test_a_far_stroke_is_reached_by_bounds_a_body_can_make(distance, way):
    motions = step_pair(distance, way)
    frames, timings = perform(motions, CHARACTER, flat_scene(), 60.0, recover=True)
    assert timings[1].travelled
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, motions[1].start[0])
    reach = BOUND_LEGS["right" if way > 0 else "left"] * LEG
    assert got["bounds"] == int(np.ceil(distance / reach)), got       # the fewest that reach
    assert got["longest"] <= reach + 2.0, got                         # each within reach
    assert got["shape"] >= DRAWN_JUMP_SHAPE, got       # every flight moves like a jump's
    assert got["drop"] >= 10.0, got                    # a crouch right before each push
    assert got["off"] <= 2.0, got                      # lands on the stroke's start
    assert got["step"] <= 40.0, got                    # the joint-speed limit, seams and all
    assert got["s"] <= 3.0, got                        # across the screen within 3 s


@pytest.mark.parametrize("x0, x2", [(100, 1000), (1100, 150)], ids=["right", "left"])
def test_bounds_clear_a_pit_on_the_way(x0, x2):
    """levels/gap.yaml (a pit 90 px deep at x 560-740): split equally, a bound landed in
    the pit and climbed out (5.9 s, a joint 57 px in a frame); a body bounds to the edge
    and over, a backward one stretched past its reach if the pit is wider."""
    from doodles.motion.types import Motion
    from doodles.services.scene import scene_for
    scene = scene_for("gap", "default")
    g = scene.ground_at
    way = 1 if x2 > x0 else -1
    x1, x3 = x0 + 70 * way, x2 + 70 * way
    side = "right" if way > 0 else "left"
    motions = [Motion("walk", 0, 0.0, 0.5, (x0, g(x0)), (x1, g(x1)), ((x0 + x1) / 2, g(x0) - 30),
                      side, stroke=0),
               Motion("walk", 0, 1.0, 1.5, (x2, g(x2)), (x3, g(x3)), ((x2 + x3) / 2, g(x2) - 30),
                      side, stroke=1)]
    frames, _ = perform(motions, CHARACTER, scene, 60.0, recover=True)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, x2)
    assert got["longest"] <= BOUND_LEGS["right"] * LEG + 2.0, got     # within a forward reach
    landings = [(frames[e]) for _, e in flights(frames, a, b)]
    assert all(not 560 - 10 < (f.joints["ankle_l"][0] + f.joints["ankle_r"][0]) / 2 < 740 + 10
               for f in landings), got                                # never into the pit
    assert got["step"] <= 40.0 and got["s"] <= 3.5 and got["off"] <= 2.0, got


def test_every_bound_takes_off_and_lands_with_both_feet():
    motions = step_pair(600, -1)
    frames, _ = perform(motions, CHARACTER, flat_scene(), 60.0, recover=True)
    (a, b), = travels(frames)
    ups = flights(frames, a, b)
    assert len(ups) == 4
    for s, e in ups:                  # on the ground between bounds: a landing, not a glide
        assert frames[s - 1].planted == ("l", "r") and frames[e].planted == ("l", "r")


def test_in_3d_a_far_stroke_is_reached_by_forward_bounds():
    """3D (Ground3D.travel): the same bounds, always forwards (it turns to face the way):
    the 595 px to the zig-zag's start behind it were one jump of 0.73 s."""
    from shapes import arc_chain

    from doodles.services.scene import scene_for
    from doodles.world.camera import Camera
    from doodles.world.map3d import PX_PER_M
    from doodles.world.perform3d import simulate_3d
    zigzag = arc_chain([(300, 665), (420, 620), (540, 665), (660, 620), (780, 665)], 45, 0.45)
    far = arc_chain([(900, 520), (980, 515)], 25, 0.4)
    frames = simulate_3d([far, zigzag], CHARACTER, scene_for(), Camera()).frames
    lifts = [k for k in range(1, len(frames)) if frames[k].motion is None
             and (frames[k].state or "").startswith("ASCENT")
             and not (frames[k - 1].state or "").startswith("ASCENT")]
    assert len(lifts) == int(np.ceil(595 / (BOUND_LEGS["right"] * LEG)))   # 3 bounds

    def feet(f):
        return (np.asarray(f.joints["ankle_l"]) + np.asarray(f.joints["ankle_r"]))[[0, 2]] / 2
    zigzag_begins = next(f for f in frames if f.motion_index == 1)   # (far: one step)
    stops = [feet(frames[k - 1]) for k in lifts] + [feet(zigzag_begins)]
    lengths = [np.linalg.norm(b - a) * PX_PER_M for a, b in zip(stops, stops[1:])]
    assert max(lengths) <= BOUND_LEGS["right"] * LEG + 4.0, lengths


@pytest.mark.app    # starts the app's loop: with the long checks
def test_the_app_bounds_as_simulate_does_each_bound_ready_in_time():
    from test_simulate_chain import _perform_in_the_app, holds, travels
    motions = step_pair(900, -1)
    _, timings = perform(motions, CHARACTER, flat_scene(), 60.0, recover=True)
    runs, _, _ = _perform_in_the_app(motions, CHARACTER, flat_scene())
    assert len(travels) == 6                          # the bounds, as simulate's
    assert holds == []                                # each prepared while one played
    assert [r.t_begin for r in runs if r.motion in motions] == [t.t_begin for t in timings]
