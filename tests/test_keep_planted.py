"""Planted feet kept within reach without throwing the hips aside (contact.keep_planted).

With the feet close together and one on its toes, the two legs' reach circles cross on the
line square to the one between the feet, far to one side of the hips: going round the
straight leg's reach to there put stress 223's backward stiff walk (after a moonwalk,
feet 7 px apart) 44 px to one side for one frame, and the governor, unable to slow away a
one-frame jump, stretched the step x25.9 (bench/synthesis_check.py's only speed failure).
"""

from __future__ import annotations

import math
from pathlib import Path

from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from doodles.services.scene import scene_for

CORPUS = Path(__file__).resolve().parent / "corpus"
STEP_PX = 40.0            # issue 16: no joint moves more than this in a 60 fps frame


def test_a_stiff_step_back_from_feet_together_keeps_its_hips_over_them():
    session = load_session(CORPUS / "stress" / "223_random-chain_left_01.json")
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character), "characters/x.yaml")
    motions = analyze(session.strokes, scene).motions
    kinds = [m.kind for m in motions]
    assert "stiff-walk" in kinds and "moonwalk" in kinds
    frames, timings = perform(motions, character, scene, 60.0, recover=True)
    stiff = kinds.index("stiff-walk")
    assert timings[stiff].stretch < 5.0, timings[stiff].stretch     # x25.9 before
    worst = max(math.dist(a.joints[k], b.joints[k])
                for a, b in zip(frames, frames[1:]) if b.motion_index == stiff for k in b.joints)
    assert worst <= STEP_PX, worst                                    # 45.5 px before
    for frame in frames:                     # the hips over the feet, never thrown aside
        if frame.motion_index == stiff:
            feet = 0.5 * (frame.joints["ankle_l"][0] + frame.joints["ankle_r"][0])
            assert abs(frame.joints["pelvis"][0] - feet) < 30.0, (frame.t, frame.state)
