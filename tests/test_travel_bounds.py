"""The way to a far stroke's start is a run of real bounds (fifth review, F8), and brief
(sixth review, F4).

It was one jump of any length: 900 px in one flight, the flight's two keys spread over up
to a second, so the body's shape changed 1.2-1.7 px a frame (bench/travel_check.py
shape/f; 0.10-0.13 px per px it flew) where a drawn jump's changes 5.9-6.4 (tuning
018_jump_right_0, 021_jump_left_0): a cut-out thrown across the screen; and stretched so
long, its wind-up was over before the push (the pelvis only rose in the 0.2 s before
lift-off). Then it was bounds within a standing jump's reach, 0.4-0.55 s each, a held
landing after each: 900 px took 2.2-2.6 s in 5-6 bounds, 1200 px 3.0-3.5 s, and the
governor slowed the backward ones by up to 1.28 (a joint 40.5 px in a frame): in the
bundled `moves` 4.85 s of backward bunny hops nobody drew. The travel is not a move of its
own (owners' decision): now the fewest bounds within app.travel_bound_legs, each as quick
as the joint-speed limit lets its flight be, a rebound from each landing; each winds up
right before it pushes and moves itself in the air; the feet land on the stroke's start;
nothing moves more than 40 px a 60 fps frame and the governor never has to slow a bound.

Each flight's shape change is checked per frame (shape/f), no longer per px flown
(shape/px >= 0.3, a drawn jump's): the bounds now fly two to three times as fast as a
drawn jump, and with the CoM at 60 % of the joint-speed limit in flight the limbs cannot
also change the shape 0.3 px per px flown (6-7 px a frame) without going past the limit.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from bench.travel_check import flights, measure, performed, slowed_over, step_pair, travels
from doodles.motion.simulate import perform
from doodles.motion.timeline import bound_reach_px
from doodles.world.scene import flat_scene
from tests.synth_helpers import CHARACTER

LEG = CHARACTER.skeleton.leg_length("l")
REACH = bound_reach_px(CHARACTER)     # 672 px: config.yaml app.travel_bound_legs (6 legs)
MOVING_SHAPE = 2.0          # shape/f: twice the thrown cut-out's (1.2-1.7 px a frame at
                            # 900-1200 px); the bounds' own: 2.6-3.4
# The travel's time, settling over the feet included (owners' decision, sixth review F4:
# about a second up to the scene's width): within a second up to 600 px (it takes 0.48 and
# 0.77 s), 1.2 s for 900 (1.10); 1200 px cannot be flown in a second within the
# joint-speed limit with the limbs moving (the flights alone, at 60 % of it, take 0.9 s),
# so within 1.5 s (1.37). On main before this: 0.88-0.92, 1.50-1.73, 2.23-2.62 and
# 3.00-3.52 s.
TRAVEL_S = {300: 1.0, 600: 1.0, 900: 1.2, 1200: 1.5}


# Three tests read different measures of the same step pairs, and two the same levels'
# (issue 11: the default run under 90 s): each performed once for this file. Only the
# tests read them (measure, travels and flights change nothing).
@cache
def _pair(distance: int, way: int):
    """step_pair(distance, way) and bench/travel_check's performance of it."""
    motions = step_pair(distance, way)
    return motions, *performed(motions, CHARACTER, flat_scene(), 60.0)


@cache
def _on_level(level: str, x0: float, x2: float):
    scene, motions = _two_steps_on(level, x0, x2)
    return motions, *performed(motions, CHARACTER, scene, 60.0)


@pytest.mark.parametrize("way", [1, -1], ids=["right", "left"])
@pytest.mark.parametrize("distance", [300, 600, 900, 1200])
def test_a_far_stroke_is_reached_by_a_few_quick_bounds_a_body_can_make(distance, way):
    motions, frames, factors = _pair(distance, way)
    (a, b), = travels(frames)
    assert frames[b].motion_index == 1                 # then the far stroke's move
    got = measure(frames, a, b, 60.0, motions[1].start[0], slowed_over(factors, a, b))
    assert got["s"] <= TRAVEL_S[distance], got         # brief: not a move of its own
    assert got["bounds"] == int(np.ceil(distance / REACH)), got       # the fewest that reach
    assert got["longest"] <= REACH + 2.0, got                         # each within reach
    assert got["slowed"] == 1.0, got                   # planned within the joint-speed
    assert got["step"] <= 40.0, got                    # limit, seams and all (never slowed)
    assert got["shape_f"] >= MOVING_SHAPE, got         # every flight moves itself
    assert got["drop"] >= 10.0, got                    # a crouch right before each push
    assert got["still"] <= 2, got                      # never frozen
    assert got["off"] <= 2.0, got                      # lands on the stroke's start


# Seventh outside review, F4: the bounds read as towed backwards on a wire. Between two
# bounds the x speed went 20 -> 0 px a frame and stayed 0 for 2 frames (a landing to a
# stop, then a take-off: keep 0.00-0.02 on main, bench/travel_check.py); each flew
# 450-600 px with the CoM 33-43 px over standing (rise 0.055-0.092); the last landing lost
# 80 % of its x speed in 3-4 frames (a drawn jump's: 6-8).
BOUNCE_KEEP = 0.5           # the least x speed between bounds over the slower flight's: a
                            # bounce keeps most of it (0.71-0.87 now; main 0.00-0.02)
RISE = 0.11                 # CoM rise over standing per px flown (now 0.116-0.16 at
                            # 600-1200 px; main 0.055-0.092; drawn jumps 0.21-1.56)
RUN_OUT_FRAMES = 5          # the last landing loses 80 % of its x speed over at least
                            # this many frames (now 5-7; main 3-4)


@pytest.mark.parametrize("way", [1, -1], ids=["right", "left"])
@pytest.mark.parametrize("distance", [900, 1200])
def test_bounds_bounce_through_their_contact(distance, way):
    motions, frames, factors = _pair(distance, way)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, motions[1].start[0], slowed_over(factors, a, b))
    assert got["bounds"] == 2, got
    assert got["keep"] >= BOUNCE_KEEP, got             # no dead stop between the bounds
    assert got["slowed"] == 1.0 and got["step"] <= 40.0, got    # within the joint-speed limit


@pytest.mark.parametrize("way", [1, -1], ids=["right", "left"])
@pytest.mark.parametrize("distance", [600, 900, 1200])
def test_bounds_rise_and_the_last_landing_runs_out(distance, way):
    motions, frames, factors = _pair(distance, way)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, motions[1].start[0], slowed_over(factors, a, b))
    assert got["rise"] >= RISE, got                    # a bound, not a glide on a wire
    assert got["stop"] >= RUN_OUT_FRAMES, got          # no dead stop at the end either
    assert got["slowed"] == 1.0, got                   # (the governor never slows it)


@pytest.mark.parametrize("level", ["park", "steps"])
@pytest.mark.parametrize("x0, x2", [(100, 1000), (1100, 150)], ids=["right", "left"])
def test_bounds_bounce_over_a_level_s_bumps(level, x0, x2):
    """levels/park.yaml and steps.yaml: bounds onto the box, the platform, the stairs and
    off them bounce as on flat ground (main: keep 0.00)."""
    _, frames, factors = _on_level(level, x0, x2)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, x2, slowed_over(factors, a, b))
    assert got["bounds"] >= 2 and got["keep"] >= BOUNCE_KEEP, got


@pytest.mark.parametrize("x0, x2", [(100, 1000), (1100, 150)], ids=["right", "left"])
def test_bounds_clear_a_pit_on_the_way(x0, x2):
    """levels/gap.yaml (a pit 90 px deep at x 560-740): split equally, a bound landed in
    the pit and climbed out (5.9 s, a joint 57 px in a frame); a body bounds to the edge
    and over, a backward one stretched past its reach if the pit is wider."""
    scene, motions = _two_steps_on("gap", x0, x2)
    frames, _ = perform(motions, CHARACTER, scene, 60.0, recover=True)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, x2)
    assert got["longest"] <= REACH + 2.0, got                         # within a bound's reach
    landings = [(frames[e]) for _, e in flights(frames, a, b)]
    assert all(not 560 - 10 < (f.joints["ankle_l"][0] + f.joints["ankle_r"][0]) / 2 < 740 + 10
               for f in landings), got                                # never into the pit
    assert got["step"] <= 40.0 and got["s"] <= 3.5 and got["off"] <= 2.0, got


@pytest.mark.parametrize("level", ["park", "steps"])
@pytest.mark.parametrize("x0, x2", [(100, 1000), (1100, 150)], ids=["right", "left"])
def test_bounds_go_onto_a_bump_not_past_its_corner(level, x0, x2):
    """levels/park.yaml's box (50 px high, x 760-930) and levels/steps.yaml's platform (55
    px over the top stair): a bound's arc cleared them by 10 px or not at all, its feet
    were pushed up over the corner 60-95 px a frame and the governor slowed it x5-x9 (4.6-8
    s). Now a bound flies only over ground no higher than its ends (it lands on the box,
    the platform), its feet's arc clear of it (timeline.clearing_apex)."""
    _, frames, factors = _on_level(level, x0, x2)
    (a, b), = travels(frames)
    got = measure(frames, a, b, 60.0, x2, slowed_over(factors, a, b))
    assert got["s"] <= 2.1, got                        # 1.2-2.0 s (main: 2.2-2.5 s)
    assert got["slowed"] <= 1.1, got                   # (main: x1.16-1.25)
    assert got["step"] <= 40.0 and got["off"] <= 2.0 and got["still"] <= 2, got


def test_every_bound_takes_off_and_lands_with_both_feet():
    motions = step_pair(1200, -1)
    frames, _ = perform(motions, CHARACTER, flat_scene(), 60.0, recover=True)
    (a, b), = travels(frames)
    ups = flights(frames, a, b)
    assert len(ups) == int(np.ceil(1200 / REACH))     # 2
    for s, e in ups:                  # on the ground between bounds: a landing, not a glide
        assert frames[s - 1].planted == ("l", "r") and frames[e].planted == ("l", "r")


def test_in_3d_a_far_stroke_is_reached_by_forward_bounds():
    """3D (Ground3D.travel): the same bounds, always forwards (it turns to face the way):
    the 595 px to the zig-zag's start behind it were one jump of 0.73 s, then 3 bounds."""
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
    assert len(lifts) == int(np.ceil(595 / REACH))    # 1 bound

    def feet(f):
        return (np.asarray(f.joints["ankle_l"]) + np.asarray(f.joints["ankle_r"]))[[0, 2]] / 2
    zigzag_begins = next(f for f in frames if f.motion_index == 1)   # (far: one step)
    stops = [feet(frames[k - 1]) for k in lifts] + [feet(zigzag_begins)]
    lengths = [np.linalg.norm(b - a) * PX_PER_M for a, b in zip(stops, stops[1:])]
    assert max(lengths) <= REACH + 4.0, lengths


@pytest.mark.slow    # the bundled session analysed and performed: with the long checks
def test_the_travels_of_the_bundled_moves_session_are_brief():
    """doodles/data/sessions/moves.yaml: its three travels took 2.78, 0.42 and 2.10 s (5.3 s
    of a 21.3 s session, 974 px in 6 backward bunny hops the longest continuous move of
    it); then 1.17, 0.48 and 0.92 s (travel22), now 1.22, 0.43 and 0.97 s (travel24:
    higher bounds that bounce), none slowed, each landing on its stroke's start."""
    from bench.travel_check import ROOT
    from doodles.io.session import load_session
    from doodles.pipeline import analyze
    from doodles.services.scene import scene_for
    session = load_session(ROOT / "doodles" / "data" / "sessions" / "moves.yaml")
    scene = scene_for(session.level, session.character)
    motions = list(analyze(session.strokes, scene).motions)
    frames, factors = performed(motions, CHARACTER, scene, 60.0)
    got = []
    for a, b in travels(frames):
        start = motions[frames[b].motion_index].start[0]
        got.append(measure(frames, a, b, 60.0, start, slowed_over(factors, a, b)))
    assert [round(g["px"], -1) for g in got] == [970, 130, 690], got    # the same ways
    assert sum(g["s"] for g in got) <= 2.8, got       # was 5.3 s
    assert max(g["s"] for g in got) <= 1.25, got      # the 974 px one was 2.78 s
    assert all(g["slowed"] == 1.0 and g["step"] <= 40.0 and g["off"] <= 2.0 for g in got), got


@pytest.mark.app    # starts the app's loop: with the long checks
def test_the_app_bounds_as_simulate_does_each_bound_ready_in_time():
    from test_simulate_chain import _perform_in_the_app, holds, travels
    motions = step_pair(900, -1)
    _, timings = perform(motions, CHARACTER, flat_scene(), 60.0, recover=True)
    runs, _, _ = _perform_in_the_app(motions, CHARACTER, flat_scene())
    assert len(travels) == int(np.ceil(900 / REACH)) + 1   # the bounds (2) and the
                                                             # settle, as simulate's
    assert holds == []                                # each prepared while one played
    assert [r.t_begin for r in runs if r.motion in motions] == [t.t_begin for t in timings]


def _two_steps_on(level: str, x0: float, x2: float):
    """A level's scene and two 70 px steps, one a stroke, the second starting at x2 (far
    off: the way there is a travel)."""
    from doodles.motion.types import Motion
    from doodles.services.scene import scene_for
    scene = scene_for(level, "default")
    g = scene.ground_at
    way = 1 if x2 > x0 else -1
    x1, x3 = x0 + 70 * way, x2 + 70 * way
    side = "right" if way > 0 else "left"
    return scene, [Motion("walk", 0, 0.0, 0.5, (x0, g(x0)), (x1, g(x1)),
                          ((x0 + x1) / 2, g(x0) - 30), side, stroke=0),
                   Motion("walk", 0, 1.0, 1.5, (x2, g(x2)), (x3, g(x3)),
                          ((x2 + x3) / 2, g(x2) - 30), side, stroke=1)]


@pytest.mark.parametrize("distance", [300.0, 450.0, 783.0])
def test_a_bound_rises_the_same_share_of_the_leg_for_any_body(distance):
    """The eighth outside review's N4: stilts (a 180 px leg) crossed 930 px in one bound of
    783 px rising 0.10 of its length, sitting in the air, where the default's bounds rise
    0.21-0.28: the bound's height was capped in px (30-100), its reach in legs. A body k
    times as tall bounding k times as far rises k times as high."""
    from doodles.motion.timeline import travel_jump
    ground = 620.0
    small = travel_jump(100.0, ground, 100.0 + distance / 1.6, ground, 0.0, 0, leg_px=LEG)
    tall = travel_jump(100.0, ground, 100.0 + distance, ground, 0.0, 0, leg_px=1.6 * LEG)
    assert ground - tall.apex[1] == pytest.approx(1.6 * (ground - small.apex[1]), rel=1e-9)
