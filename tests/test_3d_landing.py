"""Issue 6's Must shows on a corpus sample in 3D (bench/landing3d.py measures them all).

Each gesture's feet land within 2 % of the leg of where its end ray meets the ground, the
heading never turns more than 30 degrees between two frames at 60 fps, and no joint moves
more than 2D's joint-speed limit (40 px a 60 fps frame, JOINT_BAR_LEG) in a frame: above
all while the body turns (issue 16, the eighth outside review's N5; the turn paced by the
body, doodles/world/place3d.py). The sample:
every 23rd doodle of each split (both drawing directions, flips, leaps, random chains,
odd scribbles) and the bundled sessions but demo.yaml, whose slide after a leap ends
half a stance past the doodle's end in 2D as well (a 2D synthesis trait, measured by the
bench, not a 3D one).
"""

from __future__ import annotations

import pytest

from bench.landing3d import (
    JOINT_BAR_LEG,
    LANDING_LEG_RATIO,
    SPLITS,
    measure_file,
    session_files,
)
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.world.camera import Camera

# corpus-wide (a sample of every split performed in 3D; ~9 s): run by .ci/run with the
# slow checks
pytestmark = pytest.mark.slow

SAMPLE = [p for split in SPLITS for p in session_files((split,))[::23 if split != "sessions"
                                                                 else 1]
          if p.name != "demo.yaml"]
# The odd scribble's slide pushes a foot over the bar in 2D too, with the heading held
# (a 2D synthesis trait, not the 3D turn's): only its turning frames are held to it here.
FAST_IN_2D = ("253_odd-scribble_1.json",)


@pytest.fixture(scope="module")
def character():
    return character_from_dict(load_character("default"), "characters/default.yaml")


@pytest.mark.parametrize("path", SAMPLE, ids=[f"{p.parent.name}/{p.name}" for p in SAMPLE])
def test_feet_land_on_the_end_rays_and_nothing_snaps(path, character):
    got = measure_file(path, character, Camera(), 60.0)
    bad = [(round(100 * e, 2), kind, i) for e, kind, i in got["landing"]
           if e > LANDING_LEG_RATIO]
    assert not bad, bad
    assert got["heading_deg"] <= 30.0
    assert got["turn_joint_leg"] <= JOINT_BAR_LEG       # the sweep plus its own move
    if path.name not in FAST_IN_2D:
        assert got["joint_leg"] <= JOINT_BAR_LEG
