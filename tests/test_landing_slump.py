"""A landing's give ends where it slowed: no slump onto the fold's floor (sixth outside
review F2, issue 16).

A hop lands on one foot with the other keyed low; the hips are held up so that free foot
stays clear of the ground, and the follow-through, catching it, let that hold go over the
first third of its way: 22 px in one frame in a five-frame follow-through (tuning 073: the
fall slowed to 0.5 px a frame, then the figure squatted 16-22 px at once; 13 of 24 tuning
hop landings). Now it is let go over the whole catch (fsm.LANDING_LET_GO 1).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import shapes

from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from doodles.services.scene import scene_for

CORPUS = Path(__file__).resolve().parent / "corpus" / "tuning"
SLOWED_PX, SLUMP_PX = 2.0, 6.0      # once the fall is under 2 px a frame, no 6 px drop


def _slump(motions, frames) -> float:
    """The largest one-frame drop of the CoM after a landing's fall (from its LANDING
    state on) had slowed under SLOWED_PX a frame, within the same motion (0: none)."""
    worst = 0.0
    for i in range(len(motions)):
        own = [f for f in frames if f.motion_index == i]
        landed = next((k for k, f in enumerate(own) if f.state == "LANDING"), None)
        if landed is None:
            continue
        ys = [f.com[1] for f in own[landed - 1:]]                     # y down
        steps = [b - a for a, b in zip(ys, ys[1:])]
        slowed = next((k for k, v in enumerate(steps) if v < SLOWED_PX), None)
        if slowed is not None:
            worst = max([worst] + steps[slowed:])
    return worst


def _performed(strokes, level="default", character="default"):
    scene = scene_for(level, character)
    body = character_from_dict(load_character(character), f"characters/{character}.yaml")
    motions = analyze(strokes, scene).motions
    frames, _ = perform(motions, body, scene, 60.0, recover=True)
    return motions, frames


@pytest.mark.parametrize("name", ["073_hop_right_1", "184_hops_left_1", "181_hops_right_1"])
def test_a_corpus_hop_landing_does_not_slump(name):
    session = load_session(CORPUS / f"{name}.json")
    motions, frames = _performed(session.strokes, session.level, session.character)
    assert "hop" in [m.kind for m in motions]
    assert _slump(motions, frames) <= SLUMP_PX


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("width,height,speed", [(90, 90, 500), (140, 140, 700), (60, 70, 400)])
def test_a_drawn_hop_landing_does_not_slump(width, height, speed, way):
    points = shapes.stroke(shapes.hat_path(300, width, height), speed_px_s=speed)
    points = shapes.mirror(points, 640.0) if way == "left" else points
    motions, frames = _performed([points])
    assert [m.kind for m in motions] == ["hop"]
    assert _slump(motions, frames) <= SLUMP_PX
