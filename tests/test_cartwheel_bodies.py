"""A cartwheel keeps every joint of every bundled character above the ground (issue 16).

wheel22's cartwheel over the hands was made for the default character's proportions: a
body whose head is longer than its arms (bobble: head 109 px, arms 66) put its head 60 px
into the ground upside down on its hands; one whose arms are twice its legs (reach: 178
against 94) bent its elbows 47-77 px through the floor; thighs put its head 6-11 px in.
Now the hips are never lower than keeps the trunk, the head's drawn circle and the
planted arms' elbows above the ground (synth/wheel.py: _trunk_floor, _kept_up), and a
hand leaving lifts as much as keeps its elbow up (_elbow_up): a body that cannot stand on
its hands turns with them just off the ground.

Measured on hand-made motions (tests/synth_helpers.motion) on flat ground, both ways, at
60 fps with the governor on; the five characters are doodles/data/characters/*.yaml.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from doodles.io.character import read_character
from doodles.motion.simulate import perform
from tests.synth_helpers import SCENE, motion

SINK_PX = 0.5            # no joint more than this under the ground in any frame
NAMES = sorted(p.stem for p in (Path(__file__).parents[1] / "doodles" / "data"
                                / "characters").glob("*.yaml"))
# both ways, a tall hat and a low one, slow and quick
CASES = [(300, 460, 220, 1.6), (700, 540, 220, 1.6), (600, 450, 120, 1.0),
         (650, 430, 200, 2.4), (520, 300, 180, 0.8)]
# The default run (issue 11: under 90 s) tries each body on one case, the one that put it
# under the ground before (b42c0c5: bobble's head 60.5 px and reach's elbow 65.3 px under
# in the quick low one, thighs' head 11.7 px in the slow tall one; default and stilts
# never went under: the quick one); .ci/run's slow run tries every body on the rest.
QUICK = {"thighs": CASES[3]}
QUICK_CASE = CASES[2]
BODY_CASES = [pytest.param(name, case, id=f"{name}-{case[0]}-{case[1]}-{case[2]}-{case[3]}",
                           marks=() if case == QUICK.get(name, QUICK_CASE) else pytest.mark.slow)
              for name in NAMES for case in CASES]


def _sink(frames) -> tuple[float, str]:
    return max((y - SCENE.ground_at(x), name) for f in frames
               for name, (x, y) in f.joints.items())


def _head_sink(frames, character) -> float:
    """How far the head's drawn circle (about the middle of its link, render/draw.py)
    goes under the ground (screen px, y down)."""
    r = character.skeleton.length("head") * float(character.drawing["head_radius_ratio"])
    worst = -1e9
    for f in frames:
        (nx, ny), (hx, hy) = f.joints["neck"], f.joints["head"]
        cx, cy = 0.5 * (nx + hx), 0.5 * (ny + hy)
        worst = max(worst, cy + r - SCENE.ground_at(cx))
    return worst


@pytest.mark.parametrize(("name", "case"), BODY_CASES)
def test_no_joint_of_any_character_goes_under_the_ground_in_a_cartwheel(name, case):
    """Every joint of every frame (the cartwheel and the recovery after it) at most
    SINK_PX under the ground, nor the head's drawn circle, for each bundled character,
    cartwheels both ways (before: bobble's head 60-61 px under, its circle 57-59, reach's
    elbows 46-66 px, thighs' head 11.7 px)."""
    character = read_character(name)
    assert len(NAMES) >= 5
    x0, x1, hat, secs = case
    frames, _ = perform([motion("cartwheel", x0, x1, hat, secs, 1)], character, SCENE,
                        60.0, recover=True)
    sink, joint = _sink(frames)
    assert sink <= SINK_PX, (name, case, joint, sink)
    assert _head_sink(frames, character) <= SINK_PX, (name, case)
