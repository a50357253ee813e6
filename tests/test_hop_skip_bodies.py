"""Every bundled body hops and skips as drawn, both ways (issue 16; ninth outside review N1).

thighs (a 110 px thigh on a 23 px shin) played every hop and skip at the governor's x8
cap, joints jumping 40-135 px a frame and feet 10-15 px under the floor, while the other
bodies played x1.00-1.32. It was no speed a slowing could fix: the solve jumped between
two samples however close. A foot the tuck lifted nearer the hips than that leg folds was
taken as an anchor for the hips, which then went round the planted leg's reach from one
sample to the next (behaviours.clamp_reach); a free foot the hold kept nearer than that
was held twice at a state's seam, once by each state (fsm.ControllerRun._unheld); and a
free leg asked to fold to its limit flicked its knee (_free_in_range).

And a body that steps before it leaps keeps its knees over the floor (review 9 N5): thighs'
leap card, a walk step then a leap, drawn leftwards put the knee of the folded back leg
8.9 px under the floor for 10 frames of the wind-up, its other leg straight (the hips
could not rise); they now go along the straight leg's reach by the least that clears it
(contact._knees_aside). tests/test_knee_floor.py has no step before a leap.

Measured on the cheat sheet's hop, skip and leap cards drawn at each body's size
(samples.card_scale), read by the analyser with the body's own scene, as the app does, and
a hand-made hat (tests/shapes.hat_path, 180 x 120 at 300 px/s: thighs' worst on the
review's hats), both ways, at 60 fps with the governor on; the five bodies are
doodles/data/characters/*.yaml.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache
from pathlib import Path

import pytest

from doodles.app import samples
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.motion.simulate import perform
from doodles.motion.synth.governor import LIMIT_STEP_PX
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from tests.shapes import hat_path, mirror, stroke

MOST_STRETCH = 2.0       # played at most this much slower than drawn
SINK_PX = 0.5            # no joint more than this under the ground in any frame
NAMES = sorted(p.stem for p in (Path(__file__).parents[1] / "doodles" / "data"
                                / "characters").glob("*.yaml"))
HAT = (180.0, 120.0, 300.0)     # w, h, pen speed px/s
CASES = [(name, source, direction) for name in NAMES
         for source in ("hop card", "skip card", "hat") for direction in ("right", "left")]
# the default run tries thighs, the body that failed, on every case; .ci/run's slow run
# tries the other bodies (they played x1.00-1.32 before)
PARAMS = [pytest.param(*case, id="-".join(case).replace(" ", "_"),
                       marks=() if case[0] == "thighs" else pytest.mark.slow)
          for case in CASES]


@cache
def _character(name: str):
    return character_from_dict(load_character(name), f"characters/{name}.yaml")


def _card(name: str, move: str, direction: str) -> list[list[float]]:
    """The move's card drawn for this body, rightwards from x 200 or mirrored leftwards
    from x 1080."""
    card = next(c for c in samples.all_samples(scale=samples.card_scale(_character(name)))
                if c.move == move)
    pts = [[float(v) for v in q] for _, p in card.parts for q in p]
    if direction == "left":
        xs = [q[0] for q in pts]
        mid = 0.5 * (min(xs) + max(xs))
        pts = [[2 * mid - x, y, t] for x, y, t in pts]
    shift = (1080.0 if direction == "left" else 200.0) - pts[0][0]
    return [[x + shift, y, t] for x, y, t in pts]


def _performed(name: str, source: str, direction: str):
    """(scene, motions, frames, timings) of the source ("hop card", "skip card",
    "leap card" or "hat") drawn that way, performed by the body."""
    if source == "hat":
        w, h, speed = HAT
        pts = stroke(hat_path(300, w, h), speed_px_s=speed)
        pts = mirror(pts) if direction == "left" else pts
    else:
        pts = _card(name, source.split()[0], direction)
    scene = dataclasses.replace(scene_for("default", name), start_x=pts[0][0])
    motions = analyze([pts], scene).motions
    frames, timings = perform(motions, _character(name), scene, 60.0, recover=True)
    return scene, motions, frames, timings


@pytest.mark.parametrize(("name", "source", "direction"), PARAMS)
def test_every_body_hops_and_skips_as_drawn(name, source, direction):
    scene, motions, frames, timings = _performed(name, source, direction)
    want = "skip" if source == "skip card" else "hop"
    assert [m.kind for m in motions] == [want], [m.kind for m in motions]
    stretch = max(t.stretch for t in timings)
    move, at = max((max(math.dist(b.joints[j], a.joints[j]) for j in b.joints), b.t)
                   for a, b in zip(frames, frames[1:]))
    sink, joint, when = max((f.joints[j][1] - scene.ground_at(f.joints[j][0]), j, f.t)
                            for f in frames for j in f.joints)
    assert stretch <= MOST_STRETCH, f"slowed x{stretch:.2f}"
    assert move <= LIMIT_STEP_PX, f"a joint moved {move:.1f} px in the frame at {at:.2f} s"
    assert sink <= SINK_PX, f"{joint} {sink:.1f} px under the ground at {when:.2f} s"


@pytest.mark.parametrize("direction", ["right", "left"])
def test_thighs_leap_after_a_step_keeps_its_knees_over_the_floor(direction):
    scene, motions, frames, _ = _performed("thighs", "leap card", direction)
    assert [m.kind for m in motions] == ["walk", "leap"], [m.kind for m in motions]
    sink, joint, when = max((f.joints[j][1] - scene.ground_at(f.joints[j][0]), j, f.t)
                            for f in frames for j in ("knee_l", "knee_r"))
    assert sink <= SINK_PX, f"{joint} {sink:.1f} px under the ground at {when:.2f} s"
