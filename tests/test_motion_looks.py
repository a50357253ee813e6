"""Issue 16, the moves still flawed: each is measured on hand-made Motions, both ways.

The foot-skate ratio (bench/synthesis_check.py: a heel or toe below 5 cm moving faster
than 0.5 m/s along the ground, at leg = 90 cm) is 0 for every move, drawn rightwards and
leftwards, recoveries and seams included; the other checks of the bench hold on them too.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.synthesis_check import check_frames  # noqa: E402
from tests.synth_helpers import CHARACTER, SCENE, chain, performed, sweep  # noqa: E402

MIRROR_X = 1000.0            # a rightwards chain mirrored about x = 500 goes leftwards

MOVES = {
    "walk": (("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6)),
    "tiptoe": (("tiptoe", 200, 260, 25, 0.5, 0, 215), ("tiptoe", 260, 320, 25, 0.5, 0, 275)),
    "stomp": (("stomp", 200, 280, 40, 0.6, 0, 265), ("stomp", 280, 360, 40, 0.6, 0, 345)),
    "stiff-walk": (("stiff-walk", 200, 290, 30, 0.6), ("stiff-walk", 290, 380, 30, 0.6)),
    "jump": (("jump", 300, 460, 120, 0.9),),
    "jump-stomp": (("jump-stomp", 300, 420, 200, 0.9),),
    "hop": (("hop", 300, 380, 60, 0.8), ("hop", 380, 460, 60, 0.8)),
    "leap": (("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6)),
    "slide": (("walk", 200, 290, 30, 0.6), ("slide", 290, 520, 0, 1.2)),
    "shuffle": (("shuffle", 300, 360, 0, 0.6), ("shuffle", 360, 420, 0, 0.6)),
    "front-flip": (("front-flip", 300, 520, 220, 2.0, 1),),
    "back-flip": (("back-flip", 300, 520, 240, 2.4, 1),),
    "double-back-flip": (("back-flip", 300, 560, 260, 3.0, 2),),
}


def _mirrored(spec: tuple) -> tuple:
    out = list(spec)
    out[1], out[2] = MIRROR_X - spec[1], MIRROR_X - spec[2]
    if len(spec) > 6:
        out[6] = MIRROR_X - spec[6]
    return tuple(out)


def moves(name: str, direction: str):
    specs = MOVES[name]
    return chain(*(specs if direction == "right" else [_mirrored(s) for s in specs]))


def checked(name: str, direction: str):
    motions = moves(name, direction)
    frames, timings = performed(motions, CHARACTER, SCENE, recover=True)
    return check_frames(f"{name} {direction}", motions, frames, SCENE, CHARACTER, 60.0,
                        timings), frames


@pytest.mark.parametrize("direction", ["right", "left"])
@pytest.mark.parametrize("name", sorted(MOVES))
def test_no_foot_skates_and_the_bench_checks_hold(name, direction):
    res, _ = checked(name, direction)
    assert res.skate_of > 0
    assert res.skate_frames == 0, "\n".join(res.skate_worst)
    for check in ("sink", "bones", "finite", "speed", "rest", "seams", "landing"):
        assert not res.failures[check], "\n".join(res.failures[check])


FLIPS = [("front-flip", 300, 520, 220, 2.0, 1), ("front-flip", 700, 480, 220, 2.0, 1),
         ("back-flip", 300, 520, 240, 2.4, 1), ("back-flip", 700, 480, 240, 2.4, 1),
         ("back-flip", 300, 560, 260, 3.0, 2)]


def _flip_frames(spec):
    from tests.synth_helpers import motion, run_once
    return [f for f in run_once([motion(*spec)]) if f.motion_index == 0]


def _lean_deg(frame) -> float:
    """The trunk's lean from upright, + towards the way the character faces (+x)."""
    (px, py), (nx, ny) = frame.joints["pelvis"], frame.joints["neck"]
    return math.degrees(math.atan2(nx - px, py - ny))


@pytest.mark.parametrize("spec", FLIPS)
def test_the_spin_is_a_tucked_ball(spec):
    """Thesis A.2: the spin is done tucked. Mid-spin no tip (head, hands, toes) is farther
    than 0.58 of a leg from the CoM (0.63-0.71 before: the tuck swung open mid-spin and
    its keyframe was a jackknife)."""
    spin = [f for f in _flip_frames(spec) if f.state.startswith("SPIN")]
    leg = CHARACTER.skeleton.leg_length("l")
    middle = spin[len(spin) // 4: 3 * len(spin) // 4]
    assert middle
    for f in middle:
        assert max(math.dist(f.joints[j], f.com) for j in ("head", "hand_l", "hand_r", "toe_l",
                                                           "toe_r")) <= 0.58 * leg, f.t


@pytest.mark.parametrize("spec", [s for s in FLIPS if s[0] == "back-flip"][:2])
def test_the_back_flip_is_a_back_tuck(spec):
    """Not the front flip's diving crouch (trunk 44 degrees forward): it sits back with
    the chest up (under 20 degrees), and swings its arms up over its head (the hands at
    least 40 px above the head as it leaves the ground; 13 px before, reaching forward)."""
    frames = _flip_frames(spec)
    crouch = [f for f in frames if f.state.startswith("CROUCH")][-1]
    launch = [f for f in frames if f.state.startswith("LAUNCH")][-1]
    front = [f for f in _flip_frames(FLIPS[0]) if f.state.startswith("CROUCH")][-1]
    assert _lean_deg(crouch) < 20.0 < _lean_deg(front)
    assert crouch.joints["hand_l"][0] < crouch.joints["neck"][0]      # arms swung back
    for side in ("l", "r"):
        assert launch.joints[f"hand_{side}"][1] <= launch.joints["head"][1] - 40.0


def _after_footfall(kind: str, index: int = 1, window_s: float = 0.3) -> list[float]:
    """The hips' heights from the moment step `index`'s swing foot lands, for window_s."""
    from tests.synth_helpers import GROUND_Y, run_once
    steps = chain((kind, 200, 280, 40, 0.6, 0, 265), (kind, 280, 360, 40, 0.6, 0, 345),
                  (kind, 360, 440, 40, 0.6, 0, 425))
    frames = run_once(steps)
    passing = next(f for f in frames if f.motion_index == index
                   and f.state.startswith("PASSING"))
    (support,) = passing.planted
    swing = "l" if support == "r" else "r"
    k = next(k for k, f in enumerate(frames) if f.motion_index == index
             and f.t > passing.t and swing in f.planted)
    return [GROUND_Y - f.joints["pelvis"][1] for f in frames[k:]
            if f.t <= frames[k].t + window_s]


def test_a_stomp_is_heavy():
    """The body drops into each footfall and holds there a moment (it rose straight away
    before, like the walk's): after the foot lands the hips go down 8 px or more, and stay
    within 3 px of their lowest for 4 frames or more (1/15 s) before they rise again."""
    for kind, heavy in (("stomp", True), ("walk", False)):
        ys = _after_footfall(kind)
        low = min(ys)
        drop = ys[0] - low
        held = sum(1 for y in ys if y <= low + 3.0)
        assert (drop >= 8.0 and held >= 4) == heavy, (kind, drop, held)


def test_a_jump_stomp_is_angry():
    """Thesis Figure 6.3: it lands with the arms driven down and forward (the hands 50 px
    or more below the shoulders, in front of them; the jump's are up at them), the feet
    flat on the ground, the body slammed low (the hips under 88 px, 93 before)."""
    from tests.synth_helpers import GROUND_Y, motion, run_once
    frames = [f for f in run_once([motion("jump-stomp", 300, 420, 200, 0.9)])
              if f.motion_index == 0]
    landing = [f for f in frames if f.state.startswith("LANDING")]
    down = landing[0]
    for side in ("l", "r"):
        hand = down.joints[f"hand_{side}"]
        assert hand[1] >= down.joints["neck"][1] + 50.0 and hand[0] > down.joints["neck"][0]
        for p in ("heel", "toe"):
            assert abs(down.joints[f"{p}_{side}"][1] - GROUND_Y) <= 1.0
    assert min(GROUND_Y - f.joints["pelvis"][1] for f in landing) <= 88.0
    jump = [f for f in run_once([motion("jump", 300, 420, 200, 0.9)])
            if f.state.startswith("LANDING")]
    assert jump[0].joints["hand_l"][1] < jump[0].joints["neck"][1] + 50.0    # not the jump's


def test_a_jump_stomp_punches_down_not_out():
    """Coming down the fists go from the chest straight down into the slam (sixth outside
    review F5: from the chest, the elbow straightening as the upper arm went down swung
    them out to horizontal, 78-82 px ahead of the hips, a "superman" arm, before they
    drove down). The descent's key pulls the elbows in by the ribs with the forearms still
    bent, and the landing drives them down: in DESCENT the hands are never more than
    70 px ahead of the hips (81 before), and at touch-down they are still down in front
    (test_a_jump_stomp_is_angry)."""
    from tests.synth_helpers import motion, run
    frames = [f for f in run([motion("jump-stomp", 300, 420, 200, 0.9)])
              if f.motion_index == 0 and f.state.startswith("DESCENT")]
    lead = max(max(f.joints["hand_l"][0], f.joints["hand_r"][0]) - f.joints["pelvis"][0]
               for f in frames)
    assert lead <= 70.0, lead


def _run_moves(name: str, direction: str):
    return performed(moves(name, direction), CHARACTER, SCENE)[0]


@pytest.mark.parametrize("direction", ["right", "left"])
def test_walking_backwards_looks_backwards(direction):
    """The character faces right, so walking leftwards is walking backwards (issue 16: it
    was the forward cycle reversed): the trunk leans into the travel (weight back) and
    the foot reaching back lands toe first; forwards it lands heel first."""
    frames = [f for f in _run_moves("walk", direction) if f.motion_index == 1]
    sign = 1.0 if direction == "right" else -1.0
    leans = [_lean_deg(f) for f in frames]
    assert sign * sum(leans) / len(leans) > 1.0
    contact = [f for f in frames if f.state.startswith("CONTACT")]
    side = "l" if contact[0].state.endswith("LEFT") else "r"
    before = contact[len(contact) // 2]          # coming down, before it touches
    heel_up = before.joints[f"toe_{side}"][1] - before.joints[f"heel_{side}"][1]  # screen y
    assert (heel_up > 3.0) if direction == "left" else (heel_up < -3.0)


@pytest.mark.parametrize("direction", ["right", "left"])
def test_sliding_backwards_sits_back(direction):
    """Sliding leftwards (backwards) the trunk leans into the travel and the free leg is
    raised in front; forwards it leans into the travel with the leg raised behind."""
    frames = [f for f in _run_moves("slide", direction) if f.motion_index == 1
              and f.state.startswith("GLIDE")]
    sign = 1.0 if direction == "right" else -1.0
    f = frames[len(frames) // 2]
    assert sign * _lean_deg(f) > 5.0
    (support,) = f.planted
    free = "l" if support == "r" else "r"
    assert sign * (f.joints[f"ankle_{free}"][0] - f.joints[f"ankle_{support}"][0]) < -20.0


@pytest.mark.parametrize("spec", [("back-flip", 700, 480, 240, 2.4, 1),
                                  ("front-flip", 700, 480, 220, 2.0, 1)])
def test_a_backwards_flip_lands_without_lurching_forward(spec):
    """Landing while travelling backwards the trunk settles back over the heels: it never
    pitches further forward during the landing (the forward landing crouch, reused, threw
    it 30-40 degrees forward against the travel) and is at most 16 degrees forward."""
    leans = [_lean_deg(f) for f in _flip_frames(spec) if f.state.startswith("LANDING")]
    assert max(leans) <= 16.0
    assert all(b <= a + 0.5 for a, b in zip(leans, leans[1:]))
    forward = [f for f in _flip_frames(FLIPS[0]) if f.state.startswith("LANDING")]
    assert max(_lean_deg(f) for f in forward) > 25.0


@pytest.mark.parametrize("direction", ["right", "left"])
def test_a_leap_s_trailing_foot_trails_either_way(direction):
    """The foot down first lands on the end and the other is behind it in the travel,
    then comes down beside it (leftwards the character faces right and leaps backwards:
    the trailing foot was thrown 130 px past the end, in front of the travel)."""
    frames = [f for f in _run_moves("leap", direction) if f.motion_index == 1]
    end = moves("leap", direction)[1].end[0]
    down = next(f for f in frames if f.state.startswith("LANDING"))
    (lead,) = down.planted
    trail = "l" if lead == "r" else "r"
    sign = 1.0 if direction == "right" else -1.0
    assert abs(down.joints[f"ankle_{lead}"][0] - end) <= 2.0
    assert sign * (down.joints[f"ankle_{trail}"][0] - end) < -30.0
    assert abs(frames[-1].joints[f"ankle_{trail}"][0] - end) <= 2.0


# every kind to 1163 in the default run; to 1037 with the long checks
@pytest.mark.parametrize("x1,kind", sweep(
    [(x1, kind) for kind in ("walk", "tiptoe", "stomp", "stiff-walk") for x1 in (1163.0, 1037.0)],
    lambda x1, kind: x1 == 1163.0))
def test_a_flat_slow_step_lifts_its_foot(kind, x1):
    """A step drawn nearly flat and slowly, either way (tests/corpus/stress 094: a 127 px
    backward walk over 3.5 s with its apex at the ground) still lifts the swing foot: its
    lowest point clears 5 cm at leg = 90 cm (the swing toe dragged 3.5 px a frame along
    the ground), no planted foot moves, and no foot skates."""
    from tests.synth_helpers import GROUND_Y, motion
    motions = [motion(kind, 1100.0, x1, 0.0, 3.5)]
    frames, timings = performed(motions, CHARACTER, SCENE, recover=True)
    res = check_frames(f"flat {kind}", motions, frames, SCENE, CHARACTER, 60.0, timings)
    assert res.skate_frames == 0, "\n".join(res.skate_worst)
    for check in ("planted", "sink", "bones", "speed", "rest"):
        assert not res.failures[check], "\n".join(res.failures[check])
    swing = "l" if frames[0].state.endswith("RIGHT") else "r"
    lowest = max(min(GROUND_Y - f.joints[f"heel_{swing}"][1],
                     GROUND_Y - f.joints[f"toe_{swing}"][1])
                 for f in frames if f.motion_index == 0)
    assert lowest >= 5.0 * CHARACTER.skeleton.leg_length(swing) / 90.0


@pytest.mark.parametrize("name", ["120_tiptoes_right_0", "121_tiptoes_right_1"])
def test_a_tiptoe_chain_never_stands_still_while_the_pen_moves(name):
    """A tiptoe's DOWN after a tiptoe (the double support, feet a step apart) had the hips
    at the legs' reach and the arms keyed exactly as the step before left them: nothing
    moved for 7-10 frames of every step (tests/corpus/tuning), 0.75 s in a 3.5 s step
    (stress 120). The hands float on (keyframes.yaml tiptoe_down): no 0.1 s of a motion
    in which no joint moves synthesis_check's FROZEN_PX a frame."""
    from bench.synthesis_check import FROZEN_PX
    from doodles.character.skeleton import JOINT_NAMES
    from doodles.io.session import load_session
    from doodles.pipeline import analyze
    session = load_session(f"tests/corpus/tuning/{name}.json")
    motions = analyze(session.strokes, SCENE).motions
    assert [m.kind for m in motions] == ["tiptoe"] * len(motions) and len(motions) >= 2
    frames, _ = performed(motions, CHARACTER, SCENE, 60.0)
    pts = [[f.joints[n] for n in JOINT_NAMES] for f in frames]
    still = run = 0
    for k in range(1, len(frames)):
        moved = max(math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(pts[k], pts[k - 1]))
        run = run + 1 if moved < FROZEN_PX and frames[k].motion_index >= 0 else 0
        still = max(still, run)
    assert still < 6, still
