"""Issue 14, item 4: lines along the ground handed over live (doodles/pipeline.py).

A line along the ground closes no rough segment until the pen's next vertical turn, so
its shuffle or slide used to be seen only when the next doodle's climb topped out, or at
pen-up. The likely reading now reads the open segment closed where the pen is once it has
gone a corner arm along the ground (the line's end is the corner where the pen rises into
the next doodle), and at a rest even when the pen sends no points (StrokeReader.wait,
asked every frame); a line read again longer is handed on as the same move drawn further
(pipeline.grows), timed from its first version, not switched."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from shapes import GROUND, arc_path, mirror, polyline_path, stroke

from bench.latency import FPS
from doodles.character.skeleton import JOINT
from doodles.config import default_config
from doodles.motion.synth.governor import LIMIT_STEP_PX
from doodles.pipeline import (
    LIKELY_AFTER_S,
    LIKELY_GROUND_PX,
    LIVE_FRAME_S,
    analyze,
    commit_times,
    grows,
)
from doodles.world.scene import flat_scene
from tests.test_likely_move import play_both

SCENE = flat_scene()
CONFIG = default_config()


def shuffle_then_jump():
    """A 70 px line along the ground (a shuffle), then a tall arc (a jump)."""
    return stroke(polyline_path([(200, GROUND), (270, GROUND)]), arc_path(270, 150, 110))


def rested_line(creep=()):
    """A line along the ground with a 0.6 s rest at x 270 (two shuffle steps), during
    which the pen sends no points but `creep`: (dx px, dt s) after it stopped."""
    points = stroke(polyline_path([(200, GROUND), (380, GROUND)], n_per=60))
    k = next(i for i, p in enumerate(points) if p[0] >= 270)
    head, tail = points[:k + 1], points[k + 1:]
    x, _, t = head[-1]
    return (head + [[x + dx, GROUND, round(t + dt, 3)] for dx, dt in creep]
            + [[px, py, round(pt + 0.6, 3)] for px, py, pt in tail])


def read(points):
    growths, exact, switches = [], [], []
    timed = commit_times([points], SCENE, CONFIG, growths=growths, exact=exact,
                         switches=switches)
    assert [m for m, _ in timed] == list(analyze([points], SCENE, CONFIG).motions)
    return timed, exact, growths, switches


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_line_is_handed_over_as_the_pen_rises_off_it(flip):
    """Certain only once the jump's climb tops out (0.63 s after the line's end before
    the likely line); now a quarter second after it, long before the climb's top."""
    points = mirror(shuffle_then_jump()) if flip else shuffle_then_jump()
    timed, exact, growths, switches = read(points)
    assert [m.kind for m, _ in timed] == ["shuffle", "jump"]
    shuffle, at = timed[0]
    assert at - shuffle.end_time <= 0.25
    assert exact[0] == at and not growths and not switches
    top = min(range(len(points)), key=lambda k: points[k][1])     # the arc's apex
    assert at < points[top][2]


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_silent_rest_hands_over_the_step_it_ends_before_the_pen_goes_on(flip):
    """The pen stops at x 270 for 0.6 s sending nothing (a mouse held still): the first
    shuffle step is handed over during the rest, LIKELY_AFTER_S after the pen stopped
    (and a frame), not when the pen sets off again (before: at pen-up)."""
    points = mirror(rested_line()) if flip else rested_line()
    timed, exact, growths, switches = read(points)
    assert [m.kind for m, _ in timed] == ["shuffle", "shuffle"]
    k = next(i for i in range(1, len(points)) if points[i][2] - points[i - 1][2] > 0.5)
    stopped, set_off = points[k - 1][2], points[k][2]
    first, at = timed[0]
    assert at <= stopped + LIKELY_AFTER_S + 2 * LIVE_FRAME_S < set_off
    # the step's rest is part of it (the batch reading's): the version handed during the
    # rest grew into it when the pen set off, the same move, never a switch
    assert not switches and len(growths) == 1
    g = growths[0]
    assert g.long == first and g.handed_at == at and exact[0] == g.at > set_off
    ahead = (g.long.end[0] - g.short.end[0]) * (1 if first.direction == "right" else -1)
    assert ahead >= 0.0 and g.long.end_time > g.short.end_time


def test_a_creeping_rest_grows_the_step_instead_of_switching_it():
    """The pen creeps 2 px during the rest: the step handed during the rest is a sample
    short of the certain one, which before was a switch counted from pen-up."""
    points = rested_line(creep=[(1, 0.03), (2, 0.06), (2, 0.3)])
    timed, exact, growths, switches = read(points)
    assert not switches and len(growths) == 1
    first, at = timed[0]
    assert at == growths[0].handed_at < exact[0]
    assert at - 0.6 < first.start_time + 0.4          # during the rest


def test_grows_is_the_same_line_drawn_further_only():
    timed, _, growths, _ = read(rested_line())
    short, long = growths[0].short, growths[0].long
    jitter = CONFIG.sketch.min_point_distance_px
    assert grows(short, long, jitter) and not grows(long, short, jitter)
    assert not grows(short, dataclasses.replace(long, kind="slide"), jitter)
    assert not grows(short, dataclasses.replace(long, start=(long.start[0] + 5, long.start[1])),
                     jitter)
    back = dataclasses.replace(long, end=(short.end[0] - 2 * jitter, long.end[1]))
    assert not grows(short, back, jitter)           # the character would have to go back
    jump = timed[1][0]
    assert not grows(dataclasses.replace(jump, kind="walk"), jump, jitter)


def back_from_furthest(frames, direction: str) -> float:
    """How far the hips ever are behind the furthest they had got along the travel."""
    hips = frames[:, JOINT["pelvis"], 0] * (-1.0 if direction == "left" else 1.0)
    return float((np.maximum.accumulate(hips) - hips).max())


@pytest.mark.parametrize("points", [shuffle_then_jump(), rested_line(), mirror(rested_line()),
                                    rested_line(creep=[(1, 0.03), (2, 0.06), (2, 0.3)])],
                         ids=["shuffle-jump", "silent-rest", "silent-rest-leftwards",
                              "creeping-rest"])
def test_lines_played_live_end_as_batch_and_never_go_back(points):
    """Through the app's Drawing and Performer at 60 fps (the frames with no point ask
    Drawing.wait): no frame moves a joint more than the limit, the first line's move
    starts before the pen lifts, the character ends where the batch reading's playback
    ends, and a grown line goes on from where the hips are: they never fall back further
    behind the furthest they had got than in the batch playback (a step's own sway) and
    the point filter's jitter either side (grows' tolerance). Played from its time drawn
    instead, the step grown over its rest went back 37-41 px."""
    _, frames, motions, played = play_both(points)
    step = np.sqrt(((frames[1:] - frames[:-1]) ** 2).sum(axis=2)).max(axis=1)
    assert step.max() <= LIMIT_STEP_PX
    assert np.abs(frames[-1] - played[-1]).max() < 1e-6
    moved = np.flatnonzero(np.abs(frames - frames[0]).max(axis=(1, 2)) > 1.0)
    assert moved.size and moved[0] < int((points[-1][2] - points[0][2]) * FPS)
    direction = motions[0].direction
    allowed = back_from_furthest(played, direction) \
        + 2 * CONFIG.sketch.min_point_distance_px
    assert back_from_furthest(frames, direction) <= allowed


def readings_along_the_ground(points) -> tuple[list[int], list]:
    """Where the likely reading closed the open segment (TokenBuilder.held with a sample:
    the open segment read again, its cost that segment's length), as points of the
    stroke, and the motions with when they were handed over."""
    from doodles.sketch.analyzer import TokenBuilder
    held = TokenBuilder.held
    reads = []

    def counted(self, open_to=None):
        if open_to is not None:
            reads.append(self.track.raw[open_to])
        return held(self, open_to)

    TokenBuilder.held = counted
    try:
        timed, _, _, _ = read(points)
    finally:
        TokenBuilder.held = held
    return reads, timed


@pytest.mark.parametrize("flip", [False, True], ids=["rightwards", "leftwards"])
def test_a_long_line_is_not_read_again_every_corner_arm(flip):
    """Issue 14 Deliver 6 (bounded work a point): a 600 px line along the ground drawn in
    1.5 s, then a jump. The open segment used to be read again every corner arm (30 px)
    of the drag and of the climb, 25 times, though a line read longer where the pen still
    is hands nothing over; now along the line once every LIKELY_AFTER_S of pen time and
    on the climb until it is clear of the corner the line ends at, with the slide handed
    over just as soon (a quarter second after its end, long before the jump's top)."""
    points = stroke(polyline_path([(150, GROUND), (750, GROUND)]), arc_path(750, 150, 110),
                    speed_px_s=400)
    points = mirror(points) if flip else points
    reads, timed = readings_along_the_ground(points)
    assert [m.kind for m, _ in timed] == ["slide", "jump"]
    line_s = 600 / 400
    assert len(reads) <= line_s / LIKELY_AFTER_S + 5
    slide, at = timed[0]
    assert at - slide.end_time <= 0.3
    top = min(range(len(points)), key=lambda k: points[k][1])
    assert at < points[top][2]


def test_a_climb_off_a_line_is_not_read_again_once_clear_of_the_ground():
    """A step, a 120 px line, then a straight climb 300 px up: the climb was read again
    every corner arm (30 px) to its top, 9 times; once the pen has climbed three of the
    widest corner arms past its last sample on the ground (here 11 samples: about 100 px
    of path) no corner a doodle could end at is left to find, and the shuffle is handed
    over as before."""
    points = stroke(arc_path(150, 80, 30),
                    polyline_path([(230, GROUND), (350, GROUND), (390, GROUND - 300)]))
    reads, timed = readings_along_the_ground(points)
    assert [m.kind for m, _ in timed] == ["walk", "shuffle"]
    aloft = [k for k in reads if points[k][1] < GROUND - LIKELY_GROUND_PX]
    assert 1 <= len(aloft) <= 5
    shuffle, at = timed[1]
    assert at - shuffle.end_time <= 0.3
