"""Issue 14 item 4, the parse analyser (sketch/span_parse.py): while its fixed-lag decoder
waits for every surviving reading to agree (config parse_commit_margin), the character is
handed the parse's likely reading, the stroke read as if it ended at the newest boundary
known (SpanParser.likely, ParseAnalyzer.likely), and switched when that turns out
otherwise (thesis 4.2.6). Boundaries that are not final yet count: a footfall the rough
segmenter has seen, a tested candidate its open turn holds back, a pen rest; the reading
does not close on a fall the pen is still going down.

Before it, the parse handed a motion over only once committed: a slow walk's steps 0.75
and 1.05 s after their doodles ended, a shuffle step 1.0 s after its pause (tuning 114
and 090, both tuned on for this), over issue 14's 0.6 s bar."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from shapes import arc_path, mirror, polyline_path, stroke

from bench.latency import BAR_S, FPS, live_frames
from doodles.app.live import Drawing
from doodles.app.performer import Performer
from doodles.config import default_config
from doodles.io.character import read_character
from doodles.motion.synth.governor import LIMIT_STEP_PX
from doodles.pipeline import LIKELY_AFTER_S, analyze, commit_times
from doodles.sketch.analyzer import ParsedStroke
from doodles.sketch.model import MODEL_PATH, load_model
from doodles.world.scene import flat_scene

SCENE = flat_scene()
BASE = default_config()
PARSE = dataclasses.replace(BASE, sketch=dataclasses.replace(BASE.sketch, analyser="parse"))
TUNING = Path(__file__).resolve().parent / "corpus" / "tuning"
FRAME_S = 1.0 / FPS


def doodle(name):
    return json.loads((TUNING / name).read_text())["strokes"]


def delays(strokes, likely=LIKELY_AFTER_S):
    """[(motion kind, how long after its doodle ended it was handed over)], the live
    motions checked against the batch reading."""
    timed = commit_times(strokes, SCENE, PARSE, likely_after_s=likely)
    assert [m for m, _ in timed] == list(analyze(strokes, SCENE, PARSE).motions)
    return [(m.kind, t - m.end_time) for m, t in timed]


def walk():
    return stroke(arc_path(200, 90, 40), arc_path(290, 90, 40), arc_path(380, 90, 40),
                  arc_path(470, 90, 40))


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_each_step_goes_once_its_doodle_has_been_on_the_ground_a_moment(flip):
    """The footfall is seen when the pen climbs the hysteresis off it; the step is then
    the likely reading's, handed over LIKELY_AFTER_S after it ended (0.27-0.38 s before:
    the footfall's candidate is final only 48 px of climb later)."""
    points = mirror(walk()) if flip else walk()
    got = delays([points])
    assert [k for k, _ in got] == ["walk"] * 4
    for _, late in got[:3]:
        assert late <= LIKELY_AFTER_S + 2 * FRAME_S


def test_a_slow_walk_is_handed_over_within_the_bar():
    """A walk drawn slowly (tuning 114: the pen ~100 px/s, crawling at each footfall)."""
    got = delays(doodle("114_walks_right_0.json"))
    assert [k for k, _ in got] == ["walk"] * 3
    assert max(late for _, late in got) <= BAR_S          # main: 1.05 and 0.75 s


def test_a_shuffle_step_goes_at_its_pause():
    """Tuning 090: a line, the pen still for half a second, a line. The pause is a rest
    candidate only once the pen has drawn 48 px past it; the likely reading sees it once
    the pen has rested pause_s (the sample before the last is then a rest's)."""
    got = delays(doodle("090_shuffle-paused-2_right_0.json"))
    assert [k for k, _ in got] == ["shuffle", "shuffle"]
    pause_s = PARSE.sketch.pause_s
    assert got[0][1] <= pause_s + 2 * FRAME_S             # main: 1.01 s (pen-up)
    certain = delays(doodle("090_shuffle-paused-2_right_0.json"), likely=None)
    assert certain[0][1] > BAR_S                          # what the likely reading saves


def test_moves_on_the_ground_go_before_the_pen_leaves_it():
    """Tuning 233: a stiff step, two shuffles, a back flip, a jump. Its lines along the
    ground hold the rough segmenter's turn open (it waits for the pen to rise), so the
    tested candidates there were not final for seconds."""
    got = delays(doodle("233_random-chain_left_11.json"))
    assert [k for k, _ in got] == ["stiff-walk", "shuffle", "shuffle", "back-flip", "jump"]
    assert max(late for _, late in got) <= BAR_S         # main: 1.52, 4.49, 3.21, 0.90 s


@pytest.mark.parametrize("name", ["207_fig6.19-steps-moonwalk-flip_left_0.json",
                                  "223_random-chain_left_01.json",
                                  "097_shuffle-paused-3_right_1.json"])
def test_the_likely_reading_changes_nothing_the_parse_commits(name):
    """Asked at every point (with the pen's time, as the live reader asks), the likely
    reading leaves what the decoder commits, and when, as it was."""
    model = load_model(MODEL_PATH)
    points = doodle(name)[0]
    plain = ParsedStroke(PARSE.sketch, model, PARSE.sketch.parse_commit_margin)
    asked = ParsedStroke(PARSE.sketch, model, PARSE.sketch.parse_commit_margin)
    seen_likely = 0
    for x, y, t in points:
        assert plain.add(x, y, t) == asked.add(x, y, t)
        seen_likely += len(asked.likely(t - points[0][2]))
    assert plain.finish() == asked.finish()
    assert plain.readings == asked.readings and seen_likely > 0
    assert asked.likely(points[-1][2]) == []          # after pen-up: nothing more


def test_likely_gestures_end_where_the_pen_came_down():
    """Every gesture the likely reading holds ends on the ground (the rough segmenter's
    low, a rest there, a line's corner), never on the way down: over a walk, each
    likely gesture's last point is within LIKELY_GROUND_PX of the ground or is not on
    the fall the pen is in."""
    model = load_model(MODEL_PATH)
    points = walk()
    an = ParsedStroke(PARSE.sketch, model, PARSE.sketch.parse_commit_margin)
    ends = set()
    for x, y, t in points:
        an.add(x, y, t)
        ends |= {g.end for g in an.likely(t - points[0][2])}
    lows = {g.end for g in analyze([points], SCENE, PARSE).gestures}
    assert ends and ends <= lows          # the batch reading's footfalls, exactly


def test_a_slow_walk_played_live_ends_where_the_batch_reading_does():
    """Tuning 114 drawn live into the app's Drawing and Performer: the likely steps and
    their switches play within the joint-speed limit, and the character ends where the
    batch reading's playback ends."""
    points = doodle("114_walks_right_0.json")[0]
    character = read_character("default")
    drawing, performer = Drawing(SCENE, PARSE), Performer(character, SCENE, PARSE.app)
    motions = list(analyze([points], SCENE, PARSE).motions)
    performer.rest_at(motions[0].start[0], fresh=True)
    frames = live_frames(points, drawing, performer)
    assert list(drawing.strokes[-1].motions) == motions
    batch = Performer(character, SCENE, PARSE.app)
    batch.rest_at(motions[0].start[0], fresh=True)
    batch.add(motions)
    while batch.busy:
        batch.update(FRAME_S)
    step = np.sqrt(((frames[1:] - frames[:-1]) ** 2).sum(axis=2)).max(axis=1)
    assert step.max() <= LIMIT_STEP_PX
    assert np.abs(frames[-1] - batch.joints).max() < 1e-6
    # it was moving well before the pen lifted
    moved = np.flatnonzero(np.abs(frames - frames[0]).max(axis=(1, 2)) > 1.0)
    assert moved[0] < int((points[-1][2] - points[0][2]) * FPS) / 2


def test_a_line_before_a_step_goes_at_its_corner():
    """A step, a line along the ground, a step: the line's end is the corner where the
    pen rises (a bend candidate, final 48 px into the climb)."""
    points = stroke(arc_path(200, 90, 40), polyline_path([(290, 620), (400, 620)]),
                    arc_path(400, 90, 40))
    got = delays([points])
    assert [k for k, _ in got] == ["walk", "shuffle", "walk"]
    assert got[0][1] <= 0.3 and got[1][1] <= 0.3          # main: 0.49, 0.46 s


@pytest.mark.parametrize("name", ["045_down-loop-1_left_0.json",
                                  "047_down-loop-1_left_2.json", "056_down-loop-3_right_2.json"])
def test_an_arc_is_not_offered_while_the_pen_goes_back_under_it(name):
    """SPEC 4: an arc is held back until a down-loop is ruled out. The likely reading's
    last arc is not offered once the pen has gone back past its end (the wheel's way
    under), so the character never starts the step or jump a down-loop's first half
    looks like (without the hold these three each handed one over and took it back
    for the flip)."""
    switches: list = []
    timed = commit_times(doodle(name), SCENE, PARSE, switches=switches)
    assert [m.kind for m, _ in timed] in (["front-flip"], ["back-flip"])
    assert not [s for s in switches if s.wrong[0].gestures[-1].kind == "arc"]
