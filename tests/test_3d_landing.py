"""Issue 6's Must shows on a corpus sample in 3D (bench/landing3d.py measures them all).

Each gesture's feet land within 2 % of the leg of where its end ray meets the ground, and
the heading never turns more than 30 degrees between two frames at 60 fps. The sample:
every 23rd doodle of each split (both drawing directions, flips, leaps, random chains,
odd scribbles) and the bundled sessions but demo.yaml, whose slide after a leap ends
half a stance past the doodle's end in 2D as well (a 2D synthesis trait, measured by the
bench, not a 3D one).
"""

from __future__ import annotations

import pytest

from bench.landing3d import LANDING_LEG_RATIO, SPLITS, measure_file, session_files
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.world.camera import Camera

# corpus-wide (a sample of every split performed in 3D; ~9 s): run by .ci/run with the
# slow checks
pytestmark = pytest.mark.slow

SAMPLE = [p for split in SPLITS for p in session_files((split,))[::23 if split != "sessions"
                                                                 else 1]
          if p.name != "demo.yaml"]


@pytest.fixture(scope="module")
def character():
    return character_from_dict(load_character("default"), "characters/default.yaml")


@pytest.mark.parametrize("path", SAMPLE, ids=[f"{p.parent.name}/{p.name}" for p in SAMPLE])
def test_feet_land_on_the_end_rays_and_the_heading_never_snaps(path, character):
    got = measure_file(path, character, Camera(), 60.0)
    bad = [(round(100 * e, 2), kind, i) for e, kind, i in got["landing"]
           if e > LANDING_LEG_RATIO]
    assert not bad, bad
    assert got["heading_deg"] <= 30.0
