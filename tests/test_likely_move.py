"""Issue 14, item 4 (thesis 4.2.6): while the certain reading waits, the character is
handed the likely move, and switches when the certain reading turns out otherwise.

The likely reading is the stroke read as if the pen lifted (pipeline.StrokeReader,
RulesAnalyzer.likely); a motion of it is handed over once its doodle has been back on the
ground for LIKELY_AFTER_S. A likely move the certain reading confirms keeps its handover
time; one it overturns is withdrawn (Handed.withdrawn) and the timeline either drops it
(not started) or cuts it and eases into the right move from the body the wrong one
started from (Timeline.withdraw), so the character ends where the batch reading ends."""

from __future__ import annotations

import numpy as np
import pytest
from shapes import arc_path, mirror, polyline_path, stroke

from bench.latency import FPS, live_frames
from doodles.app.live import Drawing
from doodles.app.performer import Performer
from doodles.config import default_config
from doodles.io.character import read_character
from doodles.motion.synth.governor import LIMIT_STEP_PX
from doodles.motion.timeline import Flat, Timeline
from doodles.pipeline import LIKELY_AFTER_S, Handed, analyze, commit_times
from doodles.world.scene import flat_scene

SCENE = flat_scene()
CONFIG = default_config()


def walk():
    return stroke(arc_path(200, 90, 40), arc_path(290, 90, 40), arc_path(380, 90, 40),
                  arc_path(470, 90, 40))


def moonwalk():
    """Arc, a line drawn back, arc (a moonwalk), then a step: the first arc is a step
    until the line and the second arc are drawn."""
    return stroke(arc_path(200, 90, 30), polyline_path([(290, 620), (250, 620)]),
                  arc_path(250, 90, 30), arc_path(340, 90, 30))


def read(points, likely=LIKELY_AFTER_S):
    """(motion, handed at) of the live reading, its switches and which came at one;
    the motions checked against the batch reading."""
    switches, switched = [], []
    timed = commit_times([points], SCENE, CONFIG, switches=switches, switched=switched,
                         likely_after_s=likely)
    assert [m for m, _ in timed] == list(analyze([points], SCENE, CONFIG).motions)
    return timed, switches, switched


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_each_step_of_a_walk_is_handed_over_within_a_quarter_second(flip):
    """Certain only once the next arc has its fall (0.4-0.55 s after each step here);
    the likely step goes LIKELY_AFTER_S after the arc is back on the ground."""
    points = mirror(walk()) if flip else walk()
    timed, switches, switched = read(points)
    assert [m.kind for m, _ in timed] == ["walk"] * 4
    assert not switches and not any(switched)
    pen_up = points[-1][2]
    for motion, at in timed:
        assert at - motion.end_time <= 0.25
    assert all(at < pen_up for _, at in timed[:3])
    certain, _, _ = read(points, likely=None)
    assert all(at_c - m.end_time > 0.4 for m, at_c in certain[:3])   # what it saves


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_step_that_turns_out_a_moonwalk_is_switched(flip):
    points = mirror(moonwalk()) if flip else moonwalk()
    timed, switches, switched = read(points)
    assert [m.kind for m, _ in timed] == ["moonwalk", "walk"]
    assert len(switches) == 1
    wrong, right = switches[0].wrong, switches[0].right
    assert [m.kind for m in wrong] == ["walk", "shuffle"] and right == timed[0][0]
    assert switches[0].handed_at < switches[0].at == timed[0][1]
    assert switched == [True, False]
    # the step was handed over well before the moonwalk was drawn to its end
    assert switches[0].handed_at < timed[0][0].end_time


def play_both(points):
    """The stroke drawn live into the app's Drawing and Performer at 60 fps, and the
    batch reading's playback of the same motions (the live motions must equal it):
    (live performer, live frames, motions, batch frames)."""
    character = read_character("default")
    drawing, performer = Drawing(SCENE, CONFIG), Performer(character, SCENE, CONFIG.app)
    performer.rest_at(points[0][0], fresh=True)
    frames = live_frames(points, drawing, performer)
    motions = list(drawing.strokes[-1].motions)
    assert motions == list(analyze([points], SCENE, CONFIG).motions)
    batch = Performer(character, SCENE, CONFIG.app)
    batch.rest_at(points[0][0], fresh=True)
    batch.add(motions)
    played = []
    while batch.busy:
        batch.update(1.0 / FPS)
        played.append(batch.joints.copy())
    return performer, frames, motions, np.asarray(played)


def play(points):
    """play_both's (live performer, live frames, batch end joints)."""
    performer, frames, _, played = play_both(points)
    return performer, frames, played[-1]


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_the_character_cuts_the_wrong_step_and_ends_where_the_batch_reading_does(flip):
    points = mirror(moonwalk()) if flip else moonwalk()
    performer, frames, batch_end = play(points)
    assert performer.switches == {"replaced": 0, "cut": 1}   # the step had been played
    step = np.sqrt(((frames[1:] - frames[:-1]) ** 2).sum(axis=2)).max(axis=1)
    assert step.max() <= LIMIT_STEP_PX                     # seams and the switch included
    assert np.abs(frames[-1] - batch_end).max() < 1e-6
    # it started moving before the pen lifted
    pen_up_frame = int((points[-1][2] - points[0][2]) * FPS)
    start = frames[0]
    moved = np.flatnonzero(np.abs(frames - start).max(axis=(1, 2)) > 1.0)
    assert moved.size and moved[0] < pen_up_frame


def test_a_walk_played_live_starts_before_pen_up_and_ends_as_batch():
    points = walk()
    performer, frames, batch_end = play(points)
    assert performer.switches == {"replaced": 0, "cut": 0}
    assert np.abs(frames[-1] - batch_end).max() < 1e-6
    moved = np.flatnonzero(np.abs(frames - frames[0]).max(axis=(1, 2)) > 1.0)
    assert moved[0] < int((points[-1][2] - points[0][2]) * FPS) / 2


def test_a_likely_move_not_started_is_simply_replaced():
    timed, _, _ = read(walk())
    first, second = timed[0][0], timed[1][0]
    character = read_character("default")
    timeline = Timeline(character, lambda x: -SCENE.ground_at(x), Flat(1e9), 200.0)
    timeline.add([first, second])
    assert timeline.withdraw(1) == "replaced"
    assert [c.motion for c in timeline.queue] == [first]
    assert timeline.pending is None and timeline.switches == {"replaced": 1, "cut": 0}


def test_a_switch_rewinds_to_the_body_the_wrong_move_started_from():
    """Cut half-way through the step the moonwalk's first arc was taken for, the
    moonwalk plays from the body the step started from, as far through its doodle as the
    step had got, eased into from the frame shown at the cut within the limit."""
    _, switches, _ = read(moonwalk())
    wrong, right = switches[0].wrong[0], switches[0].right
    assert (wrong.kind, right.kind, wrong.start_time) == ("walk", "moonwalk", right.start_time)
    character = read_character("default")
    ground = lambda x: -SCENE.ground_at(x)          # noqa: E731
    timeline = Timeline(character, ground, Flat(1e9), right.start[0], fresh=False)
    start = timeline.body
    timeline.add([wrong])
    timeline.start(None)
    begun = timeline.current.run.t_begin
    timeline.play(begun + 0.5 * wrong.duration_s * timeline.current.run.stretch)
    cut = timeline.shown().pose
    assert timeline.withdraw(1) == "cut"
    held = timeline.shown().pose.joints                # held until the right one is ready
    assert np.array_equal(held, cut.joints)
    timeline.add([right])
    timeline.start(None)
    act = timeline.current
    assert act.cue.motion == right and act.start is start and act.blend is not None
    into = timeline.t - act.run.t_begin
    assert into == pytest.approx(0.5 * wrong.duration_s * act.run.stretch, abs=1e-6)
    joints = [cut.joints]
    for _ in range(int(act.blend.seconds * FPS) + 3):
        timeline.play(timeline.t + 1.0 / FPS)
        joints.append(timeline.shown().pose.joints)
    moves = [float(np.sqrt(((b - a) ** 2).sum(axis=1)).max()) for a, b in zip(joints, joints[1:])]
    assert max(moves) <= LIMIT_STEP_PX
    # after the blend, the moonwalk alone
    assert timeline.current is act
    pose, _ = act.run.pose_at(timeline.t)
    assert np.abs(timeline.shown().pose.joints - pose.joints).max() < 1e-9


def test_handed_lists_say_what_they_take_back():
    assert Handed().withdrawn == 0 and Handed([1], 2) == [1] and Handed([1], 2).withdrawn == 2


def test_a_started_likely_move_the_stroke_does_not_have_eases_back_to_standing():
    """At pen-up the whole stroke may have no move where a likely one was (withdrawn with
    nothing after it): the character eases from the cut frame into a settle where it
    stood before it, and stands there."""
    timed, _, _ = read(walk())
    wrong = timed[0][0]
    character = read_character("default")
    ground = lambda x: -SCENE.ground_at(x)          # noqa: E731
    timeline = Timeline(character, ground, Flat(1e9), wrong.start[0], fresh=False)
    before = timeline.body.feet_x
    timeline.add([wrong])
    timeline.start(None)
    timeline.play(timeline.current.run.t_begin + 0.6 * wrong.duration_s)
    assert abs(timeline.shown().pose.joints[:, 0].mean() - before) > 5.0   # it stepped
    assert timeline.withdraw(1) == "cut" and not timeline.queue
    assert timeline.start(None) == ""                 # a settle, no move
    act = timeline.current
    assert act.recovery and act.blend is not None
    joints = [act.blend.pose.joints]
    while timeline.busy:
        timeline.play(timeline.t + 1.0 / FPS)
        joints.append(timeline.shown().pose.joints)
    moves = [float(np.sqrt(((b - a) ** 2).sum(axis=1)).max()) for a, b in zip(joints, joints[1:])]
    assert max(moves) <= LIMIT_STEP_PX
    assert timeline.body.feet_x == pytest.approx(before, abs=1e-6)
