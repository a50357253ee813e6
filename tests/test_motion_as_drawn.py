"""Issue 16: the moves look as drawn (each fix measured on hand-made Motions)."""

from __future__ import annotations

import dataclasses
import math

import pytest

from doodles.config import default_config
from doodles.motion.simulate import frame_of, rest_body
from doodles.motion.synth import planning
from doodles.motion.synth.registry import default_controllers
from doodles.motion.timeline import Shown
from tests.synth_helpers import (
    CHARACTER,
    GROUND_Y,
    SCENE,
    chain,
    knee_bend_deg,
    max_step,
    motion,
    performed,
    run,
    run_once,
    sweep,
)

STAND = default_controllers()["walk"].keyframes["stand"]


def _top(frames, index: int = 0):
    """The frame where the CoM peaks during motion `index` (screen y: smallest)."""
    rows = [f for f in frames if f.motion_index == index]
    return min(rows, key=lambda f: f.com[1])


def _lowest(frame) -> float:
    return max(p[1] for p in frame.joints.values())


@pytest.mark.parametrize("kind,x0,x1,height", [
    ("jump", 300, 460, 100), ("jump", 460, 300, 100), ("jump", 300, 500, 160),
    ("jump", 300, 420, 240), ("leap", 300, 520, 150), ("hop", 300, 360, 60),
    ("jump-stomp", 300, 420, 200)])
def test_the_feet_clear_the_drawn_apex(kind, x0, x1, height):
    """At the top of the jump the body's lowest point is at the drawn apex (within 3 px).
    The top is read at 240 frames a second: at 60 the frame nearest the CoM's peak can be
    most of a frame after it when the rise is much steeper than the fall, and a jump-stomp's
    legs tuck 4-6 px a frame there (bench/synthesis_check.py reads it by fitting the
    flight's two half-parabolae instead)."""
    m = motion(kind, x0, x1, height, 0.9)
    top = _top(run_once([m], fps=240.0))
    assert abs(_lowest(top) - (GROUND_Y - height)) <= 3.0


@pytest.mark.parametrize("x0,x1,secs", [(300, 420, 0.5), (300, 420, 0.8), (300, 460, 0.9),
                                         (300, 420, 1.0), (600, 480, 0.5), (600, 440, 0.9)])
def test_a_jump_drawn_at_a_child_s_speed_plays_at_it(x0, x1, secs):
    """A 100 px arc drawn in 0.5-1 s plays in its drawn time, its flight peaking about
    midway. Forwards it was slowed x1.1-x1.35 (a reviewer's x2.2): the wind-up carries the
    CoM 55 px ahead of the feet, so peaking at the apex's own x put the peak at a quarter
    of the flight, the hips rising 40 px in a frame."""
    frames, timings = performed([motion("jump", x0, x1, 100, secs)], CHARACTER, SCENE)
    assert timings[0].stretch == 1.0
    air = [j for j, f in enumerate(frames) if f.state in ("ASCENT", "DESCENT")]
    top = min(air, key=lambda j: frames[j].com[1])
    assert 0.35 <= (top - air[0]) / (air[-1] - air[0]) <= 0.65


def test_a_higher_arc_is_a_higher_jump():
    """Every apex between the jump threshold and the standing CoM height no longer
    gives the same small hop: 100 px and 140 px arcs lift the feet 100 and 140 px."""
    lows = [_lowest(_top(run_once([motion("jump", 300, 460, h, 0.9)]))) for h in (100, 140)]
    assert lows[0] - lows[1] == pytest.approx(40.0, abs=4.0)


def test_thesis_mode_puts_the_com_at_the_apex(monkeypatch):
    """config.yaml motion.jump_apex: com is the thesis's reading (A.1): the CoM peaks there."""
    base = default_config()
    com_mode = dataclasses.replace(base, motion=dataclasses.replace(base.motion, jump_apex="com"))
    monkeypatch.setattr(planning, "default_config", lambda: com_mode)
    m = motion("jump", 300, 500, 300, 0.9)
    top = _top(run([m]))
    assert abs(top.com[1] - m.apex[1]) <= 3.0
    assert _lowest(top) > m.apex[1] + 60          # the feet far below the drawn apex


def _moonwalk(a0, a1, l1, a2, duration=1.4):
    """A moonwalk as parsed: arc a0 -> a1, line a1 -> l1, arc l1 -> a2 (screen x)."""
    m = motion("moonwalk", a0, a2, 20, duration)
    return dataclasses.replace(m, parts=(("arc", a0, a1), ("line", a1, l1), ("arc", l1, a2)))


@pytest.mark.parametrize("a0,a1,l1,a2", [
    (200, 290, 259, 328),          # the corpus's: arcs outweigh the line, net forward
    (1094, 1004, 1040, 950),       # drawn leftwards: its line points forwards
    (400, 440, 330, 360),          # net backward, a long drag
    (900, 860, 960, 930),          # drawn leftwards, a long forward-pointing line
])
def test_the_moonwalk_travels_back_by_its_line(a0, a1, l1, a2):
    """Thesis A.4: each arc a heel lift in place, the line a drag BACK by its length. The
    character faces right, so back is leftwards however the doodle was drawn (a leftward
    moonwalk glided forwards before: issue 16's outside review)."""
    m = _moonwalk(a0, a1, l1, a2)
    frames = run_once([m])
    start = (frames[0].joints["toe_l"][0] + frames[0].joints["toe_r"][0]) / 2
    end = (frames[-1].joints["toe_l"][0] + frames[-1].joints["toe_r"][0]) / 2
    assert end - start == pytest.approx(-abs(l1 - a1), abs=3.0)
    # never forward of the start: a moonwalk only goes back
    for f in frames:
        for side in ("l", "r"):
            assert f.joints[f"toe_{side}"][0] - start <= 3.0


def _standing_error(frame, stand) -> float:
    """The largest distance of a joint from the standing pose at the same feet (px)."""
    return max(math.dist(frame.joints[n], stand.joints[n]) for n in stand.joints)


@pytest.mark.parametrize("moves", [
    (("walk", 200, 290, 30, 0.6), ("walk", 290, 380, 30, 0.6)),
    (("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6)),
    (("slide", 200, 450, 0, 1.2),),
    (("slide", 600, 350, 0, 1.2),),
    (("moonwalk", 500, 420, 20, 1.2),),
    (("stiff-walk", 200, 290, 30, 0.6),),
    (("jump", 300, 460, 120, 0.9),),
    (("back-flip", 600, 380, 240, 2.4, 2),),
])
def test_after_a_stroke_the_character_stands_within_a_second(moves):
    """Thesis Figure A.6: it ends at rest; within 1 s of the last move every joint is within
    2 px of the standing pose at the feet's place, and nothing moves over 40 px a frame."""
    motions = chain(*moves)
    frames, timings = performed(motions, CHARACTER, SCENE, recover=True)
    end = timings[-1].t_end
    after = [f for f in frames if end < f.t <= end + 1.0]
    assert after and all(f.motion is None for f in after)
    last = after[-1]
    x = (last.joints["ankle_l"][0] + last.joints["ankle_r"][0]) / 2
    stand = frame_of(Shown(0.0, rest_body(CHARACTER, lambda _: -GROUND_Y, x, STAND).pose,
                           None, None, (), None, None, None))
    assert _standing_error(last, stand) <= 2.0
    assert max_step(frames) <= 40.0


@pytest.mark.parametrize("move", [
    ("walk", 200, 290, 30, 0.6), ("walk", 290, 200, 30, 0.6),
    ("stomp", 200, 290, 30, 0.6), ("stomp", 290, 200, 30, 0.6),
    ("slide", 600, 350, 0, 1.2), ("slide", 200, 450, 0, 1.2),
])
def test_the_recovery_steps_up_beside_the_foot_without_overshooting(move):
    """The foot behind steps up BESIDE the other and the hips come to rest over the feet,
    neither passing its resting place and coming back (outside review of issue 16: the
    walk's recovery overshot about 10 px: the stepping foot 16 px past the other, the hips
    9 px past the feet). A joint that ends the move already past its resting place (a
    slide leftwards sits back into the travel) may only come back. Bound: 5 px, a sway of
    3 % of the character's height, not a step."""
    frames, _ = performed(chain(move), CHARACTER, SCENE, recover=True)
    rest = [f for f in frames if f.motion is None]
    assert rest
    way = 1.0 if move[2] >= move[1] else -1.0
    final = rest[-1].joints
    for name in ("pelvis", "ankle_l", "ankle_r", "toe_l", "toe_r"):
        ahead = [(f.joints[name][0] - final[name][0]) * way for f in rest]
        past = max(ahead) - max(ahead[0], 0.0)
        assert past <= 5.0, (name, past)


@pytest.mark.parametrize("move", [
    ("walk", 200, 290, 30, 0.6), ("walk", 290, 200, 30, 0.6),
    ("stomp", 200, 290, 30, 0.6), ("stiff-walk", 290, 200, 30, 0.6),
])
def test_the_recovery_is_a_step_not_a_knee_raise(move):
    """Second outside review of issue 16: every stroke that ended with the feet apart
    finished on one leg, the foot behind hung under the hips 40 px up for 0.25 s, then
    dropped straight down (rest/step-together.yaml). The stepping foot now rises at most a
    quarter of the leg above where it stands and is back on the ground within 0.5 s of the
    move's end, the rest of the second being the body settling."""
    frames, timings = performed(chain(move), CHARACTER, SCENE, recover=True)
    rest = [f for f in frames if f.motion is None]
    final = rest[-1].joints
    leg = CHARACTER.skeleton.leg_length("l")
    lift = max(final[f"ankle_{s}"][1] - f.joints[f"ankle_{s}"][1] for f in rest for s in "lr")
    assert lift <= 0.25 * leg, lift
    down = [f.t for f in rest
            if any(final[f"ankle_{s}"][1] - f.joints[f"ankle_{s}"][1] > 1.0 for s in "lr")]
    assert down and max(down) - timings[-1].t_end <= 0.5, max(down) - timings[-1].t_end


@pytest.mark.parametrize("move", [("slide", 200, 450, 0, 1.2), ("slide", 600, 350, 0, 1.2)])
def test_a_slide_comes_to_rest_where_it_ends_without_bouncing_back(move):
    """Second outside review of issue 16: the glide's pose put the centre of mass 27 px
    (rightwards) or 33 px (leftwards) past the gliding foot, off its only support, and the
    recovery pulled it back as far (keyframes.yaml slide_push, slide_back_push). The CoM
    now ends the glide over the foot: it never gets more than 5 px further along the travel
    than where it comes to rest, and the recovery steps up beside it."""
    frames, _ = performed(chain(move), CHARACTER, SCENE, recover=True)
    way = 1.0 if move[2] >= move[1] else -1.0
    rest = frames[-1].com[0]
    assert max((f.com[0] - rest) * way for f in frames) <= 5.0
    assert frames[-1].joints["ankle_r"][0] == pytest.approx(move[2], abs=2.0)


def test_the_next_stroke_starts_from_standing_without_a_snap():
    """Two strokes: the first ends in a lunge, the second starts near it; the seam is
    within the joint-speed limit (it snapped 174 px in one frame before)."""
    first = chain(("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6))
    second = [dataclasses.replace(m, stroke=1) for m in chain(("walk", 520, 610, 30, 0.6))]
    frames, timings = performed(first + second, CHARACTER, SCENE, recover=True)
    assert not timings[-1].teleported and not timings[-1].travelled
    assert max_step(frames) <= 40.0


@pytest.mark.parametrize("kind,x0,x1,loops", [("front-flip", 300, 520, 1),
                                               ("back-flip", 620, 380, 2)])
def test_a_flip_spins_where_its_loops_are_drawn(kind, x0, x1, loops):
    """The CoM passes within 5 px of the loops' centre, mid-spin (not at the loop's top)."""
    centre = ((x0 + x1) / 2, GROUND_Y - 170)
    m = dataclasses.replace(motion(kind, x0, x1, 250, 2.2, loops), centre=centre)
    frames = [f for f in run_once([m]) if f.motion_index == 0]
    near = min(frames, key=lambda f: math.dist(f.com, centre))
    assert math.dist(near.com, centre) <= 5.0
    assert near.state.startswith("SPIN")


def test_a_small_loop_spins_as_low_as_the_tucked_body_can():
    """Loops drawn lower than a body can spin: the CoM peaks no higher than it must."""
    m = dataclasses.replace(motion("front-flip", 300, 500, 200, 2.0, 1),
                            centre=(400, GROUND_Y - 40))
    frames = run_once([m])
    high = dataclasses.replace(m, centre=None)            # the loop's top, as before
    assert min(f.com[1] for f in frames) > min(f.com[1] for f in run_once([high])) + 10
    assert all(max(p[1] for p in f.joints.values()) <= GROUND_Y + 1 for f in frames)


@pytest.mark.parametrize("spec", [("jump", 300, 460, 100, 0.9), ("jump", 460, 300, 100, 0.9),
                                  ("jump", 300, 420, 100, 0.5),
                                  ("front-flip", 300, 520, 220, 2.0, 1),
                                  ("back-flip", 600, 380, 240, 2.4, 2), ("hop", 300, 380, 60, 0.8)])
def test_a_landing_keeps_its_contact_velocity(spec):
    """Thesis A.1 LANDING: the hips go on at the speed they touched down with and slow
    down over the landing; they do not stop dead in a frame or two (13-22 px a frame to 0
    before): the first frame on the ground keeps 60 % of it, each next one 40 % of the last."""
    frames = run_once([motion(*spec)])
    pelvis = [f.joints["pelvis"] for f in frames]
    k = next(j for j, f in enumerate(frames) if f.state.startswith("LANDING"))
    speeds = [math.dist(pelvis[j], pelvis[j - 1]) for j in range(k - 1, k + 3)]
    assert speeds[1] >= 0.6 * speeds[0]
    assert all(b >= 0.4 * a for a, b in zip(speeds[1:], speeds[2:]))


@pytest.mark.parametrize("moves", [(("walk", 200, 290, 30, 0.6), ("leap", 290, 520, 150, 1.6)),
                                   (("walk", 600, 510, 30, 0.6), ("leap", 510, 300, 150, 1.6))])
def test_a_leap_s_first_foot_down_lands_on_the_end(moves):
    """It landed 68 px past the end before (the end midway between the feet)."""
    motions = chain(*moves)
    rows = [f for f in run_once(motions) if f.motion_index == 1]
    down = next(f for f in rows if f.state.startswith("LANDING"))
    (side,) = down.planted                           # one foot down first ...
    assert down.joints[f"ankle_{side}"][0] == pytest.approx(motions[1].end[0], abs=2.0)
    assert rows[-1].joints[f"ankle_{side}"][0] == pytest.approx(motions[1].end[0], abs=2.0)


@pytest.mark.parametrize("x0,x1", [(200, 290), (500, 410)])
def test_a_stiff_walk_clears_the_ground(x0, x1):
    """The swing foot cleared it by 2-5 px and its toes dragged 12-18 px: now it is above
    5 cm (leg = 90 cm) mid-swing, and near the ground it travels at most 6 px."""
    frames = run_once([motion("stiff-walk", x0, x1, 30, 0.6)])
    leg = CHARACTER.skeleton.leg_length("l")
    swing = [f for f in frames if f.state.startswith("PASSING") or f.state.startswith("UP")]
    side = "l" if "l" not in swing[len(swing) // 2].planted else "r"
    mid = swing[len(swing) // 2]
    assert GROUND_Y - max(mid.joints[f"heel_{side}"][1], mid.joints[f"toe_{side}"][1]) \
        >= 5.0 * leg / 90.0
    for p in ("heel", "toe"):               # no dragging: near the ground it hardly travels
        drag = sum(abs(b.joints[f"{p}_{side}"][0] - a.joints[f"{p}_{side}"][0])
                   for a, b in zip(swing, swing[1:])
                   if min(GROUND_Y - a.joints[f"{p}_{side}"][1],
                          GROUND_Y - b.joints[f"{p}_{side}"][1]) < 5.0 * leg / 90.0)
        assert drag <= 6.0


@pytest.mark.parametrize("duration", [1.2, 2.0])
@pytest.mark.parametrize("x0,x1", [(300, 460), (700, 540)], ids=["right", "left"])
def test_a_cartwheel_leans_into_its_travel(x0, x1, duration):
    """As its arms go up to go over, a cartwheel leans the way it will turn: leftwards the
    trunk leans back into the travel (the character faces right). It leaned forwards,
    against the travel, both ways (17 px: issue 16's outside review, the forward reach
    reused). The neck at least 10 px past the hips into the travel when it pushes off."""
    way = 1.0 if x1 > x0 else -1.0
    frames = [f for f in run_once([motion("cartwheel", x0, x1, 120, duration, 1)])
              if f.motion_index == 0 and f.state == "PUSH"]
    assert frames
    last = frames[-1].joints
    assert (last["neck"][0] - last["pelvis"][0]) * way >= 10.0


def _hand_to_shin(frame) -> float:
    """How far the nearer hand is from the nearer shin (px)."""
    def gap(p, a, b):
        ab = (b[0] - a[0], b[1] - a[1])
        u = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / max(ab[0] ** 2 + ab[1] ** 2, 1e-9)
        u = min(1.0, max(0.0, u))
        return math.dist(p, (a[0] + u * ab[0], a[1] + u * ab[1]))
    j = frame.joints
    return min(gap(j[h], j[f"knee_{s}"], j[f"ankle_{s}"]) for h in ("hand_l", "hand_r")
               for s in "lr")


# both flips both ways drawn in 1 s (the shortest CURL) in the default run; in 1.5 s with
# the long checks
@pytest.mark.parametrize("way,drawn,kind", sweep(
    [(way, drawn, kind) for kind in ("back-flip", "front-flip") for drawn in (1.0, 1.5)
     for way in (1, -1)], lambda way, drawn, kind: drawn == 1.0))
def test_a_flip_drawn_at_a_usual_speed_spins_holding_its_shins(kind, drawn, way):
    """Third outside review of issue 16: drawn in 1-1.5 s (a usual loop), a flip's CURL was
    too short to bring the hands from overhead to the shins, rule 1 shrank its key, and
    SPIN only reached the tuck as it ended: the hands were 36-55 px off the shins (85 at
    most), an arm overhead. CURL now takes the time the tuck needs from SPIN, which holds
    the same key (planning.lend_to_reach): through SPIN the hands hold the shins (the
    tuck's key puts them 14 px off the shin line), and the flip plays as long as before."""
    x0 = 400.0 if way > 0 else 700.0
    frames = [f for f in run_once([motion(kind, x0, x0 + way * 120, 160, drawn, 1)])
              if f.motion_index == 0]
    spin = [f for f in frames if f.state.startswith("SPIN")]
    assert spin and max(_hand_to_shin(f) for f in spin) <= 20.0


@pytest.mark.parametrize("kind,x0,x1", [("back-flip", 300, 350), ("front-flip", 350, 300),
                                        ("front-flip", 300, 350), ("back-flip", 350, 300)])
def test_a_flip_drawn_fast_still_spins_as_a_tucked_ball(kind, x0, x1):
    """Second outside review of issue 16: a flip drawn in 0.24 s (heldout 024) was slowed
    x3.6 by the governor but kept the small tuck limits.py rule 1 had allowed its drawn
    time: it spun with its knees open at 62-120 degrees. Its spin cannot fit the drawn
    time, so the governor slows it anyway, and it keeps its whole tuck
    (planning.spin_outruns_drawing): every spinning frame has the knees folded (45 degrees
    or less between thigh and shin; the tuck's key is 25)."""
    frames = [f for f in run_once([motion(kind, x0, x1, 80, 0.24, 1)]) if f.motion_index == 0]
    spin = [f for f in frames if f.state.startswith("SPIN")]
    assert spin
    folded = [180.0 - max(knee_bend_deg(f, "l"), knee_bend_deg(f, "r")) for f in spin]
    assert max(folded) <= 45.0   # the angle between thigh and shin
