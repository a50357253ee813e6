"""Gestures to motions: every row of SPEC section 5's table, both drawing directions."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from shapes import GROUND, arc_path, loop_path, mirror, polyline_path, stroke

from doodles.errors import DataError
from doodles.motion.synth.registry import default_registry, load_registry
from doodles.pipeline import analyze
from doodles.world.scene import flat_scene

SCENE = flat_scene()          # jump_threshold 84 px, max_step_length 128.5 px


def motions(points):
    return [(m.kind, m.loops) for m in analyze([points], SCENE).motions]


def round_arc(x, w, h, n=60):
    """Half an ellipse: a tall jump drawn round, not pointed."""
    return [(x + w / 2 - w / 2 * math.cos(math.pi * i / n), GROUND - h * math.sin(math.pi * i / n))
            for i in range(n + 1)]


def step(x, w=90, h=40, apex=0.5):
    return arc_path(x, w, h, apex)


def flat(x0, x1):
    return polyline_path([(x0, GROUND), (x1, GROUND)])


CASES = {
    "walk": (stroke(step(200), step(290), step(380)), [("walk", 0)] * 3),
    "jump high": (stroke(round_arc(200, 120, 150)), [("jump", 0)]),
    "jump far": (stroke(arc_path(200, 220, 60)), [("jump", 0)]),
    "leap after a step": (stroke(step(200), arc_path(290, 240, 140)), [("walk", 0), ("leap", 0)]),
    "moonwalk": (stroke(step(400), flat(490, 330), step(330)), [("moonwalk", 0)]),
    "hop": (stroke(polyline_path([(200, 620), (200, 520), (300, 520), (300, 620)])), [("hop", 0)]),
    "shuffle": (stroke(flat(200, 300)), [("shuffle", 0)]),
    "slide": (stroke(flat(200, 500)), [("slide", 0)]),
    "back-flip x2": (stroke(loop_path(200, 2, 40, 60, down=False)), [("back-flip", 2)]),
    "front-flip x1": (stroke(loop_path(200, 1, 40, 60, down=True)), [("front-flip", 1)]),
    "front-flip x3": (stroke(loop_path(200, 3, 40, 60, down=True)), [("front-flip", 3)]),
    "jump-stomp": (stroke(polyline_path([(200, 620), (260, 470), (320, 620)])),
                   [("jump-stomp", 0)]),
    "stiff-walk": (stroke(polyline_path([(200, 620), (230, 570), (260, 620), (290, 570),
                                         (320, 620)])),
                   [("stiff-walk", 0)] * 2),
    "shuffle-step (fig 6.16)": (stroke(step(200), flat(290, 380), step(380)),
                                [("walk", 0), ("shuffle", 0), ("walk", 0)]),
    "stiff-leg (fig 6.17)": (stroke(polyline_path([(200, 620), (230, 570), (260, 620)]), step(260)),
                             [("stiff-walk", 0), ("walk", 0)]),
}


@pytest.mark.parametrize("name", list(CASES))
def test_table_row_left_to_right(name):
    points, expected = CASES[name]
    assert motions(points) == expected


SWAP = {"front-flip": "back-flip", "back-flip": "front-flip"}


@pytest.mark.parametrize("name", list(CASES))
def test_table_row_right_to_left(name):
    """Drawn leftwards the same moves happen backwards; flips swap (SPEC erratum)."""
    points, expected = CASES[name]
    assert motions(mirror(points)) == [(SWAP.get(k, k), n) for k, n in expected]


def test_apex_place_picks_the_walk_style():
    x = 200
    assert motions(stroke(arc_path(x, 100, 45, apex=0.2))) == [("tiptoe", 0)]
    assert motions(stroke(arc_path(x, 100, 45, apex=0.5))) == [("walk", 0)]
    assert motions(stroke(arc_path(x, 100, 45, apex=0.8))) == [("stomp", 0)]
    assert motions(mirror(stroke(arc_path(x, 100, 45, apex=0.2)))) == [("tiptoe", 0)]


def test_a_moonwalk_needs_the_line_going_back():
    forward = stroke(step(200), flat(290, 400), step(400))
    assert motions(forward) == [("walk", 0), ("shuffle", 0), ("walk", 0)]


def test_a_big_arc_after_the_line_is_no_moonwalk():
    points = stroke(step(400), flat(490, 400), arc_path(400, 250, 150))
    assert [k for k, _ in motions(points)] == ["walk", "shuffle", "jump"]


def test_motion_carries_where_and_when():
    points = stroke(arc_path(200, 240, 150))
    (m,) = analyze([points], SCENE).motions
    assert m.start == (200, GROUND) and m.end == (440, GROUND)
    assert abs(m.apex[0] - 320) <= 4 and abs(m.apex[1] - (GROUND - 150)) <= 1
    assert m.start_time == points[0][2] and m.end_time == points[-1][2]


def test_every_stroke_starts_with_the_feet_together():
    """After a step the feet are apart, so an arc in the same stroke is a leap; but after
    each stroke the character recovers to standing (issue 16), so an arc drawn as the
    next stroke is a jump (it was read as a leap, taking off from feet together)."""
    first = stroke(step(200))
    second = [[x, y, t + 5] for x, y, t in stroke(arc_path(290, 240, 150))]
    assert [m.kind for m in analyze([first, second], SCENE).motions] == ["walk", "jump"]
    together = stroke(step(200), arc_path(290, 240, 150))
    assert [m.kind for m in analyze([together], SCENE).motions] == ["walk", "leap"]


def test_a_second_file_for_a_motion_name_is_a_one_line_error(tmp_path):
    """A user's walk.yaml does not silently replace the built-in walk."""
    walk = default_registry().controllers["walk"].path
    (tmp_path / "my-walk.yaml").write_text(Path(walk).read_text())
    with pytest.raises(DataError) as err:
        load_registry([tmp_path])
    message = str(err.value)
    assert message.startswith(str(tmp_path / "my-walk.yaml") + ": ")
    assert "motion 'walk' is already defined by" in message and "\n" not in message


def test_trigger_order_is_longest_pattern_first_then_priority():
    table = default_registry().table.triggers
    assert table[0].motion == "moonwalk" and len(table[0].pattern) == 3
    singles = [t.motion for t in table if t.pattern == ("arc",)]
    assert singles == ["walk", "tiptoe", "stomp", "jump", "leap"]


def test_a_step_waits_for_a_moonwalk_only_while_its_line_can_still_come():
    """parse_motions(done=False) holds a step back while the next doodle may be a line
    drawn back (ahead=None: anything); told what the next gesture can still be (issue 14,
    the live analyser's next_gestures), it hands the step over when that is no such line."""
    import dataclasses

    from doodles.config import default_config
    from doodles.motion.doodle import stroke_arrays
    from doodles.motion.parse import ParseState, parse_motions
    from doodles.sketch.analyzer import analyze_stroke

    config = default_config()
    rules = dataclasses.replace(config.sketch, analyser="rules")
    points = stroke(step(200), step(290))
    first = list(analyze_stroke(points, rules).gestures[:1])
    assert [g.kind for g in first] == ["arc"]
    xs, ys, ts = stroke_arrays(points)

    def parsed(ahead):
        state = ParseState(SCENE, config.motion, clock=rules)
        return [m.kind for m in parse_motions(first, xs, ys, ts, state, done=False,
                                              ahead=ahead)[0]]

    assert parsed(None) == []                                  # a moonwalk may follow
    assert parsed(frozenset({("line", "left")})) == []         # its line drawn back may
    assert parsed(frozenset({("line", None)})) == []
    assert parsed(frozenset({("line", "right"), ("arc", None)})) == ["walk"]
    assert parsed(frozenset({("arc", None), ("up-loop", None)})) == ["walk"]
