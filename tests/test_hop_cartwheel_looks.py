"""Issue 16, an outside review watched frame by frame: the hop's landing snapped, and a
low cartwheel swept a foot along the ground.

The hop: drawn in 0.45 s (tuning 072) its free foot came down from tucked behind to beside
the other at 19, 36 and 38 px a frame in FOLLOWTHROUGH's three frames: it was still 80 px
behind and 40 px up when the landing ended. Now the free knee swings forward on the way
down, the foot lands near under the hips, held clear of the ground in the crouch, and
only steps down (keyframes.yaml hop_coming_down, hop_landing and the backward ones). Measured
here: the free foot's largest move in a 60 fps frame as it comes down after the landing
(into FOLLOWTHROUGH, through it and onto the ground), as a share of the leg.

The cartwheel: with its hat under about 170 px (the default character's; the star's
radius is 148 px) a feet-first wheel turned with its CoM at the hat's top, so a foot swept
the ground for 3-16 frames in WHEEL and OPEN (every bundled character, both ways). Counted
here as bench/synthesis_check.py counts foot skate: frames in which a heel or toe below
5 cm moves along the ground faster than 0.5 m/s, at the character's scale (leg = 90 cm).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from bench.synthesis_check import check_frames
from doodles.character.model import character_from_dict
from doodles.io.character import load_character
from doodles.io.session import load_session
from doodles.motion.simulate import perform
from doodles.pipeline import analyze
from doodles.places import DATA_DIR
from doodles.services.scene import scene_for
from tests.synth_helpers import CHARACTER, GROUND_Y, SCENE, motion

FPS = 60.0
FOOT = ("ankle", "heel", "toe")
LEG = CHARACTER.skeleton.leg_length("l")
HOPS = ((40, 60), (60, 120), (100, 120), (150, 200))   # (hat height, width) px
# the free foot's largest move a frame as it comes down, as a share of the leg, by the
# time the hop took to draw (before: 0.25-0.34 at 0.45 s, 0.19-0.28 at 0.7 s, 0.19-0.22
# at 1 s rightwards, 0.17-0.20, 0.11-0.13 and 0.08-0.10 leftwards; now 0.12-0.20,
# 0.09-0.12 and 0.06-0.10 both ways)
FREE_STEP_LEG = {0.45: 0.22, 0.7: 0.15, 1.0: 0.125}
CHARACTERS = sorted(p.stem for p in (DATA_DIR / "characters").glob("*.yaml"))
# the default character in the default run; the others in .ci/run's slow run (each sweep
# takes 2-4 s, and the default run stays under 90 s: issue 11)
BY_CHARACTER = [name if name == "default" else pytest.param(name, marks=pytest.mark.slow)
                for name in CHARACTERS]


def _character(name: str):
    return character_from_dict(load_character(name), f"characters/{name}.yaml")


def free_foot_steps(frames) -> list[float]:
    """The moves (px) a frame of the hop's free foot as it comes down to the ground after
    the landing: into FOLLOWTHROUGH, through it and onto the ground."""
    steps = []
    for before, now in zip(frames, frames[1:]):
        if "FOLLOWTHROUGH" not in (before.state, now.state) or before.motion != "hop":
            continue
        for side in ("l", "r"):
            if side in before.planted:
                continue
            steps.append(max(float(np.hypot(now.joints[f"{j}_{side}"][0]
                                            - before.joints[f"{j}_{side}"][0],
                                            now.joints[f"{j}_{side}"][1]
                                            - before.joints[f"{j}_{side}"][1]))
                             for j in FOOT))
    return steps


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("duration", sorted(FREE_STEP_LEG))
def test_a_hops_free_foot_comes_down_without_a_snap(way, duration):
    """Every size of hop, each way: after the landing the free foot comes down to beside
    the other no faster than FREE_STEP_LEG of the leg a frame, never skating, the body's
    checks (landing, sinking, bones, speed, rest) all passing."""
    sign = 1.0 if way == "right" else -1.0
    for height, width in HOPS:
        m = motion("hop", 400, 400 + sign * width, height, duration)
        frames, timings = perform([m], CHARACTER, SCENE, FPS, recover=True)
        steps = free_foot_steps(frames)
        assert len(steps) >= 2, (height, width)
        assert max(steps) <= FREE_STEP_LEG[duration] * LEG, (height, width, max(steps))
        res = check_frames("hop", [m], frames, SCENE, CHARACTER, FPS, timings)
        assert res.skate_frames == 0, (height, width, res.skate_worst)
        assert not any(res.failures.values()), (height, width, dict(res.failures))


def test_the_reviewed_hop_lands_softly_at_its_drawn_time():
    """Tuning 072, the hop the reviewer watched (drawn rightwards in 0.46 s): its free foot
    came down at 38 px a frame and the governor slowed the hop x1.19 for it; now at most
    20 px a frame, at the drawn time, no foot skating."""
    session = load_session("tests/corpus/tuning/072_hop_right_0.json")
    scene = scene_for(session.level, session.character)
    motions = analyze(session.strokes, scene).motions
    assert [m.kind for m in motions] == ["hop"]
    frames, timings = perform(motions, CHARACTER, scene, FPS, recover=True)
    assert max(free_foot_steps(frames)) <= 20.0
    assert timings[0].stretch == 1.0
    assert check_frames("072", motions, frames, scene, CHARACTER, FPS, timings).skate_frames == 0


def _cartwheel_skate(character, x0: float, x1: float, hat: float, loop_centre: bool) -> int:
    m = motion("cartwheel", x0, x1, hat, 1.0, loops=1)
    if loop_centre:            # as the analyser gives it: its little loop's middle
        m = dataclasses.replace(m, centre=(x0 + np.sign(x1 - x0) * 21.0, GROUND_Y - 36.0))
    frames, timings = perform([m], character, SCENE, FPS, recover=True)
    assert any(f.state == "WHEEL" for f in frames)
    return check_frames("cartwheel", [m], frames, SCENE, character, FPS, timings).skate_frames


@pytest.mark.parametrize("name", BY_CHARACTER)
def test_a_low_cartwheel_never_sweeps_a_foot_along_the_ground(name):
    """Every bundled character, each way, hats from 100 to 200 px (the cheat sheet's card is
    120): no frame of a foot below 5 cm moving along the ground over 0.5 m/s."""
    character = _character(name)
    swept = {(hat, x0, x1): _cartwheel_skate(character, x0, x1, hat, False)
             for hat in (100, 130, 160, 200) for x0, x1 in ((300, 450), (600, 450))}
    assert swept == {k: 0 for k in swept}


@pytest.mark.parametrize("name", BY_CHARACTER)
def test_a_drawn_cartwheel_never_sweeps_a_foot_along_the_ground(name):
    """Drawn, a cartwheel spins around its little loop's centre lifted clear of the ground
    (planning.flight_apex): whatever the hat, no foot sweeps the ground."""
    character = _character(name)
    swept = {(hat, x0, x1): _cartwheel_skate(character, x0, x1, hat, True)
             for hat in (100, 160) for x0, x1 in ((300, 450), (600, 450))}
    assert swept == {k: 0 for k in swept}


def test_a_push_off_foot_peels_off_about_its_toe():
    """The foot that pushes off last leaves the ground about its lower point, the toe,
    held over where it stood while the heel rises (a real foot peels off so): pivoting
    about its ankle, the bobble character's toe went 0.8 px along the ground as it rose
    1.6 px (0.64 m/s, wheel21; the slow run's sweep above found it, hat 160 leftwards).
    Here, in the default run, that one case: no skating frame, the toe moving along the
    ground at most the skate rule's speed while it is in the 5 cm band."""
    character = _character("bobble")
    m = motion("cartwheel", 600, 450, 160, 1.0, loops=1)
    frames, timings = perform([m], character, SCENE, FPS, recover=True)
    res = check_frames("cartwheel", [m], frames, SCENE, character, FPS, timings)
    assert res.skate_frames == 0, res.skate_worst
    px_cm = character.skeleton.leg_length("l") / 90.0          # leg = 90 cm
    band, fastest = 5.0 * px_cm, 0.0
    for a, b in zip(frames, frames[1:]):
        for side in "lr":
            low = max(GROUND_Y - a.joints[f"toe_{side}"][1], GROUND_Y - b.joints[f"toe_{side}"][1])
            if low < band:
                fastest = max(fastest, abs(b.joints[f"toe_{side}"][0] - a.joints[f"toe_{side}"][0]))
    assert fastest * FPS / (100.0 * px_cm) <= 0.5, fastest
