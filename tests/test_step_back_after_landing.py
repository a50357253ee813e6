"""A quick step back after a landing rises out of the crouch smoothly (sixth outside review
F1, issue 16).

Drawn leftwards, a jump, hop or leap and then step-sized arcs, fast (700 and 1000 px/s of
pen; the corpus draws steps at 70-300 px/s): the step starts from the landing's deep crouch
with the feet together. Its hips were lifted to the height the backward swing needs only
when the swing foot left the ground (DOWN -> PASSING), 26-37 px in one frame; no stretch
removes a one-frame jump, so the governor slowed the step x7.5-x16.2, a slow-motion creep
back. Now the hips rise over the first state (behaviours._back_rise). Rightwards the same
doodles were never slowed.
"""

from __future__ import annotations

import math

import pytest
import shapes

from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from doodles.services.scene import scene_for

FLIGHT_THEN_STEPS = {
    "jump": (shapes.arc_path(300, 200, 170), shapes.arc_path(500, 80, 30),
             shapes.arc_path(580, 80, 30)),
    "hop": (shapes.hat_path(300, 90, 90), shapes.arc_path(390, 80, 30),
            shapes.arc_path(470, 80, 30)),
    "leap": (shapes.arc_path(300, 80, 30), shapes.arc_path(380, 200, 170),
             shapes.arc_path(580, 80, 30)),
    "jump, tiptoe": (shapes.arc_path(300, 200, 170), shapes.arc_path(500, 70, 30, 0.25),
                     shapes.arc_path(570, 70, 35, 0.78)),
}
STEPS = ("walk", "tiptoe", "stomp")
SEAM_PX = 20.0        # the review's bar for the DOWN -> PASSING frame (37 px before)
STRETCH = 2.0         # the governor's slow-down of a step (x16.2 before)


def _performed(name: str, speed: float):
    scene = scene_for("default", "default")
    character = character_from_dict(load_character("default"), "characters/default.yaml")
    points = shapes.mirror(shapes.stroke(*FLIGHT_THEN_STEPS[name], speed_px_s=speed), 640.0)
    motions = analyze([points], scene).motions
    frames, timings = perform(motions, character, scene, 60.0, recover=True)
    return motions, frames, timings


@pytest.mark.parametrize("speed", [700.0, 1000.0])
@pytest.mark.parametrize("name", list(FLIGHT_THEN_STEPS))
def test_a_quick_step_back_after_a_landing_is_not_slowed_nor_popped(name, speed):
    motions, frames, timings = _performed(name, speed)
    kinds = [m.kind for m in motions]
    assert any(k in ("jump", "hop", "leap") for k in kinds) and any(k in STEPS for k in kinds)
    assert all(m.direction == "left" for m in motions)
    for motion, timing in zip(motions, timings):
        if motion.kind in STEPS:
            assert timing.stretch <= STRETCH, (name, speed, kinds, timing.stretch)
    if name == "jump, tiptoe":      # its steps' seams move more both ways (28 px rightwards)
        return
    seam = max((math.dist(a.joints[k], b.joints[k]) for a, b in zip(frames, frames[1:])
                if b.motion_index is not None and motions[b.motion_index].kind in STEPS
                and (a.state or "").startswith("DOWN") and (b.state or "").startswith("PASSING")
                for k in b.joints), default=0.0)
    assert 0.0 < seam <= SEAM_PX, (name, speed, seam)
