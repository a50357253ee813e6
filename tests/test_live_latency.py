"""Issue 14, latency: a step is handed to the character as soon as the moonwalk it might
start is ruled out, not only once the next doodle is committed, and what is handed over
live is still exactly the batch reading (pipeline.commit_times against pipeline.analyze).

The rules analyser tells the motion parser what the next gesture can still be
(grammar.next_gestures): once the tokens after a step match an arc, spike or hat, the next
gesture is no line; a straight climb is that line drawn its own way or the start of a
longer gesture. Either rules out a moonwalk's line drawn back."""

from __future__ import annotations

import dataclasses

import pytest
from shapes import arc_path, mirror, polyline_path, stroke

from doodles.config import default_config
from doodles.pipeline import analyze, commit_times
from doodles.sketch.grammar import next_gestures
from doodles.world.scene import flat_scene

SCENE = flat_scene()
BASE = default_config()
RULES = dataclasses.replace(BASE, sketch=dataclasses.replace(BASE.sketch, analyser="rules"))


def handed(points):
    """[(motion kind, its doodle's end time, when it was handed over)] by the certain
    reading alone (no likely moves: tests/test_likely_move.py has those), checked against
    the batch reading of the same stroke."""
    timed = commit_times([points], SCENE, RULES, likely_after_s=None)
    assert [m for m, _ in timed] == list(analyze([points], SCENE, RULES).motions)
    return [(m.kind, m.end_time, t) for m, t in timed]


def walks():
    return stroke(arc_path(200, 90, 40), arc_path(290, 90, 40), arc_path(380, 90, 40),
                  arc_path(470, 90, 40))


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_walk_is_handed_over_once_the_next_arc_has_its_fall(flip):
    """Before, a step waited for the next arc to be committed (that needs the climb after
    it: 0.80 s after the step's end here); now for the next arc to match (0.55 s)."""
    points = mirror(walks()) if flip else walks()
    got = handed(points)
    assert [k for k, _, _ in got] == ["walk"] * 4
    (_, end, at), (_, next_end, _) = got[0], got[1]
    pen_up = points[-1][2]
    assert at < pen_up
    assert at - end <= 0.6
    assert at <= next_end + 0.15       # with the next arc's fall, not the climb after it


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_step_before_a_straight_climb_goes_at_the_climb(flip):
    """A straight climb drawn forwards is a line the wrong way for a moonwalk, or the
    start of something longer: the step before it goes when the climb is read (0.25 s),
    not when the stiff step is complete (0.68 s before)."""
    points = stroke(arc_path(200, 90, 40), polyline_path([(290, 620), (320, 585), (350, 620)]),
                    arc_path(350, 90, 40))
    points = mirror(points) if flip else points
    got = handed(points)
    assert [k for k, _, _ in got] == ["walk", "stiff-walk", "walk"]
    (_, end, at), (_, stiff_end, _) = got[0], got[1]
    assert at - end <= 0.35
    assert at < stiff_end            # before the stiff step is even drawn


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_moonwalk_is_still_read_live(flip):
    points = stroke(arc_path(200, 90, 30), polyline_path([(290, 620), (250, 620)]),
                    arc_path(250, 90, 30), arc_path(340, 90, 30))
    points = mirror(points) if flip else points
    got = handed(points)
    assert [k for k, _, _ in got] == ["moonwalk", "walk"]


def test_the_next_gesture_is_open_until_it_cannot_be_a_line():
    """next_gestures on the rules analyser's unused tokens, point by point: open (None)
    while the step after the first is only a curved climb, then never a line."""
    from doodles.sketch.analyzer import RulesAnalyzer

    analyzer = RulesAnalyzer(RULES.sketch)
    seen = []
    for x, y, t in walks():
        if analyzer.add(x, y, t) or not seen or analyzer.next_gestures != seen[-1]:
            seen.append(analyzer.next_gestures)
    settled = [s for s in seen if s is not None]
    assert None in seen and settled
    assert all("line" not in {kind for kind, _ in s} for s in settled)
    assert next_gestures([], analyzer.ctx) is None

