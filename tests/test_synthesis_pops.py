"""Speed that was a bug, not physics: pops where a foot in the air comes down (issue 3).

Each is checked at the drawn time (governed=False), where the speed governor cannot hide
it: before the fixes a hop's hips jumped 33 px in a frame when its free foot touched
down, a leap's hips squatted to 20 px above the ankles to reach its trailing foot and then
sprang up 55 px, and a slide's raised foot was put on the ground in one frame (109 px) by
the shuffle after it.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_synth_governor import CORPUS, _corpus

from doodles.character.skeleton import JOINT_NAMES
from doodles.motion.simulate import perform
from tests.synth_helpers import CHARACTER, GROUND_Y, SCENE, chain, joints_array, use_thesis_apex

PELVIS = JOINT_NAMES.index("pelvis")
LEAP = "tests/corpus/tuning/150_step-leap_right_0.json"      # a step, then a long leap
FAST_HOP = CORPUS + "072_hop_right_0.json"                   # a hop drawn in 0.45 s


def _rows(frames, index: int) -> np.ndarray:
    """A motion's frames and the one before it (for the step into its first)."""
    rows = [k for k, f in enumerate(frames) if f.motion_index == index]
    return np.arange(max(rows[0] - 1, 0), rows[-1] + 1)


@pytest.fixture
def thesis_apex(monkeypatch):
    """These played-too-fast corpus jumps keep the thesis's apex (config.yaml motion.jump_apex:
    com): higher, feet-clearing flights at the drawn time are faster than the seams measured."""
    use_thesis_apex(monkeypatch)


def test_the_hips_do_not_jump_when_a_hop_s_free_foot_comes_down(thesis_apex):
    motions, character, scene = _corpus(FAST_HOP)
    frames, _ = perform(motions, character, scene, governed=False)
    pelvis = joints_array(frames)[_rows(frames, 0), PELVIS]
    assert np.hypot(*(pelvis[1:] - pelvis[:-1]).T).max() < 20.0
    # both feet down by the end (at its end time: the last 60 fps frame may fall just before)
    rest, _ = perform(motions, character, scene, governed=False, recover=True)
    end = next(f for f in rest if f.motion_index is None).joints
    assert abs(end["heel_l"][1] - GROUND_Y) < 1.0 and abs(end["heel_r"][1] - GROUND_Y) < 1.0


def test_a_leap_s_hips_lean_towards_a_trailing_foot_rather_than_squat(thesis_apex):
    motions, character, scene = _corpus(LEAP)
    frames, _ = perform(motions, character, scene, governed=False)
    pelvis = joints_array(frames)[_rows(frames, 1), PELVIS]
    height = GROUND_Y - pelvis[:, 1]
    assert height.min() > 0.5 * character.skeleton.leg_length("l")
    assert np.hypot(*(pelvis[1:] - pelvis[:-1]).T).max() < 30.0


def test_a_raised_foot_comes_down_after_a_slide_it_is_not_snapped_down():
    for after in (("shuffle", 450, 390, 0, 0.4), ("slide", 450, 700, 0, 0.5)):
        moves = chain(("slide", 200, 450, 0, 0.5), after)
        frames, _ = perform(moves, CHARACTER, SCENE, governed=False)
        pts = joints_array(frames)
        steps = np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max(axis=1)
        seam = next(k for k in range(1, len(frames))
                    if frames[k].motion_index != frames[k - 1].motion_index)
        assert steps[seam - 1] < 10.0, after[0]               # no pop where they meet
        assert steps[seam - 1:].max() < 40.0, after[0]        # ... nor after: it comes down
