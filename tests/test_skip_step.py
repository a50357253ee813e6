"""Issue 16: the skip is a hop then a step (SPEC's gesture table, the thesis's skip), and
the recovery to standing after a move goes straight to over the feet.

A skip's hop comes down on one foot where the hat ends, and the other foot then steps onto
the spike's end (before, the hop landed on the spike's end and the other foot came down
beside it: the spike was no step). After the last move of a stroke with the feet apart the
foot behind steps up beside the other; the CoM goes straight to over the foot that stays,
never past it and back (before: 3-5 px past the feet after walks, slides, stomps and
tiptoes, 11 px after a stress shuffle). After a move backwards (leftwards: the character
faces right) that step is a step backwards: the foot goes back under the body low, the knee
not thrown forwards (before: 37 px in front of the hips beyond a straight leg's).
Measured on drawn strokes analysed as the app analyses them (tests/shapes.py) and on
hand-made moves (tests/synth_helpers.chain), at 60 fps, in screen px, default character.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from doodles.pipeline import analyze
from tests.shapes import hat_path, mirror, spike_path, stroke
from tests.synth_helpers import CHARACTER, SCENE, chain, max_step, performed, sweep

LAND_PX = 3.0            # a foot lands this close to the end of the doodle it lands on
BACK_PX = 1.0            # from touch-down to standing the CoM goes back at most this far
PAST_PX = 1.0            # the recovery's CoM passes where it rests over the feet by at most
                         # this (the solver's tolerance; a sway of a pixel, not a step)
KNEE_PX = 27.0           # a step back's knee in front of the hips beyond a straight leg's:
                         # tests/test_backward_knee.py's bound for a step backwards (25)
                         # and 2 px for the hips still rising from the move's crouch while
                         # the weight comes back over the support foot (its leg leaning,
                         # they cannot be higher)


SKIPS = {                # drawn rightwards; each is mirrored for leftwards
    "small": stroke(hat_path(300, 70, 50), spike_path(370, 80, 45)),
    "wide": stroke(hat_path(300, 90, 60), spike_path(390, 110, 55)),
}


@functools.cache
def _skip(size: str, way: str):
    points = SKIPS[size] if way == "right" else mirror(SKIPS[size])
    motions = analyze([points], SCENE).motions
    frames, timings = performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    return motions, frames, timings


CASES = [(size, way) for size in SKIPS for way in ("right", "left")]


@pytest.mark.parametrize("size,way", CASES)
def test_the_skip_hops_to_the_hats_end_and_steps_onto_the_spikes_end(size, way):
    """The hop lands on one foot at the hat's end; the other foot, in the air till then,
    steps onto the spike's end (both within LAND_PX); at the drawn time, nothing faster
    than 40 px a frame."""
    motions, frames, timings = _skip(size, way)
    assert [m.kind for m in motions] == ["skip"]
    (m,) = motions
    hat_end = m.parts[0][2]
    own = [f for f in frames if f.motion_index == 0]
    landing = [f for f in own if f.state == "LAND"]
    assert landing and all(len(f.planted) == 1 for f in landing)
    (hop,) = landing[0].planted
    step = "l" if hop == "r" else "r"
    assert abs(landing[-1].joints[f"ankle_{hop}"][0] - hat_end) <= LAND_PX
    assert all(step not in f.planted for f in landing)              # it steps, from the air
    # the body it leaves: the stepping foot planted on the spike's end, the hop's where it was
    first_rest = next(f for f in frames if f.motion_index is None)
    end = own[-1]
    assert abs(end.joints[f"ankle_{step}"][0] - m.end[0]) <= LAND_PX, \
        (end.joints[f"ankle_{step}"][0], m.end[0])
    assert abs(end.joints[f"ankle_{hop}"][0] - hat_end) <= LAND_PX
    assert first_rest.planted                                      # then it recovers
    assert timings[0].stretch == 1.0 and max_step(frames) <= 40.0


@pytest.mark.parametrize("size,way", CASES)
def test_the_skip_never_springs_back(size, way):
    """From the hop's touch-down to standing the CoM goes on the way the skip goes: back
    against it at most BACK_PX in all (the step and the recovery after it included)."""
    motions, frames, _ = _skip(size, way)
    (m,) = motions
    sign = 1.0 if m.end[0] > m.start[0] else -1.0
    down = next(k for k, f in enumerate(frames) if f.state == "LAND")
    along = sign * np.array([f.com[0] for f in frames[down:]])
    assert (np.maximum.accumulate(along) - along).max() <= BACK_PX


RECOVERED = [    # hand-made moves (kind, x0, x1, height, seconds[, loops, apex x])
    ("walk", 200, 290, 30, 0.6), ("walk", 200, 320, 50, 0.7), ("walk", 200, 245, 20, 0.5),
    ("stomp", 200, 290, 30, 0.6), ("tiptoe", 200, 260, 25, 0.5),
    ("stiff-walk", 200, 290, 30, 0.6), ("slide", 200, 450, 0, 1.2),
    ("leap", 200, 420, 120, 1.2),
]


def _mirrored(spec: tuple) -> tuple:
    return (spec[0], 900 - spec[1], 900 - spec[2], *spec[3:])


def _recovery(frames):
    """The move's last frame and the recovery's frames after it."""
    first = next(k for k, f in enumerate(frames) if f.motion_index is None)
    return frames[first - 1:]


@pytest.mark.parametrize("way", ["right", "left"])
@pytest.mark.parametrize("move", RECOVERED, ids=lambda m: f"{m[0]}-{abs(m[2] - m[1])}")
def test_the_recovery_takes_the_com_straight_to_over_the_feet(move, way):
    """From where the move left it the CoM goes to over the feet and stops there (with
    the feet apart, over the foot that stays while the other steps up beside it; a leap's
    trailing foot comes down beside the lead one, so it only settles): it never passes
    where it comes to rest by more than PAST_PX and never goes back more than PAST_PX."""
    frames, _ = performed(chain(move if way == "right" else _mirrored(move)), CHARACTER,
                          SCENE, recover=True)
    seg = _recovery(frames)
    com = np.array([f.com[0] for f in seg])
    sign = 1.0 if com[-1] >= com[0] else -1.0
    along = sign * com
    assert (along - along[-1]).max() <= PAST_PX, (along - along[-1]).max()
    assert (np.maximum.accumulate(along) - along).max() <= PAST_PX


def _lead(frame, side: str) -> float:
    """How far the knee is in front of the hips beyond where a straight leg to the foot
    would put it (tests/test_backward_knee.py's measure)."""
    ahead = frame.joints[f"ankle_{side}"][0] - frame.joints["pelvis"][0]
    return frame.joints[f"knee_{side}"][0] - frame.joints["pelvis"][0] - 0.5 * max(ahead, 0.0)


# each kind at the shortest and the longest step in the default run, the two between with
# the long checks
@pytest.mark.parametrize("length,kind", sweep(
    [(length, kind) for kind in ("walk", "stomp", "tiptoe", "stiff-walk")
     for length in (40, 55, 90, 120)], lambda length, kind: length in (40, 120)))
def test_after_steps_backwards_the_recovery_step_goes_back_knee_down(kind, length):
    """Three steps backwards (leftwards), then the recovery: its stepping knee, while the
    foot is in the air, is at most KNEE_PX in front of the hips beyond a straight leg's, or
    at most 2 px farther than the move left it (a stomp ends crouched, the knee 29-31 px
    in front); the foot goes back under the body and comes down beside the other."""
    height = 25 if kind == "tiptoe" else 30
    specs = [(kind, 500 - k * length, 500 - (k + 1) * length, height, 0.6, 0,
              500 - (k + 0.5) * length) for k in range(3)]
    frames, _ = performed(chain(*specs), CHARACTER, SCENE, recover=True)
    seg = _recovery(frames)
    (stays,) = next(f.planted for f in seg[1:] if len(f.planted) == 1)
    side = "l" if stays == "r" else "r"
    air = [f for f in seg[1:] if side not in f.planted]
    assert air
    worst = max(_lead(f, side) for f in air)
    assert worst <= max(KNEE_PX, _lead(seg[0], side) + 2.0), (worst, _lead(seg[0], side))
    end = seg[-1]
    assert abs(end.joints[f"ankle_{side}"][0] - end.joints[f"ankle_{stays}"][0]) <= 1.0
