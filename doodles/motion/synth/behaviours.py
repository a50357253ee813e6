"""Named behaviours a controller state runs each frame (thesis 4.3.2 tools, Appendix A).

A behaviour reads the running controller (`ctx.run`: feet, flight and arc plans) and
writes into the frame's Draft: the root position, ankle targets for the leg IK, the feet
that are planted and where, the body's spin. Controllers name them in YAML; new motions
reuse them without new Python. Order matters: feet first, then the root placement.
A behaviour is a function of its state and time alone (the FSM poses any time, in any
order, after planning: fsm.py): it reads what its state started from (`entry_feet`) and
the plans made by then (`run.landing_site(state, side)`), never a later state's.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from doodles.character.skeleton import LINK
from doodles.motion.synth.contact import HOLD_FROM_LEG, hold_low_feet
from doodles.motion.synth.ik import (
    REACH,
    flat_offsets,
    hips_within_reach,
    leg_fold,
    planted_ankle,
)
from doodles.motion.synth.interp import keyed_between, smoothstep
from doodles.motion.synth.planning import BACK_THIGH_DEG
from doodles.motion.synth.plans import BackArcPlan
from doodles.motion.synth.pose import Draft, foot_points, solve
from doodles.motion.synth.wheel import pose_wheel

LEAVE_UP = 0.3              # a foot leaving the ground rises over this share of the state ...
LEAVE_LIFT = 0.12            # ... this share of the leg above where the keyframe puts it (a
                             # toe pointed down still clears 5 cm at leg = 90 cm), then across
HEEL_SLIDE_LEG_S = 0.4 / 0.9  # a heel turning up about its planted toe moves along the
                             # ground at most this many legs a second (0.4 m/s at leg 90 cm,
                             # under the foot-skate bound 0.5) while it is low ...
HEEL_CATCH = 4.0             # ... and then this many times as fast, catching the keyframe up
HEEL_GRID_S = 1.0 / 240.0    # the keyed heel followed at this step
HEEL_DOWN = 1.0              # a heel coming down turns at this share of that speed (0.75
                             # was for a toe at the leg's full reach hovering and drifting
                             # 0.5 px a frame, heldout 136; contact.keep_planted now keeps
                             # planted feet within reach, and at 1.0 the worst planted slip
                             # over 118 raised-heel chains is 0.07 px a frame, 0.13 at 0.75)
BACK_RISE_S = 0.12           # a step back rises out of a low start over at least this long
STIFF_GIVE = 0.04            # a stiff walk's swing leg shortens by at most this share, and
STIFF_CLEAR_LEG = 0.07       # no more than keeps its foot this share of the leg above the
                             # ground (the foot-skate's 5 cm is 0.056 of a 90 cm leg) ...
STIFF_SET_DOWN = 6.0         # ... until over where it lands: it comes down this many px
                             # for each px it still goes along the ground
STIFF_SET_FROM = 0.35        # over this last share of the swing its give goes to what
                             # reaches the landing (_stiff_set_length)
CATCH_ARC = 0.33             # a foot coming down from the air rises a third of its way,
CATCH_ARC_LEG = 0.2          # at most this share of the leg, but a step of more than
STEP_CLEAR_MIN_PX = 2.0      # this many px lifts the foot at least this share of the leg
STEP_CLEAR_LEG = 0.17        # (above contact.py's hold band: it goes across clear of the ground)
TUCK_FOLD_LEG = 0.3          # a tucked leg folds no closer than this share of the leg, hip
                             # to ankle (the knee bent about 145 degrees)
TUCK_LEG_S = 0.15            # ... and is pulled up by at most one leg in this long after
                             # take-off, and let down as fast before touch-down
TUCK_SPEED_PX_S = 30.0 * 60.0  # ... and climbs (or comes down), with the flight, no faster
                             # than this (10 px a frame under issue 3's limit: the knee,
                             # folding, moves faster than the ankle; 34: the same on tuning)
TUCK_LET_DOWN_PX_S = 15.0 * 60.0   # a foot held up through the flight comes down after
                             # touch-down no faster than this (relative to the hips)
TUCK_RAMP_S = 0.05           # the tuck's lift speeds up (and slows down) over this long
TUCK_CORNER_SLOPE = 1.0      # outside the drawn top the floor falls away this steeply (px a px)
TUCK_CLEAR_LEG = 0.12        # the floor is this share of the leg above the drawn top (13 px at
                             # leg 112: review 7 F3, held exactly at the bar the foot rode it,
                             # within 4 px for 52-73 % of the flight: it read as standing on it)
TUCK_FITS = 3                # the hips moved this many times to keep the CoM on its parabola
BEHAVIOURS: dict[str, Callable[[Ctx, Draft], None]] = {}
EASES: dict[str, Callable[[float], float]] = {
    "linear": lambda u: u, "inout": smoothstep,
    "in": lambda u: u * u, "out": lambda u: 1.0 - (1.0 - u) * (1.0 - u)}


@dataclass
class Ctx:
    """What a behaviour sees: the running controller, the state, its time and progress."""

    run: Any                 # doodles.motion.synth.fsm.ControllerRun
    state: int
    t: float
    s: float
    params: dict = field(default_factory=dict)


def behaviour(name: str) -> Callable:
    """Register a behaviour under the name controllers use (STYLE habit 4)."""
    def register(fn: Callable[[Ctx, Draft], None]) -> Callable[[Ctx, Draft], None]:
        BEHAVIOURS[name] = fn
        return fn
    return register


def _pitch(draft: Draft, side: str) -> float:
    return float(draft.key[LINK[f"heel_{side}"]])


def _lerp(a: tuple[float, float], b: tuple[float, float], u: float) -> tuple[float, float]:
    return a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u


def _heel_eased(ctx: Ctx, draft: Draft, side: str, foot: Any) -> float:
    """The keyed pitch of a planted foot, its heel turning up about the toe tip (so along
    the ground by length x (1 - cos pitch)) no faster than HEEL_SLIDE_LEG_S along it
    while below contact.HOLD_FROM_LEG and HEEL_CATCH times that above: the highest such
    heel under the keyed one over the state so far (the keyed heel's times sampled every
    HEEL_GRID_S), so it lags the keyframe only while the keyframe is too fast, and catches
    up. A push-off keyed to snap the heel up 20-25 degrees in a frame slid it 1.1-1.4 px
    along the ground 4-6 px above it (jump, jump-stomp, hop, flip LAUNCH: issue 16's
    foot-skate count). The key is set to it, so the foot is drawn as placed."""
    pitch = _pitch(draft, side)
    entry = max(float(foot.pitch), 0.0)
    if pitch <= 0.0 and entry <= 0.0:
        return pitch
    run, i = ctx.run, ctx.state
    heel_dx, toe_dx, _ = flat_offsets(run.skeleton, side)
    length = toe_dx - heel_dx                       # heel to toe tip, flat
    leg = run.skeleton.leg_length(side)
    low = min(HOLD_FROM_LEG * leg, length)
    slid_low = length - math.sqrt(length * length - low * low)   # its slide 5 cm up
    speed = HEEL_SLIDE_LEG_S * leg

    def cost(deg: np.ndarray) -> np.ndarray:       # the least time to turn up this far
        # (np.clip's values, signed zeros and NaN too, without its wrappers; interp.py.
        # With number bounds np.clip keeps a -0.0 as np.maximum(0.0, x) does, not (x, 0.0))
        slid = length * (1.0 - np.cos(np.radians(np.minimum(np.maximum(0.0, deg), 90.0))))
        return (np.minimum(slid, slid_low) + np.maximum(slid - slid_low, 0.0) / HEEL_CATCH) \
            / speed

    def pitch_of(when: float) -> float:            # the pitch that took this long
        if when <= slid_low / speed:
            slid = max(when, 0.0) * speed
        else:
            slid = slid_low + (when * speed - slid_low) * HEEL_CATCH
        return math.degrees(math.acos(max(1.0 - min(slid, length) / length, 0.0)))

    start, end = run.bounds[i]
    link = LINK[f"heel_{side}"]
    keyed_cost = float(cost(np.float64(max(pitch, 0.0))))
    eased = pitch
    if pitch > 0.0:
        p1 = run.entry_keys[i]
        p0 = p1 if i == 0 else run.entry_keys[i - 1]
        a, b, c, d = (k[link:link + 1] for k in (p0, p1, run.kfs[i], run.next_keys[i]))
        taus = start + HEEL_GRID_S * np.arange(int(max(ctx.t - start, 0.0) / HEEL_GRID_S) + 1)
        keyed = keyed_between(a, b, c, d,
                              np.minimum(np.maximum(0.0, (taus - start)
                                                    / max(end - start, 1e-9)), 1.0))
        # (the foot as it came into the state, then the keyed heel so far)
        most = min(float(cost(np.float64(entry))) - start,
                   float((cost(keyed) - taus).min())) + ctx.t   # the time it may have had
        if keyed_cost > most:
            eased, keyed_cost = pitch_of(most), most
    # a raised heel coming down onto the ground (a tiptoe into a walk) slides back along
    # it as it turns down about the toe: no faster than it may turn up
    least = float(cost(np.float64(entry))) - HEEL_DOWN * max(ctx.t - start, 0.0)
    if keyed_cost < least:
        eased = pitch_of(least)
    if eased == pitch:
        return pitch
    draft.set_key(link, eased)
    return eased


def _planted_target(ctx: Ctx, draft: Draft, side: str) -> tuple[float, float]:
    """Ankle target of a foot that stays planted (or one coming down to be planted)."""
    run = ctx.run
    foot = run.entry_feet[ctx.state][side]
    if foot.planted or side in draft.sites:
        site = draft.sites.get(side, foot.site)
        draft.sites[side] = site
        return planted_ankle(run.skeleton, side, site, _heel_eased(ctx, draft, side, foot),
                             run.ground)
    # thesis A.5 PREP: an airborne foot comes down beside the other one during this state
    other = run.entry_feet[ctx.state][run.other(side)]
    site = draft.catch_sites.get(side, run.landing_site(ctx.state, side))  # a glide's, a landing's
    if site is None:
        site = other.site if other.planted else foot.ankle[0]
    land = planted_ankle(run.skeleton, side, site, _pitch(draft, side), run.ground)
    u = min(1.0, ctx.s / run.param("catch_by", 1.0))   # down early: the rest is settling
    # the foot travels off the ground, not skating along it (issue 16): on an arc as high
    # as a third of the way it goes (at most a fifth of the leg), at least catch_lift_px
    way = abs(land[0] - foot.ankle[0])
    arc = min(CATCH_ARC * way, CATCH_ARC_LEG * run.skeleton.leg_length(side))
    # a step across the ground clears it (issue 16: foot skate; contact.hold_low_feet)
    # (what a foot already up there has of it need not be added: it only comes down)
    above = max(foot.ankle[1] - land[1], 0.0)
    clear = max(STEP_CLEAR_LEG * run.skeleton.leg_length(side) - above, 0.0) \
        if way > STEP_CLEAR_MIN_PX else 0.0
    lift = max(run.param("catch_lift_px", 10.0), arc, clear) * math.sin(math.pi * u)
    x, y = _lerp(foot.ankle, land, smoothstep(u))
    draft.guided[side] = (foot.ankle[0], foot.pitch, land[0], _pitch(draft, side), u)
    if u >= 1.0:
        draft.sites[side] = site
    return x, y + lift


def clamp_reach(draft: Draft, root: tuple[float, float],
                targets: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """Lower the hips until every targeted leg can reach its ankle target
    (ik.hips_within_reach: over a foot, then towards one farther out than
    MAX_LEG_LEAN_DEG; never closer than a folded leg). A tucked foot is no anchor:
    behaviours.tuck lifts it from where it hangs from the hips, and it moves with them
    (fsm._tucked_follow), so the hips kept within its leg's reach chase it. Lifted nearer
    the hips than a long thigh on a short shin folds (thighs: 87 px of a 133 px leg) it
    threw them round the planted leg's reach, 40-120 px between two samples 2 ms apart,
    and every thighs hop played x8 (review 9 N1)."""
    return hips_within_reach(draft.skeleton, root,
                             {side: at for side, at in targets.items() if side not in draft.tucked})


def _leave(start: tuple[float, float], end: tuple[float, float], s: float,
           lift_px: float) -> tuple[float, float]:
    """A foot leaving the ground: up first, then along (issue 16: it does not skate). It
    rises lift_px over the first LEAVE_UP of the state, and only then goes across; the
    lift stays, so the state ends with the foot clear of the ground."""
    across = smoothstep((s - LEAVE_UP) / (1.0 - LEAVE_UP))
    up = smoothstep(s / LEAVE_UP)
    return (start[0] + (end[0] - start[0]) * across,
            start[1] + (end[1] - start[1]) * smoothstep(s) + lift_px * up)


@behaviour("plant_feet")
def plant_feet(ctx: Ctx, draft: Draft) -> None:
    """Feet on the ground, legs by IK, hips where the keyframe puts them over the feet.

    params: feet: both | support (a one-legged hop). thesis A.1 ANTICIPATE, LANDING.
    """
    run = ctx.run
    sides = ("l", "r") if ctx.params.get("feet", "both") == "both" else (run.support,)
    targets = {side: _planted_target(ctx, draft, side) for side in sides}
    # the hips hang from the feet that held them when the state began: a foot caught
    # during the state (a hop's free foot coming down) is not an anchor until the next
    # state, whose entry key has that leg as solved, or the hips would jump to meet it
    entry = run.entry_feet[ctx.state]
    anchors = ([s for s in sides if s in draft.sites and entry[s].planted]
               or [s for s in sides if s in draft.sites] or list(sides))
    n = len(anchors)
    rx = sum(targets[s][0] - draft.relative(f"ankle_{s}")[0] for s in anchors) / n
    ry = sum(targets[s][1] - draft.relative(f"ankle_{s}")[1] for s in anchors) / n
    root = clamp_reach(draft, (rx, ry), targets)    # every foot reached, caught ones too
    for side in ("l", "r"):
        foot = run.entry_feet[ctx.state][side]
        if side not in sides and foot.planted:      # a foot leaving the ground eases off it
            start = planted_ankle(run.skeleton, side, foot.site, foot.pitch, run.ground)
            rel = draft.relative(f"ankle_{side}")
            eased = _leave(start, (root[0] + rel[0], root[1] + rel[1]), ctx.s,
                           LEAVE_LIFT * run.skeleton.leg_length(side))
            targets[side] = _lift_clear(ctx, draft, side, eased)   # any proportions: never sinks
    draft.root = root
    draft.targets.update(targets)


@behaviour("flight")
def flight(ctx: Ctx, draft: Draft) -> None:
    """The CoM on the two half-parabolae (thesis 4.3.2, Figure 4.9); legs keyframed.

    params: lands_on: both | lead | support — which feet the landing is aimed for (thesis
    A.1): both midway on the doodle's end, the lead (first down) foot on it, or one foot.
    """
    com = ctx.run.flight.com_at(ctx.t)
    rel = draft.relative_com()
    draft.root = (com[0] - rel[0], com[1] - rel[1])


@behaviour("tuck")
def tuck(ctx: Ctx, draft: Draft) -> None:
    """The feet held clear of the doodle's drawn top over all of it, not only at the apex,
    by TUCK_CLEAR_LEG of the leg (SPEC 5: the apex is the height the feet clear; a child
    draws a hat over the thing to hop over). The flight's parabola peaks the body's
    lowest point at the apex, so away from the top the CoM has come down and the keyed
    feet cut through the bar (review 5 F4: 44 px below it, median, in its middle half). A
    foot that would be below the floor (that far over the drawn top, falling away past its
    ends) is pulled up to it, its leg folding (IK, knee forward) no closer than
    TUCK_FOLD_LEG; in the air the hips then move so the solved CoM stays on the flight's
    parabola (thesis A.1: physics).

    How far it may be lifted (_tuck_rooms) is planned so that the tuck makes no joint
    faster than the flight and the keys already do (issue 3's 40 px a frame: tucked as
    fast as a leg per TUCK_LEG_S from take-off to touch-down, the governor slowed 12 more
    corpus hops, up to x1.4 -> x1.15 at 0.5-1.4 s drawn): a foot leaving the ground is
    lifted, and a landing one let down, only as fast as keeps its climb (descent), the
    body's on the parabola plus the lift's, within TUCK_SPEED_PX_S (_tuck_eased: none at
    take-off and touch-down, where the body is fastest, most over the middle of the
    flight); both no faster than a leg per TUCK_LEG_S. A foot already up (a hop's free
    one) is tucked from the first state that tucks (the push-off: it is over the bar
    before the body leaves; its target moves with the hips the push-off moves after the
    behaviours, fsm._tucked_follow) and stays up until touch-down (let down in the air,
    it trailed through the bar behind the landing foot), no higher than the state after
    the flight lets down at TUCK_LET_DOWN_PX_S (_let_down_room: "tuck less when time is
    short"); that state, tucking too, lets it down from its lift at touch-down
    (smoothstep), so the catch after it starts from the keyed foot. Run after flight /
    plant_feet."""
    run, m = ctx.run, ctx.run.motion
    if m.top is None or draft.root is None:
        return
    rooms = _tuck_rooms(ctx, draft)
    if rooms:
        _tuck_feet(ctx, draft, rooms, run.flight if run.uses(ctx.state, "flight") is not None
                   else None)


def _tuck_rooms(ctx: Ctx, draft: Draft) -> dict[str, float]:
    """tuck's most lift (px) per foot at ctx.t (its docstring): none for a foot planted or
    placed already."""
    run, draft_fl = ctx.run, ctx.run.flight
    airborne = run.uses(ctx.state, "flight") is not None
    first = next(j for j in range(len(run.spec.states)) if run.uses(j, "tuck") is not None)
    rate = run.skeleton.leg_length(run.support) / TUCK_LEG_S
    after = run.touchdown is not None and ctx.state > run.touchdown[0]
    rooms = {}
    for side in ("l", "r"):
        if side in draft.sites or side in draft.targets:     # planted, or placed already
            continue
        if after:                          # down from its lift at touch-down, eased
            lift = run.tuck_lifts.get(side, 0.0)
            if lift > 0.0:
                rooms[side] = lift * (1.0 - smoothstep(ctx.s))
            continue
        free = not run.entry_feet[first][side].planted
        if free:
            room = min(_ramped(rate, ctx.t - run.bounds[first][0]), _let_down_room(run))
        elif airborne:
            room = min(_ramped(rate, ctx.t - draft_fl.t0), _tuck_eased(draft_fl, ctx.t, True))
        else:
            continue
        if airborne and side in run.landing_sites:
            room = min(room, rate * (draft_fl.t1 - ctx.t), _tuck_eased(draft_fl, ctx.t, False))
        if room > 0.0:
            rooms[side] = room
    return rooms


def _ramped(rate: float, since: float) -> float:
    """A lift growing at `rate` px/s, reached over TUCK_RAMP_S from none (`since` s from
    its start): at once, near a straight leg's full reach, the knee swung 36 px a frame as
    a slow hop's foot began to tuck at take-off (9 px untucked)."""
    if since <= 0.0:
        return 0.0
    if since < TUCK_RAMP_S:
        return 0.5 * rate * since * since / TUCK_RAMP_S
    return rate * (since - 0.5 * TUCK_RAMP_S)


def _let_down_room(run: Any) -> float:
    """The most a foot in the air at touch-down (a hop's free one) is held up: as much as
    the state after the flight, as first planned, lets down at TUCK_LET_DOWN_PX_S (eased:
    smoothstep's top speed is 1.5 x its mean). Held up to the bar whatever the time, a
    hop drawn in 0.3 s brought it down 60-100 px in the landing's 4 frames, and the
    governor slowed it x1.6 -> x1.9 (stress 181)."""
    last = run.run_of(next(j for j in range(len(run.spec.states))
                           if run.uses(j, "flight") is not None), "flight")
    if last + 1 >= len(run.first_bounds):
        return math.inf
    start, end = run.first_bounds[last + 1]
    return TUCK_LET_DOWN_PX_S * (end - start) / 1.5


def _tuck_eased(fl: Any, t: float, rising: bool) -> float:
    """The most a foot leaving (rising) or landing is lifted at time t of the flight fl, so
    that its climb (descent), the CoM's on the half-parabola plus the lift's, is never
    more than TUCK_SPEED_PX_S with the flight's own speed along the ground: at w, the
    share of the half-flight (T long, the CoM rising or falling h) from take-off (back
    from touch-down), the CoM climbs at 2 h (1 - w) / T, so the lift may grow by
    T climb - 2 h (1 - w) per unit of w, where that is positive: none where the body is
    as fast as that already (take-off, touch-down), and most over the middle of the
    flight, where it is slow (tuck's docstring)."""
    if rising:
        span, height = fl.t_apex - fl.t0, fl.apex[1] - fl.start[1]
        w = (t - fl.t0) / max(span, 1e-9)
    else:
        span, height = fl.t1 - fl.t_apex, fl.apex[1] - fl.end[1]
        w = (fl.t1 - t) / max(span, 1e-9)
    w = min(max(w, 0.0), 1.0)
    along = (fl.end[0] - fl.start[0]) / max(fl.t1 - fl.t0, 1e-9)
    climb = math.sqrt(max(TUCK_SPEED_PX_S ** 2 - along * along, 0.0))
    a, b = span * climb - 2.0 * max(height, 0.0), 2.0 * max(height, 0.0)
    w0 = min(max(-a / b, 0.0), 1.0) if b > 0.0 else (0.0 if a > 0.0 else 1.0)
    if w <= w0:
        return 0.0
    return a * (w - w0) + 0.5 * b * (w * w - w0 * w0)


def _tuck_feet(ctx: Ctx, draft: Draft, rooms: dict[str, float], fl: Any) -> None:
    """tuck's lift of the feet in `rooms` (side: the most it may lift), the hips moved to
    keep the CoM on the flight `fl` (None: on the ground, the hips stay)."""
    run, m = ctx.run, ctx.run.motion
    assert m.top is not None and draft.root is not None
    bar_y, (x0, x1) = -m.apex[1] + TUCK_CLEAR_LEG * run.skeleton.leg_length(run.support), m.top

    def floor(x: float) -> float:
        return bar_y - TUCK_CORNER_SLOPE * max(x0 - x, x - x1, 0.0)

    mine: set[str] = set()
    for _ in range(TUCK_FITS):
        root = draft.root
        for side in mine:
            draft.targets.pop(side, None)
        targets = {}
        for side, room in rooms.items():
            rel = draft.relative(f"ankle_{side}")
            ankle = (root[0] + float(rel[0]), root[1] + float(rel[1]))
            heel, toe = foot_points(run.skeleton, side, ankle, _pitch(draft, side), draft.spin)
            lift = min(max(floor(heel[0]) - heel[1], floor(toe[0]) - toe[1], 0.0), room)
            if lift <= 0.0:
                continue
            hip = draft.relative("pelvis")
            hx, hy = root[0] + float(hip[0]), root[1] + float(hip[1])
            # ... and never nearer than the leg folds at all (thighs: 110 px on a 23 px
            # shin, 87 px): lifted nearer, the folded leg was drawn pointing at the lift, a
            # seam's two lifts 37 px apart in height put the foot 38 px apart (review 9 N1)
            fold = max(TUCK_FOLD_LEG * run.skeleton.leg_length(side),
                       leg_fold(run.skeleton, side))
            dx = ankle[0] - hx
            top = hy - math.sqrt(max(fold * fold - dx * dx, 0.0))   # as high as it folds
            targets[side] = (ankle[0], min(ankle[1] + lift, max(top, ankle[1])))
        draft.targets.update(targets)
        mine = draft.tucked = set(targets)
        draft.tuck_root = root
        if not targets or fl is None:
            return
        com = fl.com_at(ctx.t)
        solved = solve(draft).com
        miss = (com[0] - float(solved[0]), com[1] - float(solved[1]))
        if abs(miss[0]) + abs(miss[1]) < 0.05:
            return
        draft.root = (root[0] + miss[0], root[1] + miss[1])
        draft.tuck_root = draft.root


@behaviour("spin")
def spin(ctx: Ctx, draft: Draft) -> None:
    """Turn the whole body: loops x 360 degrees at one turn per spin time (thesis A.2)."""
    draft.spin = ctx.run.spin_at(ctx.t)


@behaviour("wheel")
def wheel(ctx: Ctx, draft: Draft) -> None:
    """A cartwheel over the hands: hand, hand, foot, foot (synth/wheel.py); the turn, the
    hips on the supports, the planted hands and feet on their places."""
    pose_wheel(ctx.run, ctx.run.wheel, ctx.t, draft)


@behaviour("support_leg")
def support_leg(ctx: Ctx, draft: Draft) -> None:
    """The support foot stays where it is (thesis A.3: the support foot does not move)."""
    draft.targets[ctx.run.support] = _planted_target(ctx, draft, ctx.run.support)


@behaviour("swing_planted")
def swing_planted(ctx: Ctx, draft: Draft) -> None:
    """The swing foot still on the ground, rolling onto its toes (walk DOWN)."""
    draft.targets[ctx.run.swing] = _planted_target(ctx, draft, ctx.run.swing)


def _lift_clear(ctx: Ctx, draft: Draft, side: str,
                ankle: tuple[float, float]) -> tuple[float, float]:
    heel, toe = foot_points(draft.skeleton, side, ankle, _pitch(draft, side))
    sink = max(ctx.run.ground(heel[0]) - heel[1], ctx.run.ground(toe[0]) - toe[1], 0.0)
    return ankle[0], ankle[1] + sink


@behaviour("swing_arc")
def swing_arc(ctx: Ctx, draft: Draft) -> None:
    """The swing foot on the drawn arc stretched to start at the foot (thesis A.3, Fig. A.6)."""
    run = ctx.run
    arc = run.arc
    if isinstance(arc, BackArcPlan):      # it turns as planned: its clearance is planned
        draft.set_key(LINK[f"heel_{run.swing}"], arc.pitch_at(ctx.t))
    ankle = _lift_clear(ctx, draft, run.swing, arc.ankle_at(ctx.t))
    draft.targets[run.swing] = ankle
    draft.guided[run.swing] = (arc.start[0], arc.start_pitch, arc.end[0], arc.end_pitch,
                               arc.progress(ctx.t))
    hold_low_feet(run, ctx.state, ctx.t, draft, (run.swing,))   # before the hips go over it
    if ctx.t >= arc.t1 - 1e-9:
        draft.sites[run.swing] = arc.site


@behaviour("hips_over_feet")
def hips_over_feet(ctx: Ctx, draft: Draft) -> None:
    """Hips above the feet's midpoint, height from the support leg's keyframe (thesis A.3);
    stepping backwards, never forwards of where the step began them, and raised on the
    support leg as the swing foot passes under them (_back_swing_hips)."""
    run = ctx.run
    sup, swg = draft.targets[run.support], draft.targets[run.swing]
    x = 0.5 * (sup[0] + swg[0])
    y = sup[1] - draft.relative(f"ankle_{run.support}")[1]
    if ctx.state == 0:             # ease in from wherever the last motion left the hips
        u = smoothstep(ctx.s)
        x = run.start_root[0] + (x - run.start_root[0]) * u
        y = run.start_root[1] + (y - run.start_root[1]) * u
    if run.dir < 0 and isinstance(run.arc, BackArcPlan):
        # never forwards of where the step began: the support foot rolling up onto its
        # toes takes its ankle, and the feet's midpoint, forwards (the way the character
        # faces), and the hips went 5-6 px against the travel before the step back
        # (sixth outside review F7); held, the body leans back off the toes into the
        # step, as one does stepping back (thesis A.3: the hips over the feet otherwise)
        x = min(x, run.start_root[0])
        lifted = run.swing not in draft.sites
        if lifted and ctx.state == 0:    # lifted at once (a recovery's step): as high at once
            y = _back_swing_hips(ctx, draft, x, y)
        elif lifted or ctx.state == 0:
            y = _back_rise(ctx, y, _back_swing_hips(ctx, draft, x, y))
    draft.root = clamp_reach(draft, (x, y), {run.support: sup, run.swing: swg})


def _back_rise(ctx: Ctx, y: float, need: float) -> float:
    """A step back's hips on their way from where the motion started them to the height
    the swing will need (_back_swing_hips), over the first state or BACK_RISE_S, whichever
    is longer, the swing foot still down in that state: lifted only as the foot left the
    ground, hips left low (a landing's crouch, feet together) rose 26-37 px in one frame,
    which no stretch removes, and the governor slowed the step x7-x16 (the sixth outside
    review's F1: a quick step back after a landing). Never below the keyed y."""
    run = ctx.run
    start, end = run.bounds[0]
    u = smoothstep((ctx.t - start) / max(end - start, BACK_RISE_S))
    rise = run.start_root[1] + (need - run.start_root[1]) * u
    return max(y, rise)


def _back_swing_hips(ctx: Ctx, draft: Draft, x: float, y: float) -> float:
    """The hips' height in a step backwards with the swing foot in the air: as keyed, or
    higher, up to as high as the support leg reaches, so that the swing leg need not bend
    its knee farther forward than a thigh planning.BACK_THIGH_DEG forward of upright (or,
    with the foot in front, than a straight leg to it puts the knee). The leg IK shortens a
    leg by bending the knee forwards: a foot passing under low hips threw the knee 25-40 px
    out in front of them (issue 16's outside review); the body rises over the support leg
    instead, as a walk's does over its straight support leg."""
    run, skel = ctx.run, draft.skeleton
    sup, swg = draft.targets[run.support], draft.targets[run.swing]
    thigh, shin = skel.length(f"thigh_{run.swing}"), skel.length(f"shin_{run.swing}")
    ahead = swg[0] - x
    knee = thigh * math.sin(math.radians(BACK_THIGH_DEG)) \
        + max(ahead, 0.0) * thigh / (thigh + shin)
    drop = BackArcPlan.leg_drop(thigh, shin, ahead, min(knee, thigh))
    if drop is None:
        return y
    reach = skel.leg_length(run.support) * REACH * 0.999
    top = sup[1] + math.sqrt(max(reach * reach - (x - sup[0]) ** 2, 0.0))
    return max(y, min(swg[1] + drop, top))


@behaviour("stiff_legs")
def stiff_legs(ctx: Ctx, draft: Draft) -> None:
    """Both legs straight; the swing leg on the ray from the hip to the walk's foot (A.3)."""
    run = ctx.run
    sup = draft.targets[run.support]
    reach = draft.skeleton.leg_length(run.support) * REACH * 0.999
    assert draft.root is not None              # hips_over_feet runs first (README order)
    x = draft.root[0]
    dx = x - sup[0]
    y = sup[1] + math.sqrt(max(reach * reach - dx * dx, 0.0))
    if ctx.state == 0:             # ease in from wherever the last motion left the hips
        y = run.start_root[1] + (y - run.start_root[1]) * smoothstep(ctx.s)
    draft.root = (x, y)
    if run.swing not in draft.sites:
        wx, wy = draft.targets[run.swing]
        dist = math.hypot(wx - x, wy - y) or 1.0
        # straight, or nearly: a swing foot the arc lifts keeps most of that lift (the knee
        # gives at most STIFF_GIVE of the leg) rather than being pushed back to the ground
        # at full reach, where it scuffed (issue 16); over the end of the swing that give
        # goes to what the leg needs to reach where the foot lands (_stiff_set_length)
        length = min(reach, max(dist, _stiff_set_length(ctx, x, y, reach)))
        # the foot where the arc has it along the ground, the leg's length setting only its
        # height: along the ray from the hip to the arc's foot it went out past the arc
        # (stepping back it reached 7 px past where it lands and came forward onto it)
        reach_dx = min(max(wx - x, -0.99 * length), 0.99 * length)
        ray = (x + reach_dx, y - math.sqrt(length * length - reach_dx * reach_dx))
        # the ray moves the foot swing_arc held: a foot still low is held again
        # (contact.hold_low_feet) and kept on the straight leg's circle, so it rises as the
        # hips pass rather than being carried along the ground (a toe 5-6 px up went
        # forward 1.5 px a frame: issue 16's foot-skate count, tuning 170)
        draft.targets[run.swing] = ray
        draft.held.discard(run.swing)
        # (stepping back it lands toe first, its knee bent under the hips as planned:
        # tests/test_backward_knee.py; stepping forwards the leg is kept as straight as
        # lets the foot clear the ground, STIFF_CLEAR_LEG, inside the hold's band: it is
        # let go by then, or it was held over its take-off until the hips dragged it, the
        # foot halting a frame as it stopped rising and then jumping 4-7 px, issue 16)
        kept_low = not isinstance(run.arc, BackArcPlan)
        hold_low_feet(run, ctx.state, ctx.t, draft, (run.swing,),
                      STIFF_CLEAR_LEG * draft.skeleton.leg_length(run.swing)
                      if kept_low else None)
        dx = draft.targets[run.swing][0] - x
        if kept_low:
            length = max(length, _stiff_clear_length(ctx, draft, x + dx, y, dx, reach))
        dx = min(max(dx, -0.99 * length), 0.99 * length)
        ray = (x + dx, y - math.sqrt(length * length - dx * dx))
        draft.targets[run.swing] = _lift_clear(ctx, draft, run.swing, ray)


def _stiff_set_length(ctx: Ctx, hip_x: float, hip_y: float, reach: float) -> float:
    """The shortest the stiff walk's swing leg is: (1 - STIFF_GIVE) of its reach, going
    over the last STIFF_SET_FROM of the swing's progress to the length from the hips to
    where the foot lands, so the leg lengthens (or gives) onto its landing as the foot
    comes down. With the give kept to the end, the foot, lowered by the straight leg,
    waited for the arc's own descent to catch it up and then dropped with it: the
    backward stiff walk's foot halted a frame and moved 4-7 px (issue 16)."""
    arc = ctx.run.arc
    give = (1.0 - STIFF_GIVE) * reach
    w = smoothstep((arc.progress(ctx.t) - (1.0 - STIFF_SET_FROM)) / STIFF_SET_FROM)
    if w <= 0.0:
        return give
    land = min(reach, math.hypot(arc.end[0] - hip_x, arc.end[1] - hip_y))
    return give + (land - give) * w


def _stiff_clear_length(ctx: Ctx, draft: Draft, ankle_x: float, hip_y: float, dx: float,
                        reach: float) -> float:
    """The longest the stiff walk's swing leg can be with its foot STIFF_CLEAR_LEG above the
    ground (at most its reach). Thesis A.3 keeps both legs straight: the knee gives only
    as much as the foot needs to clear the ground, where a fixed give bent it 33 degrees
    from the top of the swing to contact and read as a walk (issue 16, fourth review F6).
    A stiff leg does not chase the drawn lift: its foot rises as the hips vault over the
    support leg."""
    side = ctx.run.swing
    pitch = float(draft.key[LINK[f"heel_{side}"]])
    heel, toe = foot_points(draft.skeleton, side, (ankle_x, 0.0), pitch)
    below = -min(heel[1], toe[1])          # the foot's lowest point under its ankle
    ground = max(ctx.run.ground(heel[0]), ctx.run.ground(toe[0]))
    # over the place it lands it comes down steeply (a straight leg setting its heel down,
    # not hovering while the hips lower onto a bent knee): STIFF_SET_DOWN px for each px
    # the arc has still to go along the ground
    arc = ctx.run.arc          # (the planned foot's x, not the foot's: a straight leg
    # reaches past the plan, and the foot then rose again as it went on: tuning 138)
    remaining = abs(arc.end[0] - arc.ankle_at(ctx.t)[0])
    clear = min(STIFF_CLEAR_LEG * draft.skeleton.leg_length(side), STIFF_SET_DOWN * remaining)
    drop = hip_y - ground - below - clear
    return min(reach, math.hypot(max(drop, 0.0), dx))


@behaviour("slide_foot")
def slide_foot(ctx: Ctx, draft: Draft) -> None:
    """A planted foot glides along the ground (moonwalk/shuffle DRAG, slide PUSH/GLIDE).

    params: foot: swing | support; share: part of the motion's span covered in this state;
    ease: linear | in | out | inout; to_end: the foot glides from where it stood when the
    motion began to the doodle's end (a slide after a leap starts with the feet apart: it
    still stops where the line does), instead of by the span. Run before plant_feet,
    which then holds it there; by: lines: the foot glides BACKWARDS by the length of the
    doodle's lines instead (thesis A.4: a moonwalk is only done moving backwards; the 2D
    character faces right, so back is leftwards whichever way the line was drawn, and
    whatever the arcs: drawn leftwards, its line points forwards and the character still
    slides back, as a moonwalk does).
    """
    run = ctx.run
    side = run.swing if ctx.params.get("foot", "swing") == "swing" else run.support
    foot = run.entry_feet[ctx.state][side]
    ease = EASES[ctx.params.get("ease", "inout")]
    travel = run.span
    if ctx.params.get("by") == "lines":
        drawn = run.motion.drawn_px("line")
        travel = run.span if drawn is None else -abs(drawn)
    elif ctx.params.get("to_end", False):
        travel = run.motion.end[0] - run.entry_feet[0][side].site
    site = foot.site + travel * float(ctx.params.get("share", 1.0)) * ease(ctx.s)
    if foot.planted:
        draft.sites[side] = site
    else:                     # still in the air (a slide's raised foot): it comes down first
        draft.catch_sites[side] = site
