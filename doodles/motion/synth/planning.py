"""What a controller plans from the doodle: its states' times, the flight, the spin, the
swing foot's arc, and how far each keyframe can be reached (thesis 4.3.2, Appendix A).

Each function reads the controller being planned (doodles.motion.synth.fsm.ControllerRun)
and returns a plan; none of them changes the pose. Times are on the motion's own clock,
0 to its drawing time: a motion the speed governor slows down (runner.py) is this same
plan played slower, so it lands, peaks and spins exactly as planned here.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from doodles.character.skeleton import LINK, relative_angles
from doodles.config import default_config
from doodles.motion.synth.body import SIDES
from doodles.motion.synth.contact import HOLD_BAND_BACK_LEG, HOLD_FROM_LEG
from doodles.motion.synth.flight import FlightPlan, plan_flight
from doodles.motion.synth.ik import REACH, planted_ankle, site_of, two_link_ik
from doodles.motion.synth.interp import keyed_between
from doodles.motion.synth.limits import (
    CATMULL_PEAK,
    MIN_GROUND_SHARE,
    ROTATION_SHARE,
    TUCK_MARGIN,
    body_radius,
    limit_key,
    min_rise_time,
    min_spin_time,
    reach_time,
)
from doodles.motion.synth.plans import LIFT_ZONE, ArcPlan, BackArcPlan, SpinPlan, lift_and_set
from doodles.motion.synth.pose import Draft, Pose, foot_points, keyed_absolute

if TYPE_CHECKING:
    from doodles.motion.synth.body import Body
    from doodles.motion.synth.fsm import ControllerRun

LIFT_MIN_LEG = 0.12          # a step's swing arc is at least this share of the leg high
HOLD_LEND = 0.6              # a state holding the key before lends at most this share
                             # of its time for that key to be reached whole (limit_keys)
BACK_APEX_U = 0.95           # a step backwards peaks this far through its swing ...
BACK_RISE_U = 0.3            # ... rising over at least this much of it ...
BACK_THIGH_DEG = 8.0         # ... no higher than a thigh this far forward of upright lifts it
ABSORB_PEAK = 2.0            # a landing's absorb, keyed 1 - (1 - s)^2, peaks at twice its mean
KEEP_SHARE = 0.4             # a state keeping its share keeps at most this of the ground's
                             # (borrowed: the rest for the wind-up)
LANDING_LEAD_LEG = 0.3       # a landing's feet reach at most this share of the leg ahead
                             # of where the body comes to rest over them (issue 16)
LANDING_MAX_POWER = 4.0      # the CoM slows as (1 - u)^p after touch-down, p at most this
                             # (fsm.landing_x)
OVER_RATE = 0.0              # a flight over a drawn top (a hop's) leaves the ground and comes
                             # down at this share of its mean speed along the ground (x_rates):
                             # straight up beside the near post, across at the top, straight
                             # down beside the far one, as over a box; with the push-off leaning
                             # only as the flight leaves (fsm._take_off_cap). 48 hand-made hats
                             # (8 sizes, 300-900 px/s, both ways; tuned on): more than 3 px under
                             # the bar 20 of 48 (847 px in all) at 0.3 -> 9 (371) at 0 (hop26;
                             # without the lean, 0.5 was worse than 0.3: 21, 921)


def schedule(run: ControllerRun, first: int, t_from: float) -> list[tuple[float, float]]:
    """State time bounds from `first` on, sharing [t_from, duration_s] by the fractions."""
    old = run.bounds[:first]
    fractions = run.fractions[first:]
    total = sum(fractions) or 1.0
    out, t = list(old), t_from
    for f in fractions:
        dt = (run.duration_s - t_from) * f / total
        out.append((t, t + dt))
        t += dt
    out[-1] = (out[-1][0], run.duration_s)
    return out


def flight_share_needed(run: ControllerRun, body: Body) -> float | None:
    """The share of the motion's time its flight needs (air_time_needed, with the
    authored state shares), or None for a motion that never flies. Worked out once per
    run: state_fractions and spin_outruns_drawing both read it."""
    fractions = [s.fraction for s in run.spec.states]
    air = [i for i in range(len(fractions)) if run.uses(i, "flight") is not None]
    if not air:
        return None
    return air_time_needed(run, body, air, fractions) / run.duration_s


def state_fractions(run: ControllerRun, need: float | None) -> list[float]:
    """The states' shares of the motion; a big or spinning jump's airborne states
    borrow time from its ground states (limits.py rule 2; the total stays the run's).
    `need` is flight_share_needed's."""
    out = [s.fraction for s in run.spec.states]
    air = [i for i in range(len(out)) if run.uses(i, "flight") is not None]
    planned = sum(out[i] for i in air)
    if need is None or planned >= 1.0:
        return out
    return borrowed(run, out, air, need)


def borrowed(run: ControllerRun, out: list[float], air: list[int], need: float) -> list[float]:
    """The states' shares `out` with the airborne states `air` taking `need` of the motion
    from the ground states, down to MIN_GROUND_SHARE for these (limits.py rule 2). Two
    keep their share, up to KEEP_SHARE of what the ground has: a landing's held crouch (param
    landing_hold: the last state; lent, a fast jump held it 2 frames and stood up within
    0.4 s of touch-down: issue 16, the crouch bottoms out and holds a beat) and a leap's
    catch (param catch_keeps_share: the state after the flight, where the trailing foot
    comes through to the lead one; lent, it swung 53-77 px in 2-3 frames)."""
    planned = sum(out[i] for i in air)
    share = min(max(planned, need), 1.0 - MIN_GROUND_SHARE)
    if share <= planned:
        return out
    kept = set()
    if need <= 1.0 - MIN_GROUND_SHARE:      # (one the governor slows anyway lends evenly:
        if run.param("landing_hold", 0.0):  # a fast leap's wind-up skated 0.54 m/s)
            kept.add(len(out) - 1)
        if run.param("catch_keeps_share", 0.0) and max(air) + 1 < len(out):
            kept.add(max(air) + 1)
    keep = min(sum(out[i] for i in kept), KEEP_SHARE * (1.0 - share))
    lend = 1.0 - planned - sum(out[i] for i in kept)
    scale = (1.0 - share - keep) / lend if lend > 1e-9 else 0.0
    hold = keep / sum(out[i] for i in kept) if kept else 1.0
    return [f * (share / planned if i in air else hold if i in kept else scale)
            for i, f in enumerate(out)]


def spin_outruns_drawing(run: ControllerRun, need: float | None) -> bool:
    """A spinning flight that cannot fit the drawn time even with all the time its ground
    states may lend it (rules 2 and 3): the governor will slow the motion anyway, so its
    tuck is not shrunk for the drawn time (limit_keys keeps the spinning keys whole). A
    flip drawn in 0.24 s (heldout 024), slowed x3.6, spun with its knees open at 62-120
    degrees (issue 16's second outside review). `need` is flight_share_needed's."""
    if need is None:
        return False
    air = [i for i in range(len(run.spec.states)) if run.uses(i, "flight") is not None]
    if not any(run.uses(i, "spin") is not None for i in air):
        return False
    return need > 1.0 - MIN_GROUND_SHARE


ESTIMATES = 3               # air_time_needed: the flight's need worked out this many times


def air_time_needed(run: ControllerRun, body: Body, air: list[int],
                    fractions: list[float]) -> float:
    """The shortest flight that keeps the CoM's rise and fall, and the spin, drawable.

    The rise is from the CoM as the push-off leaves it (the wind-up's keys as far as
    rule 1 reaches them in their time) to the apex as the body is posed there, and the
    fall from there to the CoM over the landing's keys: with a standing body's CoM and
    the first airborne key a leap's rise was taken as 101 px where it flew 153-178, and
    it left and landed 39-44 px a frame (issue 16). The keys' times depend on the
    flight's share, so the share is worked out again from the times it gives (ESTIMATES
    times, the longest kept: shorter ground states reach less far)."""
    need, shares = 0.0, fractions
    for _ in range(ESTIMATES):
        need = max(need, _air_time(run, body, air, shares))
        shares = borrowed(run, fractions, air, need / run.duration_s)
    return need


def _air_time(run: ControllerRun, body: Body, air: list[int], fractions: list[float]) -> float:
    """air_time_needed for one set of the states' shares."""
    m = run.motion
    last = run.run_of(air[0], "flight")
    total = sum(fractions) or 1.0
    spans = [run.duration_s * f / total for f in fractions]
    keys = _reached(run, body.pose.key, 0, last, spans)
    ratio = apex_ratio(run)
    take_off = keys[air[0] - 1] if air[0] > 0 else body.pose.key
    com_y = run.ground(m.start[0]) + _com_height(run, take_off)
    land_y = run.ground(m.end[0]) + _com_height(run, keys[last])
    apex_y = _apex_y(run, air[0], keys, spans, ratio)
    need = max(min_rise_time(apex_y - com_y, run.span * ratio) / ratio,
               min_rise_time(apex_y - land_y, run.span * (1 - ratio)) / (1 - ratio))
    spins = [i for i in air if run.uses(i, "spin") is not None]
    if spins:
        tuck = max(spins, key=lambda i: fractions[i])
        draft = Draft(run.skeleton, run.kfs[tuck])
        radius = TUCK_MARGIN * body_radius(run.skeleton, draft.relative_joints(),
                                           draft.relative_com())
        ramped = 0.5 * fractions[spins[0]] + 0.375 * fractions[spins[-1]] \
            + sum(fractions[i] for i in spins[1:-1])          # the full-rate equivalent
        need = max(need, min_spin_time(360.0 * max(1, m.loops), radius, run.span,
                                       ramped / sum(fractions[i] for i in air)))
    return need


def apex_ratio(run: ControllerRun) -> float:
    """How far through the flight its CoM peaks (as plan_flight clamps it)."""
    m = run.motion
    ratio = 0.5 if abs(run.span) < 1e-6 else (m.apex[0] - m.start[0]) / run.span
    return min(0.75, max(0.25, ratio))


def _reached(run: ControllerRun, entry: np.ndarray, first: int, last: int,
             spans: list[float]) -> list[np.ndarray]:
    """The keys of states first..last as limit_keys will reach them from `entry` in their
    spans (index j - first: state j's)."""
    keys = []
    for j in range(first, last + 1):
        entry = limit_key(run.skeleton, entry, run.kfs[j], spans[j])
        keys.append(entry)
    return keys


def _apex_y(run: ControllerRun, air0: int, keys: list[np.ndarray], spans: list[float],
            ratio: float, first: int = 0) -> float:
    """The CoM's height at the flight's top: the drawn apex, and (feet mode) as far above
    it as the body, posed there, reaches below its CoM (keys: _reached's from `first`;
    the body at the top is between its flight state's entry key and its key)."""
    last = run.run_of(air0, "flight")
    t_apex = sum(spans[air0:last + 1]) * ratio
    at = air0
    while at < last and t_apex > spans[at]:
        t_apex -= spans[at]
        at += 1
    w = min(1.0, t_apex / max(spans[at], 1e-9))
    k = at - first
    top = keys[k - 1] + (keys[k] - keys[k - 1]) * w if k > 0 else keys[k]
    return flight_apex(run, air0)[1] + feet_below_com(run, air0, top)


def take_off_speed(run: ControllerRun, launch: int, com_y: float) -> float:
    """How fast (px/s, up) the CoM will leave the ground after state `launch`, the state
    before the flight, with the CoM at height com_y there: the flight's half-parabola to
    its apex (estimated as air_time_needed does, from the planned states' times)."""
    air0 = launch + 1
    last = run.run_of(air0, "flight")
    spans = [b - a for a, b in run.bounds]
    keys = _reached(run, run.kfs[launch], air0, last, spans)
    ratio = apex_ratio(run)
    rise_s = ratio * (run.bounds[last][1] - run.bounds[air0][0])
    return 2.0 * (_apex_y(run, air0, keys, spans, ratio, first=air0) - com_y) / max(rise_s, 1e-9)


def limit_keys(run: ControllerRun, i: int, pose: Pose) -> None:
    """Approach the keyframes only as far as their time allows (limits.py rule 1); a
    flight's keyframes all at take-off, since its landing is planned with the last. A run
    with whole_spin keeps its spinning states' keys whole (the tuck of thesis A.2)."""
    if i in run.limited:
        return
    last = run.run_of(i, "flight") if run.uses(i, "flight") is not None else i
    entry = pose.key
    for j in range(i, last + 1):
        if not (run.whole_spin and run.uses(j, "spin") is not None):
            lend_to_reach(run, j, last, entry)
            # a landing's absorb is keyed fast first (fsm._absorbing: its speed at
            # touch-down twice its mean, not CATMULL_PEAK times: the arms swinging down
            # went 46-55 px a frame as the body still fell)
            share = ROTATION_SHARE * (CATMULL_PEAK / ABSORB_PEAK if run._absorbing(j) else 1.0)
            run.kfs[j] = limit_key(run.skeleton, entry, run.kfs[j],
                                   run.bounds[j][1] - run.bounds[j][0], share)
        entry = run.kfs[j]
        run.limited.add(j)


def lend_to_reach(run: ControllerRun, j: int, last: int, entry: np.ndarray) -> None:
    """A keyframe the next state only holds (a flip's CURL before SPIN: the same tuck) is
    reached whole, its state taking the time that needs from the holding state (up to
    HOLD_LEND of it), rather than shrunk by rule 1 and reached only as the hold ends. Drawn
    in 1-1.5 s, a flip's hands were 36-55 px off the shins through SPIN, an arm still
    overhead (issue 16, third outside review). The two states' span is unchanged, so the
    flight is too; the spin ramps up over the longer curl, as a body tucking spins faster."""
    k = j + 1
    if k > last or run.uses(j, "spin") is None or not np.array_equal(run.kfs[k], run.kfs[j]):
        return                     # (a spin's curl only: a wheel's RISE keeps its time)
    (a, b), (_, c) = run.bounds[j], run.bounds[k]
    need = reach_time(run.skeleton, entry, run.kfs[j])
    if need <= b - a:
        return
    moved = min(need - (b - a), HOLD_LEND * (c - b))
    run.bounds[j], run.bounds[k] = (a, b + moved), (b + moved, c)


def plan_spin(run: ControllerRun, i: int) -> SpinPlan:
    """thesis A.2: loops x 360 degrees; the turn ramps up over the first spinning state
    (the curl) and down over the last (the uncurl), done before its last quarter."""
    last = run.run_of(i, "spin")
    turn = run.spec.params.get("spin", "forward")
    if turn == "travel":      # a wheel turns towards where it goes (a cartwheel leftwards
        sign = 1.0 if run.motion.end[0] >= run.motion.start[0] else -1.0  # goes anticlockwise)
    else:                     # a flip turns by its kind (the loop's turn), whichever way it goes
        sign = 1.0 if turn == "forward" else -1.0
    loops = max(1, run.motion.loops)
    t0, full = run.bounds[i]
    ease, t1 = run.bounds[last] if last > i else (full, full)
    if last == i:
        full = t0
    t1 = ease + 0.75 * (t1 - ease)
    return SpinPlan(t0, t1, sign * 360.0 * loops, loops, full, ease)


def plan_arc(run: ControllerRun, i: int, pose: Pose) -> ArcPlan:
    """thesis A.3, Figure A.6: the drawn arc stretched to start at the swing foot; a step
    backwards (leftwards: the character faces right) reaches back instead (BackArcPlan)."""
    last = run.run_of(i, "swing_arc")
    m, side = run.motion, run.swing
    site = m.end[0]
    land = planted_ankle(run.skeleton, side, site, float(run.kfs[last][LINK[f"heel_{side}"]]),
                         run.ground)
    lift_px = max(0.0, -m.apex[1] - run.ground(m.apex[0]))
    leg = run.skeleton.leg_length(side)
    cap = run.param("lift_cap_leg_ratio", 0.45) * leg
    # a step lifts the foot clear of the ground however flat its arc was drawn (a nearly
    # flat arc dragged the swing toe along the ground: issue 16, planted feet and skate)
    low = run.param("lift_min_leg_ratio", LIFT_MIN_LEG) * leg
    height = min(max(lift_px * run.param("lift_scale", 1.0), low), cap)
    apex_u = 0.5 if abs(run.span) < 1e-6 else (m.apex[0] - m.start[0]) / run.span
    apex_u = min(0.85, max(0.15, apex_u))
    start = tuple(pose.joint(f"ankle_{side}"))
    pitches = (float(pose.key[LINK[f"heel_{side}"]]), float(run.kfs[last][LINK[f"heel_{side}"]]))
    lift_front = run.param("back_lift_front_u", 0.0)
    if run.dir < 0 and lift_front > 0.0:
        # a stomp backwards still stamps (review 5 F6): the knee hauled up in front first,
        # the foot at its top lift_front through the swing, then driven down and back to
        # land behind (the knee out in front is the point here, not a walk's fault)
        return ArcPlan(run.bounds[i][0], run.bounds[last][1], start, land, site, height,
                       lift_front, *pitches)
    if run.dir < 0:               # stepping backwards: the foot reaches back
        # going back with its lower point just clear of the ground (above contact.py's hold
        # band, so it is not held in front and lifted there), flat under the body, its
        # toes down as it reaches back; at its top no higher than back_lift_px (nor lower
        # than that clearance)
        n = BackArcPlan.SAMPLES
        reach = max([float(run.kfs[j][LINK[f"heel_{side}"]]) for j in range(i, last + 1)]
                    + [pitches[1]])     # (toes down as far as the swing's keyframes point them)
        lows = tuple(_ankle_over_low(run, side, BackArcPlan.pitch_between(
            pitches[0], reach, pitches[1], k / n)) for k in range(n + 1))
        plan = BackArcPlan(run.bounds[i][0], run.bounds[last][1], start, land, site, height,
                           BACK_APEX_U, *pitches, clear_px=(HOLD_FROM_LEG + HOLD_BAND_BACK_LEG)
                           * leg, reach_pitch=reach, lows=lows)
        # where (in the arc's progress) it passes the support foot: it rises from there
        support = float(pose.joint(f"ankle_{run.support}")[0])
        way = land[0] - start[0]
        passing = 0.0 if abs(way) < 1e-6 else min(max((support - start[0]) / way, 0.0), 1.0)
        passing = min(passing, BACK_APEX_U - BACK_RISE_U)
        # its top, behind the body, no lower than it goes clear of the ground under it
        # (the ends of the swing ease to no speed along the ground: no need there)
        least = max(plan.clear_over_line(k / n) for k in range(n + 1)
                    if LIFT_ZONE <= k / n <= 1.0 - LIFT_ZONE)
        top = min(height, back_lift_px(run, last, pose, start, land, BACK_APEX_U))
        return plan.shaped(max(top, least), passing)
    return ArcPlan(run.bounds[i][0], run.bounds[last][1], start, land, site, height,
                   apex_u, *pitches)


def _ankle_over_low(run: ControllerRun, side: str, pitch: float) -> float:
    """How far the ankle is above the lower of its heel and toe at this pitch."""
    heel, toe = foot_points(run.skeleton, side, (0.0, 0.0), pitch)
    return -min(heel[1], toe[1])


def back_lift_px(run: ControllerRun, last: int, pose: Pose, start: tuple[float, float],
                 land: tuple[float, float], apex_u: float) -> float:
    """How high a step backwards may lift its foot at its top (px above the swing's line):
    as high as the shin folds up behind a thigh BACK_THIGH_DEG forward of upright, the foot
    where the arc has it then (behind the hips, which stand over the feet's midpoint, at
    the height the last swing state's keyframe holds them or, as high as the support leg
    reaches, raised so the knee need not go farther forward: behaviours.hips_over_feet).
    The leg IK bends the knee forwards, and a foot raised higher there pushes the knee out in
    front of the hips: a forward step played backwards (issue 16)."""
    side, skel = run.swing, run.skeleton
    thigh, shin = skel.length(f"thigh_{side}"), skel.length(f"shin_{side}")
    x = start[0] + (land[0] - start[0]) * lift_and_set(apex_u)
    support = pose.joint(f"ankle_{run.support}")
    hip_x = 0.5 * (float(support[0]) + x)
    hip_y = float(support[1]) - float(Draft(skel, run.kfs[last]).relative(
        f"ankle_{run.support}")[1])
    reach = 0.999 * REACH * skel.leg_length(run.support)
    hip_y = max(hip_y, float(support[1]) + np.sqrt(max(reach * reach
                                                        - (hip_x - float(support[0])) ** 2, 0.0)))
    knee = thigh * np.sin(np.radians(BACK_THIGH_DEG))
    drop = BackArcPlan.leg_drop(thigh, shin, min(max(x - hip_x, knee - shin), knee + shin), knee)
    return float(hip_y - drop - (start[1] + (land[1] - start[1]) * apex_u))


def plan_landing(run: ControllerRun, i: int, pose: Pose) -> tuple[FlightPlan, dict[str, float]]:
    """thesis A.1: CoM from its take-off position, via the apex, to where it must be
    for the feet to land on the doodle's end point (both: midway between them; lead: the
    foot that lands first, the lower one, on it, the other then coming down beside it;
    support: the one foot on it); and where each landing foot lands."""
    last = run.run_of(i, "flight")
    lands_on = (run.uses(last, "flight") or {}).get("lands_on", "both")
    feet = (run.support,) if lands_on == "support" else SIDES
    keyed = run.kfs[last]
    down = (lowest_foot(run, keyed, feet),) if lands_on == "lead" else feet
    key = run.kfs[last] = reach_for_landing(run, i, last, pose, down)
    draft = Draft(run.skeleton, key)
    sites = {s: site_of(run.skeleton, s, tuple(draft.relative(f"heel_{s}")),
                        tuple(draft.relative(f"toe_{s}")), float(key[LINK[f"heel_{s}"]]))
             for s in feet}
    target = landing_target(run, last)
    root_x = target - sum(sites.values()) / len(sites)
    if lands_on == "lead":          # the foot that lands first (the lower one) on the end
        lead = lowest_foot(run, key, feet)
        root_x = target - sites[lead]
        feet = (lead,)              # ... and the other comes down beside it (plant_feet)
    root_y = max(planted_ankle(run.skeleton, s, root_x + sites[s],
                               float(key[LINK[f"heel_{s}"]]), run.ground)[1]
                 - draft.relative(f"ankle_{s}")[1] for s in feet)
    com = draft.relative_com()
    end = (root_x + com[0], root_y + com[1])
    apex = flight_apex(run, i)
    flown = target - run.motion.start[0]
    if feet_clear_apex(run, i) and abs(flown) > 1e-6:
        # the flight peaks as far through it as the drawn apex is through the doodle: the
        # wind-up carries the CoM ahead of the feet (54 px of a 120 px jump), and peaking
        # at the apex's own x peaked it at the clamp, a quarter of the way, the hips
        # rising 72 px in a frame and the governor slowing the whole jump x2.2 (issue 16)
        u = (apex[0] - run.motion.start[0]) / flown
        apex = (float(pose.com[0]) + u * (end[0] - float(pose.com[0])), apex[1])
    else:
        # the CoM lands short of where the keyframe put it (the feet reach ahead): the
        # flight keeps its shape, peaking as far through it as it did (so it falls as fast)
        was = end[0] - rest_offset(run, key, down) + rest_offset(run, keyed, down)
        if abs(was - pose.com[0]) > 1e-6:
            apex = (pose.com[0] + (apex[0] - pose.com[0]) * (end[0] - pose.com[0])
                    / (was - pose.com[0]), apex[1])
    t0, t1, margin = run.bounds[i][0], run.bounds[last][1], run.param("apex_margin_px", 8.0)
    rates = x_rates(run, i, last)
    plan = plan_flight(t0, t1, tuple(pose.com), end, apex, margin, x_rates=rates)
    if feet_clear_apex(run, i):    # the CoM that far above the drawn apex as the body at
        entry = run.entry_keys[i]          # (the tuck's legs as keyed: fsm._untucked)
        key = key_at(run, i, last, plan.t_apex,                # the top is tall below it
                     pose.key if entry is None else entry)
        lifted = (apex[0], apex[1] + feet_below_com(run, i, key))
        plan = plan_flight(t0, t1, tuple(pose.com), end, lifted, margin, x_rates=rates)
    return plan, {s: root_x + sites[s] for s in feet}


def landing_target(run: ControllerRun, last: int) -> float:
    """Where along the ground (x) the flight ending in state `last` comes down: the
    doodle's end, or (its flight's lands_at: first) the end of the doodle's first part: a
    skip's hop comes down where its hat ends, and the step after it (swing_arc) onto the
    spike's end (issue 16: the hop landed on the spike's end, the other foot beside it)."""
    m = run.motion
    if (run.uses(last, "flight") or {}).get("lands_at") == "first" and m.parts:
        return float(m.parts[0][2])
    return float(m.end[0])


def lowest_foot(run: ControllerRun, key: np.ndarray, feet: tuple[str, ...]) -> str:
    """The foot of `key` whose heel or toe is lowest (the one a leap lands on first)."""
    draft = Draft(run.skeleton, key)
    return min(feet, key=lambda s: min(draft.relative(f"heel_{s}")[1],
                                       draft.relative(f"toe_{s}")[1]))


def end_offset(run: ControllerRun, feet: tuple[str, ...]) -> float:
    """Where the body comes to rest after its landing: its CoM's x from the feet's sites'
    mean, as the last keyframe stands over them; or over them (0) after a crouch held a
    beat (param landing_hold: jump.yaml), whose keyframe leans the CoM 23-35 px ahead of
    the feet: the legs take the hips back over them, and the recovery rises straight up."""
    if run.param("landing_hold", 0.0):
        return 0.0
    return rest_offset(run, run.kfs[-1], feet)


def rest_offset(run: ControllerRun, key: np.ndarray, feet: tuple[str, ...]) -> float:
    """The body posed as `key` with its feet planted: its CoM's x from their sites' mean."""
    draft = Draft(run.skeleton, key)
    sites = [site_of(run.skeleton, s, tuple(draft.relative(f"heel_{s}")),
                     tuple(draft.relative(f"toe_{s}")), float(key[LINK[f"heel_{s}"]]))
             for s in feet]
    return float(draft.relative_com()[0]) - sum(sites) / len(sites)


def landing_lead(run: ControllerRun, i: int, last: int, pose: Pose) -> float:
    """How far (px, along the travel) the CoM goes on after touch-down, slowing to rest over
    the feet (thesis A.1 LANDING keeps the ground-contact velocity and absorbs it): at the
    flight's speed slowing evenly to 0 by the motion's end, at most LANDING_LEAD_LEG (or the
    controller's param landing_lead_leg). A landing that goes on at landing_keep of that
    speed (the travel's bounce: doodles/motion/synth/bounce.py) reaches as far ahead as the
    CoM goes by the motion's end, slowing evenly to that share, so it ends over the feet."""
    t0, t1 = run.bounds[i][0], run.bounds[last][1]
    target = landing_target(run, last)
    speed = run.dir * (target - float(pose.com[0])) / max(t1 - t0, 1e-9) \
        * x_rates(run, i, last)[1]                    # (as it comes down)
    after = max(run.duration_s - t1, 0.0)
    keep = run.param("landing_keep", 0.0)
    lead = min(max(speed, 0.0) * after * (1.0 + keep) / 2.0,
               run.param("landing_lead_leg", LANDING_LEAD_LEG)
               * run.skeleton.leg_length(run.support))
    # (never so short that the glide after touch-down cannot keep the flight's speed:
    # fsm.landing_x slows no more steeply than (1 - u)^LANDING_MAX_POWER)
    return min(lead, max(_past_top(run, i, last, target),
                         max(speed, 0.0) * after / LANDING_MAX_POWER))


def over_top(run: ControllerRun, i: int, last: int) -> bool:
    """Does the flight of states i..last tuck its feet over a drawn top (a hop's bar,
    behaviours.tuck)?"""
    return run.motion.top is not None and any(run.uses(j, "tuck") is not None
                                              for j in range(i, last + 1))


def x_rates(run: ControllerRun, i: int, last: int) -> tuple[float, float]:
    """The flight's speed along the ground at take-off and touch-down, in shares of its
    mean (FlightPlan.x_rates): uniform (thesis 4.3.2: no air drag), but over a drawn top
    it rises beside the near end and comes down beside the far one, going across at the
    top, at OVER_RATE (SPEC 5: the hat is drawn over the thing to hop over; review 7 F3:
    at its mean speed the body came down inside the hat, its hips 10-52 px inside the far
    post and its legs through the bar's far end)."""
    return (OVER_RATE, OVER_RATE) if over_top(run, i, last) else (1.0, 1.0)


def _past_top(run: ControllerRun, i: int, last: int, target: float) -> float:
    """How far the CoM may still go on after touch-down for a flight over a drawn top (a
    hop's tucked flight over its bar, behaviours.tuck): so far as keeps it past the top's
    far end when it comes down (SPEC 5: a child draws the hat over the thing to hop over;
    review 7 F3: 23-35 px short of the end, the body came down inside the hat, its hips
    10-52 px inside the far post and its free leg through the bar; coming down at
    OVER_RATE of its speed a hop needs little room to keep it); inf for other flights."""
    m = run.motion
    if m.top is None or not over_top(run, i, last):
        return float("inf")
    far = m.top[1] if run.dir > 0 else m.top[0]
    return max(run.dir * (target - far), 0.0)


def reach_for_landing(run: ControllerRun, i: int, last: int, pose: Pose,
                      feet: tuple[str, ...]) -> np.ndarray:
    """The flight's last keyframe with its landing feet's ankles moved along the ground's
    direction (alike, as high under the hips as keyed; the legs by IK) so that at touch-down
    the feet are landing_lead() ahead of where the body will stand over them: the CoM then
    goes on the way it flew and comes to rest over the feet, instead of stopping dead and
    springing back (issue 16: a jump landed with its CoM 12 px past its feet, a flip's
    crouch put it 35 px past, and both went back against the travel as they stood up). The
    hips are as high at touch-down as the keyframe has them, so the fall is absorbed as
    before. Leftwards the body, facing right, reaches back."""
    key = run.kfs[last]
    # (a landing that goes on, landing_keep, ends over the feet and on: bounce.py)
    stand = 0.0 if run.param("landing_keep", 0.0) else end_offset(run, feet)
    want = stand - run.dir * landing_lead(run, i, last, pose)
    draft = Draft(run.skeleton, key)
    ankles = {s: tuple(draft.relative(f"ankle_{s}")) for s in feet}

    def reached(shift: float) -> np.ndarray:          # the landing legs only (a leap's
        absolute = keyed_absolute(key, 0.0)           # trailing one keeps its keyframe)
        for s in feet:
            thigh, shin = two_link_ik((0.0, 0.0), (ankles[s][0] + shift, ankles[s][1]),
                                      run.skeleton.length(f"thigh_{s}"),
                                      run.skeleton.length(f"shin_{s}"))
            absolute[LINK[f"thigh_{s}"]], absolute[LINK[f"shin_{s}"]] = thigh, shin
        rel, out = relative_angles(absolute), key.copy()
        for s in feet:
            for link in (LINK[f"thigh_{s}"], LINK[f"shin_{s}"]):
                out[link] += (rel[link] - out[link] + 180.0) % 360.0 - 180.0
        return out

    def miss(shift: float) -> float:
        return rest_offset(run, reached(shift), feet) - want

    if abs(miss(0.0)) < 0.05:
        return key
    far = run.skeleton.leg_length(run.support)
    lo, hi = -far, far
    m_lo, m_hi = miss(lo), miss(hi)
    if m_lo * m_hi > 0:                     # out of reach: as near as the legs allow
        return reached(lo if abs(m_lo) < abs(m_hi) else hi)
    for _ in range(24):
        mid = 0.5 * (lo + hi)
        m_mid = miss(mid)
        if (m_mid > 0) == (m_lo > 0):
            lo, m_lo = mid, m_mid
        else:
            hi = mid
    return reached(0.5 * (lo + hi))


def flight_apex(run: ControllerRun, i: int) -> tuple[float, float]:
    """Where the flight from state i peaks (world, y up), before thesis A.1's raise: the
    doodle's apex; for a spin, its loops' centre if known (issue 16: the body spins where
    the loops are drawn), else the apex, but never so low that the tucked body (or the
    star) would touch the ground (a hand-made or help-card cartwheel, which has no loop
    centre, turned its star into the ground under a hat lower than about 170 px)."""
    m = run.motion
    last = run.run_of(i, "flight")
    spins = [j for j in range(i, last + 1) if run.uses(j, "spin") is not None]
    if not spins:
        target = landing_target(run, last)
        lo, hi = sorted((m.start[0], target))
        if target != m.end[0] and not lo <= m.apex[0] <= hi:
            return (lo + hi) / 2, -m.apex[1]    # (a skip's hop: over the hat it flies)
        return m.apex[0], -m.apex[1]
    tuck = max(spins, key=lambda j: run.spec.states[j].fraction)
    draft = Draft(run.skeleton, run.kfs[tuck])
    radius = TUCK_MARGIN * body_radius(run.skeleton, draft.relative_joints(),
                                       draft.relative_com())
    cx, cy = m.apex if m.centre is None else m.centre
    return cx, max(-cy, run.ground(cx) + radius + run.param("apex_margin_px", 8.0))


def feet_clear_apex(run: ControllerRun, i: int) -> bool:
    """Is the drawn apex the path the feet clear (config.yaml motion.jump_apex: feet), not
    the CoM's peak (jump_apex: com, thesis A.1)? A spinning flight (a flip, a cartwheel)
    is placed by its loops instead."""
    spins = any(run.uses(j, "spin") is not None for j in range(i, run.run_of(i, "flight") + 1))
    return not spins and default_config().motion.jump_apex == "feet"


def _com_height(run: ControllerRun, key: np.ndarray) -> float:
    """How high the CoM of the body posed as `key` is above its lowest point (its feet)."""
    draft = Draft(run.skeleton, key)
    return float(draft.relative_com()[1] - draft.relative_joints()[:, 1].min())


def feet_below_com(run: ControllerRun, i: int, key: np.ndarray) -> float:
    """How far the body posed as `key` reaches below its CoM (px; 0 in thesis mode)."""
    if not feet_clear_apex(run, i):
        return 0.0
    draft = Draft(run.skeleton, key)
    return float(draft.relative_com()[1] - draft.relative_joints()[:, 1].min())


def key_at(run: ControllerRun, first: int, last: int, t: float, entry: np.ndarray) -> np.ndarray:
    """The keyed pose at time t of a flight (states first..last, keyframes limited at
    take-off, entered from `entry`), as fsm.evaluate interpolates it."""
    j = next((k for k in range(first, last + 1) if t <= run.bounds[k][1]), last)
    start, end = run.bounds[j]
    s = min(1.0, max(0.0, (t - start) / max(end - start, 1e-9)))
    p1 = entry if j == first else run.kfs[j - 1]
    before = run.entry_keys[first - 1] if first > 0 else None
    p0 = (entry if before is None else before) if j == first \
        else (entry if j == first + 1 else run.kfs[j - 2])
    p3 = run.kfs[(j + 1) % len(run.kfs)]
    return keyed_between(p0, p1, run.kfs[j], p3, s)
