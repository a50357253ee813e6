"""The speed governor (doodles/motion/synth/governor.py, runner.py): a motion keeps the time
its doodle took to draw unless a body cannot do it that fast; then only that motion is
slowed down, by just enough for no joint to move more than 40 px a frame at 60 fps, and
the motions after it start later, back to back. Only time is scaled."""

from __future__ import annotations

import math

import numpy as np
import pytest

from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform, rest_body
from doodles.motion.synth.governor import (
    LIMIT_STEP_PX,
    MAX_STRETCH,
    TARGET_STEP_PX,
    Moves,
    first_guess,
    settled,
    stretch_cap,
    trial_times,
)
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.motion.synth.runner import Run
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from tests.synth_helpers import (
    CHARACTER,
    SCENE,
    ankles_mean_x,
    chain,
    joints_array,
    last_frame_of,
    max_step,
    performed,
    use_thesis_apex,
)

CORPUS = "tests/corpus/tuning/"
FAST_FLIP = CORPUS + "038_up-loop-3_right_2.json"     # a triple back flip drawn too fast
# its first hop, too fast as drawn (stress 181's, 0.30 s, was 44.2 px a frame until the
# flight over a drawn top left and came down at planning.OVER_RATE of its speed along the
# ground: 41.2 px now, still slowed x1.64 as before, by its top speed; tuning 182's was
# too fast until the flights' take-off and landing speeds were planned under the joint
# limit, and is again: 43.3 px, slowed x1.24, the same on main at 092c21d)
FAST_HOP = "tests/corpus/tuning/182_hops_right_2.json"
# (076_hop_left_1, 0.6 s, was too fast only by the lurch right before its take-off, gone)
NORMAL = CORPUS + "199_fig6.18-step-leap-flip-shuffle-hop_right_1.json"   # five moves


def _corpus(path: str):
    session = load_session(path)
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character), "default")
    return analyze(session.strokes, scene).motions, character, scene


def _steps(frames, index: int) -> np.ndarray:
    """Every joint's move into each of a motion's frames (from the frame before it)."""
    pts = joints_array(frames)
    rows = [k for k, f in enumerate(frames) if f.motion_index == index]
    span = pts[max(rows[0] - 1, 0):rows[-1] + 1]
    return np.hypot(*(span[1:] - span[:-1]).transpose(2, 0, 1))


def _turn(frames) -> float:
    """How far the body turned (radians): the pelvis-to-neck line, first to last frame."""
    angles = np.unwrap([math.atan2(f.joints["neck"][0] - f.joints["pelvis"][0],
                                   f.joints["pelvis"][1] - f.joints["neck"][1]) for f in frames])
    return float(angles[-1] - angles[0])


def _start(motion, character, scene):
    """The controller, the ground and the standing body a simulation starts a motion with."""
    def ground(x: float) -> float:
        return -scene.ground_at(x)
    stand = default_controllers()["walk"].keyframes["stand"]
    return (controller_for(motion.kind, default_controllers()), ground,
            rest_body(character, ground, motion.start[0], stand))


def _played_s(frames, index: int) -> float:
    rows = [k for k, f in enumerate(frames) if f.motion_index == index]
    return (rows[-1] + 1 - rows[0]) / 60.0


@pytest.mark.parametrize("path", [FAST_FLIP, FAST_HOP])
def test_a_fast_doodle_is_slowed_just_enough_for_the_speed_limit(path):
    motions, character, scene = _corpus(path)
    literal, _ = performed(motions, character, scene, governed=False)   # (both tests'
    frames, timings = performed(motions, character, scene)              # same two)
    assert _steps(literal, 0).max() > LIMIT_STEP_PX + 3          # as drawn: too fast
    assert _steps(frames, 0).max() <= LIMIT_STEP_PX              # slowed: within the limit
    timing = timings[0]
    assert 1.2 < timing.stretch < 2.0
    assert timing.literal.need > 1.0 and timing.played.need == pytest.approx(1.0, abs=1e-9)
    assert _played_s(frames, 0) == pytest.approx(motions[0].duration_s * timing.stretch,
                                                 abs=1 / 60 + 1e-9)
    assert timing.t_end - timing.t_begin == pytest.approx(timing.drawn_s * timing.stretch)


@pytest.mark.parametrize("kind,loops", [("back-flip", 1), ("back-flip", 2), ("front-flip", 1)])
@pytest.mark.parametrize("way", [1, -1])
def test_a_flip_flicked_in_a_tenth_of_a_second_keeps_the_speed_limit(kind, loops, way):
    """The third outside review of issue 16: a flip drawn in 0.10-0.12 s hit the 8x cap
    (0.80 s) and a hand moved 51-58 px in a frame as the tuck opened. It now plays as long
    as its body needs (stretch_cap: up to MAX_SLOWED_S), the double flip longer than the
    single, and no joint moves more than 40 px a frame."""
    for drawn in (0.10, 0.12):
        x0 = 400.0 if way > 0 else 700.0
        frames, timings = perform(chain((kind, x0, x0 + way * 120, 160, drawn, loops)),
                                  CHARACTER, SCENE)
        assert max_step(frames) <= LIMIT_STEP_PX, (drawn, max_step(frames))
        assert timings[0].played.need <= 1.0 + 1e-9


def test_a_double_flip_flicked_fast_plays_longer_than_a_single():
    """Both hit the old 8x cap and played in the same 0.80 s (drawn in 0.10 s). Drawn in
    0.08 s (FASTEST_DRAWN_S): since the back flip opens out of its tuck within the limit
    (back-flip.yaml backflip_uncurl, sixth outside review F8) a single one flicked in 0.10 s
    needs x6.9, under the old cap, so the flick is a little faster here to stay past it."""
    played = [perform(chain(("back-flip", 400, 520, 160, 0.08, n)), CHARACTER, SCENE)[1][0]
              for n in (1, 2)]
    assert all(t.stretch > MAX_STRETCH for t in played)
    assert played[1].t_end - played[1].t_begin > played[0].t_end - played[0].t_begin + 0.1


def test_a_slowed_motion_is_the_same_motion_played_slower():
    """Only time is scaled: the stretched pose at t_begin + k tau is the drawn pose at tau,
    bit for bit, so it lands, peaks and spins exactly as drawn. (A flip whose spin cannot
    fit its drawn time keeps its whole tuck, planning.spin_outruns_drawing, played or not.)"""
    motions, character, scene = _corpus(FAST_FLIP)
    spec, ground, body = _start(motions[0], character, scene)
    slowed = Run(motions[0], spec, character, ground, 0.0, body)
    drawn = Run(motions[0], spec, character, ground, 0.0, body, governed=False)
    assert drawn.whole_spin == slowed.whole_spin
    k = slowed.stretch
    assert k > 1.2 and drawn.stretch == 1.0 and drawn.t_end == pytest.approx(slowed.t_end / k)
    for tau in np.linspace(0.0, drawn.t_end, 23):
        a, b = slowed.pose_at(k * tau)[0], drawn.pose_at(tau)[0]
        assert np.abs(a.joints - b.joints).max() < 1e-9
    assert slowed.finish().pose.joints.tobytes() == drawn.finish().pose.joints.tobytes()


@pytest.mark.parametrize("path", [FAST_FLIP, FAST_HOP])
def test_a_slowed_motion_still_lands_where_drawn_and_peaks_as_high(path):
    motions, character, scene = _corpus(path)
    literal, _ = performed(motions, character, scene, governed=False)   # (both tests'
    frames, timings = performed(motions, character, scene)              # same two)
    assert timings[0].stretch > 1.2
    m = motions[0]
    assert ankles_mean_x(last_frame_of(frames, 0)) == pytest.approx(m.end[0], abs=3)
    peak = min(f.com[1] for f in frames)
    assert peak == pytest.approx(min(f.com[1] for f in literal), abs=1.0)   # same apex height
    if "flip" in m.kind:                                       # as many turns as drawn
        slowed, drawn = _turn(frames), _turn(literal)
        assert slowed == pytest.approx(drawn, abs=0.05)
        assert abs(slowed) == pytest.approx(2 * math.pi * m.loops, abs=0.7)   # (+ lean)


def test_a_doodle_drawn_at_a_body_s_speed_keeps_its_exact_timing(monkeypatch):
    use_thesis_apex(monkeypatch)       # drawn at a body's speed for the CoM reading of its leap
    motions, character, scene = _corpus(NORMAL)
    frames, timings = perform(motions, character, scene)
    assert len(motions) == 5 and {m.kind for m in motions} >= {"walk", "leap", "hop"}
    assert [t.stretch for t in timings] == [1.0] * 5
    t = 0.0
    for i, (m, timing) in enumerate(zip(motions, timings, strict=True)):
        assert timing.t_begin == pytest.approx(t, abs=1e-9)
        assert timing.t_end == pytest.approx(t + m.duration_s, abs=1e-9)
        assert _played_s(frames, i) == pytest.approx(m.duration_s, abs=1 / 60 + 1e-9)
        assert _steps(frames, i).max() <= TARGET_STEP_PX
        t = timing.t_end
    assert frames[-1].t == pytest.approx(sum(m.duration_s for m in motions), abs=1 / 60)


def test_a_chain_stays_back_to_back_and_the_later_motions_start_later():
    moves = chain(("walk", 200, 290, 30, 0.6), ("front-flip", 290, 520, 200, 0.3, 1),
                  ("walk", 520, 610, 30, 0.6), ("jump", 610, 800, 150, 1.2))
    frames, timings = perform(moves, CHARACTER, SCENE)
    flip = timings[1]
    assert [t.stretch for t in timings[::2]] == [1.0, 1.0] and flip.stretch > 1.5
    late = flip.t_end - moves[1].end_time
    assert late == pytest.approx(moves[1].duration_s * (flip.stretch - 1))
    for before, after in zip(timings, timings[1:]):              # back to back, no gaps
        assert after.t_begin == before.t_end
    assert timings[2].t_begin == pytest.approx(moves[2].start_time + late)
    assert timings[3].t_end - timings[3].t_begin == pytest.approx(moves[3].duration_s)
    assert frames[-1].t == pytest.approx(sum(m.duration_s for m in moves) + late, abs=1 / 60)
    assert all(f.motion is not None for f in frames)
    pts = joints_array(frames)
    steps = np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max(axis=1)
    assert steps.max() <= LIMIT_STEP_PX
    seams = [k for k in range(1, len(frames))
             if frames[k].motion_index != frames[k - 1].motion_index]
    assert len(seams) == 3
    for k in seams:                          # no pop, no freeze where one hands over
        assert steps[k - 1] < 3 * max(steps[k - 3:k - 1].max(), steps[k:k + 2].max()) + 3
        assert steps[k - 6:k + 6].max() > 0.05


def test_timing_and_frames_are_deterministic():
    motions, character, scene = _corpus(FAST_FLIP)
    # a fresh synthesis against the run's shared one (made by the tests above, in this
    # process, or fresh here if none has been): the same bits either way
    (a, ta), (b, tb) = perform(motions, character, scene), performed(motions, character, scene)
    assert ta == tb
    assert joints_array(a).tobytes() == joints_array(b).tobytes()
    assert [f.to_json() for f in a] == [f.to_json() for f in b]


def test_the_motion_does_not_depend_on_how_often_it_is_looked_at():
    """Events (touch-down, loops done) are timed on planning, so a 60 fps, a 24 fps and a
    one-look playback pass through the same states at the same times and end alike."""
    motions, character, scene = _corpus(FAST_HOP)
    spec, ground, body = _start(motions[0], character, scene)
    runs = [Run(motions[0], spec, character, ground, 0.3, body) for _ in range(3)]
    for fps, run in zip((60.0, 24.0), runs, strict=False):
        for k in range(int(run.t_end * fps) + 1):
            run.pose_at(max(0.3, k / fps))
    assert runs[0].ends == runs[1].ends == runs[2].ends
    assert runs[0].stretch == runs[1].stretch == runs[2].stretch
    ends = [r.finish().pose.joints.tobytes() for r in runs]
    assert ends[0] == ends[1] == ends[2]


def test_the_factor_rules():
    """The larger of a frame's move over 38 px and the top speed over 39 px per frame."""
    assert first_guess(Moves(30.0, 35.0)) == 1.0
    assert first_guess(Moves(76.0, 60.0)) == pytest.approx(2.0)
    assert first_guess(Moves(30.0, 78.0)) == pytest.approx(2.0)
    assert first_guess(Moves(1e4, 1e4)) == MAX_STRETCH
    assert stretch_cap(1.0) == MAX_STRETCH and stretch_cap(0.1) == pytest.approx(40.0)
    assert stretch_cap(0.02) == MAX_STRETCH          # a scribble's fragment
    assert first_guess(Moves(1e4, 1e4), stretch_cap(0.1)) == pytest.approx(40.0)
    fine = settled(Moves(76.0, 60.0), 2.0, Moves(41.8, 30.0))    # a burst: a little more
    assert fine.factor == pytest.approx(2.2) and fine.played.need == pytest.approx(1.0)
    less = settled(Moves(76.0, 60.0), 2.0, Moves(34.2, 30.0))    # ... or a little less
    assert less.factor == pytest.approx(1.8) and less.played.frame_px == pytest.approx(38.0)


def test_a_60_fps_playback_of_an_unslowed_motion_lands_on_the_trial_s_samples():
    """So the trial's poses are kept and the playback pays for none of them again."""
    begin, duration = 0.41, 0.7
    times = set(trial_times(duration, begin))
    frames = [k / 60 - begin for k in range(int(begin * 60) + 1, int((begin + duration) * 60))]
    assert frames and all(tau in times for tau in frames)
    assert min(times) == 0.0 and max(times) == duration
