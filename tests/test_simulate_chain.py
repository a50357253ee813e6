"""A chain of strokes played by `simulate` and by the app's Performer: the same rule for
where the character starts (a new stroke far away: it jumps to the stroke's start first)
and the same timing (each run's own end, slowed motions included)."""

from __future__ import annotations

import numpy as np
import pytest

from doodles.app.performer import Performer
from doodles.character.model import character_from_dict
from doodles.config import default_config
from doodles.io.character import default_character, load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform, teleport_px
from doodles.motion.synth.recover import rest_controllers
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from tests.synth_helpers import ankles_mean_x, chain, max_step, planted_drift

FLIPS = "doodles/data/sessions/flips.yaml"     # stroke 2 starts 200 px from where stroke 1 ends


def _session(path: str):
    session = load_session(path)
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character), "default")
    return analyze(session.strokes, scene).motions, character, scene


def test_a_new_stroke_far_from_the_character_starts_where_it_is_drawn():
    motions, character, scene = _session(FLIPS)
    frames, timings = perform(motions, character, scene)
    assert [m.stroke for m in motions] == [0, 0, 1, 1, 2]
    assert [t.travelled for t in timings] == [False, False, True, False, False]
    assert not any(t.teleported for t in timings)
    walk = [f for f in frames if f.motion_index == 2]
    assert motions[2].kind == "walk" and motions[2].start[0] - motions[1].end[0] > 150
    assert ankles_mean_x(walk[0]) == pytest.approx(motions[2].start[0], abs=6)
    assert planted_drift(walk, ("walk",)) < 1.0                  # no skating to get there
    # it got there by a jump (no motion of the doodle's: like the recovery), not a pop
    between = [f for f in frames if timings[1].t_end < f.t < timings[2].t_begin]
    assert all(f.motion is None for f in between)
    assert max(ankles_mean_x(f) for f in between) - min(ankles_mean_x(f) for f in between) \
        == pytest.approx(motions[2].start[0] - motions[1].end[0], abs=8)
    assert max_step(frames) <= 40.0                             # seams and all
    assert not any(f.at_rest for f in between)         # a jump, not standing (Frame.at_rest)
    # stroke 3 starts 70 px from where stroke 2 ends: near enough to go on from there
    assert abs(motions[4].start[0] - motions[3].end[0]) < teleport_px(scene)
    assert timings[4].t_begin == timings[3].t_end


def test_frames_say_which_are_at_rest_and_which_jump_to_a_far_stroke():
    """With recoveries (as in the app) the end of stroke 1 settles, then the character
    jumps to stroke 2's start: the benches tell the two apart by Frame.at_rest (they read
    the states' names before), and no frame of a move is at rest."""
    motions, character, scene = _session(FLIPS)
    frames, timings = perform(motions, character, scene, recover=True)
    assert timings[2].travelled
    between = [f for f in frames if timings[1].t_end < f.t < timings[2].t_begin]
    settle = [f for f in between if f.at_rest]
    jump = [f for f in between if not f.at_rest]
    assert settle and jump and settle[-1].t < jump[0].t      # first settles, then jumps
    assert max(ankles_mean_x(f) for f in settle) - min(ankles_mean_x(f) for f in settle) < 20
    assert ankles_mean_x(jump[-1]) - ankles_mean_x(jump[0]) > 150   # ... there
    after = [f for f in frames if f.t > timings[-1].t_end]
    assert after and all(f.at_rest for f in after)
    assert not any(f.at_rest for f in frames if f.motion is not None)


def test_motions_of_one_stroke_never_teleport():
    far = chain(("walk", 200, 290, 30, 0.6), ("walk", 600, 690, 30, 0.6))   # one stroke
    _, timings = perform(far, default_character(), scene_for())
    assert [t.teleported for t in timings] == [False, False]
    assert [t.travelled for t in timings] == [False, False]


travels: list = []        # the runs of the last _perform_in_the_app that were jumps afar
holds: list = []          # ... and the clock's times where it waited while a run played


def _perform_in_the_app(motions, character, scene, dt: float = 1 / 60):
    """Queue the motions as a replay does and play them: each run as it starts, and
    whether it was planned and timed before its turn came."""
    performer = Performer(character, scene, default_config().app)
    performer.rest_at(motions[0].start[0], fresh=True)
    performer.add(list(motions))
    runs, ready, first_x = [], [], {}
    travels.clear()
    holds.clear()
    while performer.busy:
        pending = performer.timeline.next
        was_ready = pending is not None and pending.run.prepared
        playing, clock = performer.timeline.current is not None, performer.timeline.t
        performer.update(dt)
        if playing and performer.timeline.t < clock + 0.5 * dt:  # what follows not ready:
            holds.append(clock)                                   # the clock waited
        if performer.run is not None and (not runs or performer.run is not runs[-1]):
            runs.append(performer.run)
            if performer.timeline.current.travel:
                travels.append(performer.run)
            ready.append(pending is not None and performer.run is pending.run and was_ready)
            joints = performer.joint_map()
            first_x[len(runs) - 1] = (joints["ankle_l"][0] + joints["ankle_r"][0]) / 2
    return runs, ready, first_x


@pytest.mark.app    # starts the app's loop: with the long checks
def test_the_app_plays_the_same_timeline_as_simulate():
    """The moves and, after each stroke's last, the recovery to standing (issue 16)."""
    motions, character, scene = _session(FLIPS)
    _, timings = perform(motions, character, scene, recover=True)
    runs, ready, first_x = _perform_in_the_app(motions, character, scene)
    rests = [r for r in runs if r.motion.kind in rest_controllers()]
    jumps = list(travels)
    ready = [ok for r, ok in zip(runs, ready, strict=True) if r not in rests + jumps]
    first_x = [first_x[k] for k, r in enumerate(runs) if r not in rests + jumps]
    runs = [r for r in runs if r not in rests + jumps]
    assert [r.motion for r in runs] == list(motions)
    assert [r.motion.stroke for r in rests] == [0, 1, 2]
    # to the far stroke, as simulate: its bounds and the settle after the last
    # (doodles/controllers/travel/: bound, rebound, arrive; travel22)
    assert [r.motion.stroke for r in jumps] == [1] * len(jumps)
    assert [r.motion.kind for r in jumps][0] == "bound"
    assert [r.motion.kind for r in jumps][-1] == "arrive"
    assert [r.stretch for r in runs] == [t.stretch for t in timings]
    assert [r.t_begin for r in runs] == [t.t_begin for t in timings]
    assert [r.t_end for r in runs] == [t.t_end for t in timings]
    assert ready[1:] == [True] * (len(runs) - 1)   # each next one prepared while one played
    assert holds == []                   # ... in time: the clock never waited for one
    assert first_x[2] == pytest.approx(motions[2].start[0], abs=8)     # there, as simulate


def test_the_app_slows_a_fast_motion_as_simulate_does():
    moves = chain(("walk", 200, 290, 30, 0.6), ("front-flip", 290, 520, 200, 0.3, 1),
                  ("hop", 520, 600, 90, 0.4))
    character, scene = default_character(), scene_for()
    frames, timings = perform(moves, character, scene, recover=True)
    runs, _, _ = _perform_in_the_app(moves, character, scene)
    rest = runs.pop()                                # one stroke: one recovery, at its end
    assert rest.motion.kind in rest_controllers() and rest.t_begin == runs[-1].t_end
    assert [r.stretch for r in runs] == [t.stretch for t in timings]
    assert runs[1].stretch > 1.5 and runs[2].t_begin == runs[1].t_end
    assert [r.t_end for r in runs] == [t.t_end for t in timings]
    last = frames[-1]                               # the same pose at the same time
    pose = rest.pose_at(last.t)[0].joints * [1.0, -1.0]
    assert np.abs(pose - np.array(list(last.joints.values()))).max() < 1e-9
