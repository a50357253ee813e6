"""No knee under the ground, for every bundled character, in any move (seventh review F2).

thighs (thigh 110 px on a 23 px shin) folded its long thighs into a deep crouch with the
feet planted and the knee, bent forward, went down past its own ankle: 6.1-10.4 px under
the floor in a jump's landing and follow-through (both ways), 7.1 px in the cartwheel's
REACH crouch (tests/test_cartwheel_bodies.py), and 6.2-6.9 px in a flip's UNCURL, the
frame before its feet touched (leftwards), on main 092c21d. The hips now go up by the
least that clears every knee the leg IK bends, the feet where they were
(synth/contact.py: keep_planted's _knees_up for planted legs, clear_floor's
_free_knees_up for legs in the air).

Hand-made motions (tests/synth_helpers.motion) on flat ground, 60 fps, governor on, with
the recovery after them.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from doodles.io.character import read_character
from tests.synth_helpers import SCENE, motion, performed

SINK_PX = 0.5            # no joint more than this under the ground in any frame
NAMES = sorted(p.stem for p in (Path(__file__).parents[1] / "doodles" / "data"
                                / "characters").glob("*.yaml"))
# (kind, x0, x1, apex height, seconds, loops): the default run takes thighs' worst jump
# (10.4 px under on main) and its rightward twin; the slow run the rest, every body
JUMPS = [("jump", 700, 480, 160, 1.0, 0), ("jump", 300, 520, 160, 1.0, 0)]
MOVES = JUMPS + [("jump", 300, 420, 90, 0.7, 0), ("jump", 700, 580, 90, 0.7, 0),
                 ("leap", 300, 560, 120, 1.0, 0), ("leap", 700, 440, 120, 1.0, 0),
                 ("back-flip", 300, 500, 220, 1.4, 1), ("back-flip", 700, 500, 220, 1.4, 1),
                 ("front-flip", 300, 500, 220, 1.4, 1), ("front-flip", 700, 500, 220, 1.4, 1)]
CASES = [pytest.param(name, m, id=f"{name}-{m[0]}-{m[1]}-{m[2]}",
                      marks=() if (name, m) in {("thighs", j) for j in JUMPS}
                      else pytest.mark.slow)
         for name in NAMES for m in MOVES]


@cache
def _character(name):
    return read_character(name)


def _lowest(frames) -> tuple[float, str, str | None]:
    """The deepest any joint goes under the ground: (px, joint, state)."""
    return max((y - SCENE.ground_at(x), joint, f.state) for f in frames
               for joint, (x, y) in f.joints.items())


@pytest.mark.parametrize(("name", "move"), CASES)
def test_no_knee_goes_under_the_ground(name, move):
    """Every joint of every frame of the move and its recovery at most SINK_PX under the
    ground (main: thighs' knees 6.1-10.4 px under in every jump, 6.2-8.5 in flips)."""
    assert len(NAMES) >= 5
    frames, _ = performed([motion(*move)], _character(name), SCENE, 60.0, recover=True)
    sink, joint, state = _lowest(frames)
    assert sink <= SINK_PX, (name, move, joint, state, round(sink, 2))


def test_a_thighs_jump_crouches_with_its_knees_over_the_floor():
    """thighs' jump crouches (its feet planted, the landing and follow-through) with both
    knees above the ground all the way, and still crouches: the hips come down at least
    a fifth of the leg from standing (raised only as much as clears the knees)."""
    character = _character("thighs")
    frames, _ = performed([motion(*JUMPS[0])], character, SCENE, 60.0, recover=True)
    crouch = [f for f in frames if f.planted == ("l", "r") and f.motion == "jump"]
    assert len(crouch) > 10
    knees = max(f.joints[k][1] - SCENE.ground_at(f.joints[k][0]) + 0.0
                for f in crouch for k in ("knee_l", "knee_r"))
    assert knees <= SINK_PX, knees                   # 10.4 px under on main
    stand = SCENE.ground_at(0.0) - frames[0].joints["pelvis"][1]
    low = min(SCENE.ground_at(0.0) - f.joints["pelvis"][1] for f in crouch)
    assert stand - low >= 0.2 * character.skeleton.leg_length("r"), (stand, low)
