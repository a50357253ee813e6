"""Issue 16: a landing keeps going the way it flew, slows down and stops; it never stops
dead and springs back against the travel (thesis A.1 LANDING keeps the ground-contact
velocity and absorbs it; Figure A.6: it ends at rest).

Measured on drawn strokes (tests/shapes.py), analysed as the app analyses them, each drawn
rightwards and mirrored leftwards, performed with the recovery to standing after the
stroke. Before the fix a jump went 18.1 -> 1.4 px a frame at touch-down and then back at
3.6; a jump leftwards recoiled 24 px; a flip's landing crouch threw the CoM 35 px past the
feet and pulled it back as it stood up (bench/landing_check.py prints these figures).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from bench.landing_check import touchdown_states
from doodles.motion.synth.registry import default_controllers
from doodles.pipeline import analyze
from tests import synth_helpers
from tests.shapes import arc_path, hat_path, loop_path, mirror, spike_path, stroke
from tests.synth_helpers import CHARACTER, SCENE, max_step, touchdown_and_rest

BACK_PX = 1.0            # the CoM goes back against the travel at most this far in all ...
BACK_FRAME_PX = 0.3      # ... and at most this fast (px per 60 fps frame)
PELVIS_BACK_PX = 10.0    # the hips, sitting back into the crouch as the trunk pitches forward
                         # or rising from it over the feet, this far (they sprang back 20-30)
KEPT = 0.6               # the first two frames on the ground keep this share of the speed
SPEED_UP_PX = 0.75       # after touch-down the CoM never speeds up by more than this a frame
REST_PX = 0.5            # ... and moves less than this a frame by the end of the motion
STEP_PX = 40.0


STROKES = {              # drawn rightwards; each is mirrored for leftwards
    "jump": stroke(arc_path(300, 200, 150)),
    "long jump": stroke(arc_path(300, 300, 220)),
    "leap": stroke(arc_path(300, 80, 30), arc_path(380, 220, 150)),
    "hop": stroke(hat_path(300, 120, 100)),
    "jump-stomp": stroke(spike_path(300, 160, 170)),
    "up-loop": stroke(loop_path(300, 1, 80, 200, down=False)),
    "down-loop": stroke(loop_path(300, 1, 75, 200, down=True)),
    "skip": stroke(hat_path(300, 70, 50), spike_path(370, 80, 45)),
}
# (the cartwheel does not fly: it goes over on its hands and steps down off them, one foot
# then the other, synth/wheel.py; tests/test_cartwheel_hands.py)
AIRBORNE = ("jump", "leap", "hop", "jump-stomp", "front-flip", "back-flip", "skip")


TOUCHDOWN = touchdown_states()    # kind -> the state its flight touches down into
# moves whose landing runs on into a step (a swing_arc state after the flight: the skip, a
# hop then a step onto the spike's end): the CoM comes to rest at the step's end
STEP_AFTER = frozenset(spec.motion for spec in default_controllers().values()
                       if any(dict(st.behaviours).get("flight") is not None
                              for st in spec.states)
                       and any("swing_arc" in dict(st.behaviours) for st in spec.states))


@functools.cache
def drawn(name: str, way: str):
    """STROKES[name] drawn `way` (leftwards: mirrored), analysed as the app does and
    performed at 60 fps with its recoveries: (motions, frames, timings). Shared by the
    landing, take-off, give and skate tests, so a test run synthesises each stroke once
    (synth_helpers.performed: in other processes too)."""
    points = STROKES[name] if way == "right" else mirror(STROKES[name])
    motions = analyze([points], SCENE).motions
    frames, timings = synth_helpers.performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    return motions, frames, timings


def _landings(name: str, way: str):
    """Each airborne move of the stroke: (motion, frames from the last one in the air to
    the end of the move and of the recovery after it), and all frames."""
    motions, frames, _ = drawn(name, way)
    out = []
    for i, m in enumerate(motions):
        if m.kind not in TOUCHDOWN:
            continue
        k, end = touchdown_and_rest(frames, i, TOUCHDOWN[m.kind])
        last = max(j for j, f in enumerate(frames) if f.motion_index == i)
        out.append((m, frames[k - 2:end + 1], last - (k - 2)))
    return out, frames


CASES = [(name, way) for name in STROKES for way in ("right", "left")]


@pytest.fixture(scope="module")
def performed():
    return {(name, way): _landings(name, way) for name, way in CASES}


def test_every_airborne_move_is_drawn_both_ways(performed):
    """The strokes make every airborne move of the table, in both directions."""
    made = {(m.kind, "right" if m.end[0] > m.start[0] else "left")
            for landings, _ in performed.values() for m, _, _ in landings}
    assert made >= {(kind, way) for kind in AIRBORNE for way in ("right", "left")}


def _along(frames, m, joint: str | None = None) -> np.ndarray:
    sign = 1.0 if m.end[0] > m.start[0] else -1.0
    return sign * np.array([f.com[0] if joint is None else f.joints[joint][0] for f in frames])


@pytest.mark.parametrize("name,way", CASES)
def test_a_landing_goes_on_and_never_springs_back(performed, name, way):
    """From touch-down to standing the CoM never goes back against the travel (at most
    BACK_PX in all, BACK_FRAME_PX a frame), nor do the hips by more than PELVIS_BACK_PX."""
    landings, _ = performed[(name, way)]
    assert landings
    for m, frames, _ in landings:
        com = _along(frames, m)[1:]
        back = np.maximum.accumulate(com) - com
        assert back.max() <= BACK_PX, f"{m.kind} {way}: CoM back {back.max():.1f} px"
        assert -np.diff(com).min() <= BACK_FRAME_PX
        pelvis = _along(frames, m, "pelvis")[1:]
        assert (np.maximum.accumulate(pelvis) - pelvis).max() <= PELVIS_BACK_PX


@pytest.mark.parametrize("name,way", CASES)
def test_a_landing_keeps_its_speed_then_slows_to_rest(performed, name, way):
    """The first two frames on the ground keep KEPT of the speed the CoM flew at; then it
    slows (never faster by more than SPEED_UP_PX a frame) and is at rest over the feet by
    the end of the move (before: 18 px a frame to 1.4 in one frame). A skip's landing runs
    on into its step (STEP_AFTER): its CoM goes on a step's length (40-50 px) and comes to
    rest at the step's end, where the recovery takes over (the step from its last frame,
    the tail of the ease, is 0.6-0.7 px; from the next it is under REST_PX)."""
    landings, _ = performed[(name, way)]
    for m, frames, last in landings:
        v = np.diff(_along(frames, m))          # v[0]: the last frame in the air
        if v[0] > 1.0:
            assert v[1] >= KEPT * v[0] and v[2] >= KEPT * v[0], f"{m.kind} {way}: {v[:3]}"
        assert np.diff(v[1:last]).max() <= SPEED_UP_PX, f"{m.kind} {way}: speeds up"
        assert abs(v[last if m.kind in STEP_AFTER else last - 1]) <= REST_PX


@pytest.mark.parametrize("name,way", CASES)
def test_landing_feet_where_drawn_and_no_joint_too_fast(performed, name, way):
    """What must hold with it: the feet land on the drawn end (both feet, or the one
    down first, within 2 px) and no joint moves more than 40 px in a 60 fps frame."""
    landings, frames = performed[(name, way)]
    assert max_step(frames) <= STEP_PX
    for m, seg, last in landings:
        end = seg[last]
        feet = [end.joints[f"ankle_{s}"][0] for s in ("l", "r")]
        assert min(abs(x - m.end[0]) for x in feet) <= 2.0
