"""The ground against the body: feet and hands kept out of the floor, and touch-down.

thesis A.1: a flight ends when the feet touch the ground where the doodle ends; nothing
ever goes through the floor (issue 3: no toe or heel more than 1 px below the ground).
"""

from __future__ import annotations

import math
from collections.abc import Collection
from typing import TYPE_CHECKING

from doodles.character.skeleton import LINK, centre_of_mass, joint_positions, relative_angles
from doodles.motion.synth.body import SIDES, clearance
from doodles.motion.synth.ik import (
    REACH,
    hips_within_reach,
    leg_reach,
    planted_ankle,
    rings_meet,
    site_of,
    two_link_ik,
)
from doodles.motion.synth.interp import smoothstep
from doodles.motion.synth.pose import Draft, Pose, foot_points, solve

if TYPE_CHECKING:
    from doodles.motion.synth.fsm import ControllerRun

CONTACT_TOL_PX = 0.5
LANDING_TOL_PX = 2.0         # a landing foot this close to its planned site has landed
ARM_CLEAR_PX = 0.5           # a hand stays this far above the ground
KNEE_CLEAR_PX = 0.5          # ... and every knee a leg IK bends (keep_planted, clear_floor)
KNEE_FIT_STEPS = 24          # the hips raised to that by bisection, to 2^-24 of the way
KNEE_ASIDE_GRID = 32         # ... or moved aside (_knees_aside): the first clear place of these
HOLD_FROM_LEG = 0.06         # a free foot lower than this share of the leg (5.4 cm at leg =
                             # 90 cm) does not travel along the ground (issue 16: foot skate)
HOLD_BAND_LEG = 0.15          # ... and catches up with where it is keyed over this much more
HOLD_BAND_BACK_LEG = 0.03    # ... a step backwards' swing foot over this much (it goes
                             # back under the body just clear of the ground: plans.
                             # BackArcPlan; held up to the wider band it rose in front of
                             # the hips, the knee thrown forwards: issue 16)
HOLD_BAND_MIN_LEG = 0.005    # ... a foot kept lower than the band's top (highest_px) over
                             # what it can rise, at least this much
HOLD_SPIN_DEG = 20.0         # ... unless the body has turned this far (a flip's spin)
HOLD_LAG_LEG = 0.15          # a held foot lags its keyed place by at most this share of the
                             # leg (a body leaving faster than its legs reach drags it)
LOW_BLEND_PX = 6.0           # a foot's lower point: heel or toe, blended over this height
PEEL = 1.0                   # ... rising this many px per px pulled beyond it
RISE = 1.2 * HOLD_FROM_LEG / HOLD_LAG_LEG   # ... and, held, this many px per px the body
                             # pulls away (or is still to come): clear of the ground before
                             # it is dragged (a take-off) or over its place before it comes
                             # down onto it (a landing) (issue 16: foot skate)
STRAIGHT_PX = 0.05           # a planted leg this close to its full reach is held straight
MEET_ROUND = 8.0             # ... by hips going round its reach at most this many times as far
                             # as the least move that brings the other foot within reach (the
                             # legs at least 7 degrees apart: nearer parallel, the rings' crossing
                             # runs away from the hips)
FLIGHT_SWITCH = (0.25, 0.75)  # a flight's low feet are held at take-off, let go by the middle
                             # of these shares of the airborne time, held at the landing site
                             # again from its end


def clear_floor(run: ControllerRun, draft: Draft, pose: Pose, free: tuple[str, ...]) -> Pose:
    """A foot in the air that would scrape the floor (a hill, a step's edge) bends its
    leg out of the way (the CoM stays on its parabola); if the leg cannot and no foot
    is planted, the whole body is lifted."""
    given = dict(draft.targets)
    for side in free:
        sink = -clearance(pose, run.ground, (side,))
        if sink > 0:
            ankle = pose.joint(f"ankle_{side}")
            draft.targets[side] = (float(ankle[0]), float(ankle[1]) + sink + 0.25)
    if draft.targets != given:
        pose = solve(draft)
        sink = -clearance(pose, run.ground, free)
        if sink > 0 and not draft.sites:
            assert draft.root is not None          # solve() placed the hips
            draft.root = (draft.root[0], draft.root[1] + sink)
            pose = solve(draft)
        draft.targets = given
    return _free_knees_up(run, draft, pose, free)


def _free_knees_up(run: ControllerRun, draft: Draft, pose: Pose,
                   free: tuple[str, ...]) -> Pose:
    """A knee in the air never under the ground either (seventh review F2: thighs' long
    thighs, folded for a flip's landing, put the knee 6-7 px under the floor the frame
    before the feet touched, UNCURL): the hips go up by the least that clears it, every
    foot left where it is (the legs straighten to reach it: _knees_up), so the feet touch
    down where and when they did. Only a leg the IK bends as solve() does (knee towards
    +x) is re-solved; a keyed leg bent the other way (a flip's, turned) is left as keyed."""
    assert draft.root is not None                  # solve() placed the hips
    legs = {side: draft.targets[side] for side in draft.sites if side in draft.targets}
    for side in free:
        ankle = (float(pose.joint(f"ankle_{side}")[0]), float(pose.joint(f"ankle_{side}")[1]))
        if math.dist(_ik_knee(run, pose.root, ankle, side),
                     pose.joint(f"knee_{side}")) < 1e-3 * run.skeleton.leg_length(side):
            legs[side] = ankle
    if not legs or _knee_low(run, draft.root, legs) <= 0.0:
        return pose
    given = dict(draft.targets)
    _knees_up(run, draft, legs)
    draft.targets.update(legs)
    pose = solve(draft)
    draft.targets = given
    return pose


def clear_arms(run: ControllerRun, pose: Pose, placed: Collection[str] = ()) -> Pose:
    """Long arms never reach through the floor (a landing crouch, a flip's take-off), nor
    rest on it: a free hand keyed lower than twice the 5 cm band (HOLD_FROM_LEG of the
    leg) is eased up to pass above the band, never lower than its top (the arm bent at
    the elbow, two-link IK, elbow back), as a swinging foot clears the ground
    (hold_low_feet). It rested on the floor under the keyed hand and slid along it as the
    arm swung: the reach character's arms, twice its legs, swung up through its crouch
    before a cartwheel (REACH), slid 15-18 px a frame along the floor for 2 frames (issue
    16). Eased in from twice the band (the height drawn a parabola in the keyed one's,
    meeting it with the same slope), the elbow bends no faster than it did at the floor.
    Only a motion that plants a hand (the wheel, synth/wheel.py) puts one on the ground.
    Arms keyed higher are left exactly as keyed (the default's always), and the arms a
    behaviour placed itself (`placed`: Draft.placed_arms) as placed."""
    skel, ground = run.skeleton, run.ground
    absolute = list(pose.absolute)
    shoulder = pose.joint("neck")
    ease = 2.0 * HOLD_FROM_LEG * skel.leg_length("l")
    for side in SIDES:
        if side in placed:
            continue
        upper, lower = LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]
        hand = pose.joint(f"hand_{side}")
        floor = ground(float(hand[0])) + ARM_CLEAR_PX
        above = (float(hand[1]) - floor) / ease
        if above >= 1.0:
            continue
        lifted = floor + 0.5 * ease * (1.0 + max(above, 0.0) ** 2)
        bent_up, bent_low = two_link_ik((-shoulder[0], shoulder[1]), (-hand[0], lifted),
                                        skel.lengths[upper], skel.lengths[lower])
        absolute[upper], absolute[lower] = -bent_up, -bent_low
    if absolute == list(pose.absolute):
        return pose
    joints = joint_positions(skel, pose.root, absolute)
    key, rel = pose.key.copy(), relative_angles(absolute)
    for side in SIDES:
        for link in (LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]):
            key[link] += (rel[link] - key[link] + 180.0) % 360.0 - 180.0
    return Pose(pose.root, tuple(absolute), joints, key, centre_of_mass(skel, joints),
                pose.spin)


def touched_down(run: ControllerRun, pose: Pose) -> bool:
    """The landing feet are on the ground where the doodle ends (thesis A.1); a foot
    touching down short of that only scrapes (its leg bends: clear_floor)."""
    landing = tuple(run.landing_sites) or SIDES
    if clearance(pose, run.ground, landing) >= CONTACT_TOL_PX:
        return False
    for side, site in run.landing_sites.items():
        pitch = float(pose.key[LINK[f"heel_{side}"]])
        got = site_of(run.skeleton, side, tuple(pose.joint(f"heel_{side}")),
                      tuple(pose.joint(f"toe_{side}")), pitch)
        if abs(got - site) > LANDING_TOL_PX:
            return False
    return True


def hold_low_feet(run: ControllerRun, i: int, t: float, draft: Draft,
                  sides: tuple[str, ...] = SIDES, highest_px: float | None = None) -> None:
    """A free foot near the ground stays over the place it left (or is about to land on):
    it moves along the ground only as it rises clear of it (issue 16: the foot-skate ratio,
    a foot below 5 cm moving faster than 0.5 m/s, is 0). Feet on a planned path (the
    swing arc, a catch) and planted feet are left as they are. Runs on the draft, so the
    legs' IK reaches for the held feet (a take-off pushes off, a landing reaches ahead)."""
    leg = run.skeleton.leg_length
    for side in sides:
        if side in draft.sites or side in draft.held:
            continue
        draft.held.add(side)
        ankle = draft.targets.get(side)
        if ankle is None:
            assert draft.root is not None          # the behaviours placed the hips
            rel = draft.relative(f"ankle_{side}")
            ankle = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
        pitch = float(draft.key[LINK[f"heel_{side}"]])
        heel, toe = foot_points(run.skeleton, side, ankle, pitch, draft.spin)
        height = min(heel[1] - run.ground(heel[0]), toe[1] - run.ground(toe[0]))
        band = _hold_band(run, i, side)
        if highest_px is not None:
            band = min(band, max(highest_px / leg(side) - HOLD_FROM_LEG, HOLD_BAND_MIN_LEG))
        g = smoothstep((height - HOLD_FROM_LEG * leg(side)) / (band * leg(side)))
        # a turning body lets go (the leg IK bends the knee towards +x, not the body's front)
        turned = abs((draft.spin + 180.0) % 360.0 - 180.0)
        g = max(g, smoothstep(turned / HOLD_SPIN_DEG))
        if g >= 1.0:
            continue
        anchor: float | None
        if side in draft.guided:
            anchor = _guided_anchor(run, side, draft.guided[side], pitch, draft.spin)
        else:
            anchor, release = _anchor(run, i, t, side, pitch, draft.spin)
            g = max(g, release)
        if anchor is not None:
            # a foot the body pulls away from peels off the ground: it lags at most
            # HOLD_LAG_LEG of the leg and rises as it is pulled beyond that
            lag = HOLD_LAG_LEG * leg(side)
            held = min(max(anchor, ankle[0] - lag), ankle[0] + lag)
            top = (HOLD_FROM_LEG + band) * leg(side)
            peel = min(PEEL * abs(anchor - held), top)
            # a foot held while the body pulls away from it rises off the ground as it is
            # pulled (from the ground, where the keyed foot would sink into it), so it
            # is clear before the leg drags it; one still short of where it lands is as
            # high above the ground as it has to go
            rise = min(RISE * abs(anchor - ankle[0]), top) - height
            x, y = held + (ankle[0] - held) * g, ankle[1] + max(peel, rise) * (1.0 - g)
            # out of the leg's reach the foot rises straight up onto it (pointing the leg
            # at a target out of reach would drag the foot along the ground)
            reach = REACH * 0.999 * (run.skeleton.length(f"thigh_{side}")
                                     + run.skeleton.length(f"shin_{side}"))
            if draft.root is not None:             # (a swing arc's: before the hips)
                rx, ry = draft.root
                if _landing_foot(run, i, side):
                    # a flight's landing foot, held (at its take-off place or its landing
                    # site), goes no farther from the hips than keyed (the knee bent as
                    # keyed): short of its site it rises onto the keyed leg's circle and
                    # comes down onto the site as the body arrives over it. Pulled onto
                    # the site at the keyed height, the leg straightened to reach it and
                    # the knee swung 70-110 px a frame for a few ms near full reach (the
                    # body still 28-44 px short of the site as its feet came within the
                    # hold band: long low jumps backwards, which the governor slowed
                    # x1.5-2.0 for it; thesis A.1: the feet land where the doodle ends).
                    # The longer of the keyed leg and the target's (a hop's foot the tuck
                    # lifts towards the hips and plans down onto the site, behaviours.tuck):
                    # held to the lifted one, the hop's foot landed 3.3 px short of the
                    # doodle's end (stress 198 #4, its foot keyed under the hips)
                    rel = draft.relative(f"ankle_{side}")
                    keyed = math.hypot(float(rel[0]), float(rel[1]))
                    reach = min(reach, max(keyed, math.hypot(ankle[0] - rx, ankle[1] - ry)))
                dx = min(max(x - rx, -0.99 * reach), 0.99 * reach)
                x, y = rx + dx, max(y, ry - math.sqrt(reach * reach - dx * dx))
            draft.targets[side] = (x, y)


def keep_planted(run: ControllerRun, draft: Draft) -> None:
    """Planted feet are drawn where they are planted: the hips go no farther from a
    planted foot's ankle target than its leg reaches (ik.hips_within_reach), however
    they were placed. Out of reach, the leg IK points the straight leg at its target
    and the foot is drawn short of it, floating and drifting as the hips move: the
    blend of the hips from where the last move left them (the first 0.12 s of a move),
    a stiff walk's hips on its straight support leg (its other foot landing or rolling
    onto its toes), a wind-up's lean. A leap's ANTICIPATE after a stiff walk drawn in
    0.12 s had its planted toe 0.4-0.8 px above the ground, drifting 0.3-1.1 px a frame
    as its heel came down (0.54 m/s: issue 16's foot-skate count, stress 223). Hips
    within reach are left where they are. Then no planted knee under the ground
    (_knees_up: the hips raised as little as clears them)."""
    if draft.root is None or not draft.sites:
        return
    planted = {side: draft.targets[side] for side in draft.sites if side in draft.targets}
    _within_reach(run, draft, planted)
    _knees_up(run, draft, planted)


def _within_reach(run: ControllerRun, draft: Draft,
                  planted: dict[str, tuple[float, float]]) -> None:
    """keep_planted's reach: the hips no farther from a planted ankle than its leg."""
    assert draft.root is not None
    reach = {side: leg_reach(run.skeleton, side) for side in planted}
    gap = {side: math.dist(draft.root, planted[side]) - reach[side] for side in planted}
    out = [side for side in planted if gap[side] > 1e-6]
    if not out:
        return
    # a leg the hips were put at full reach of (a stiff walk's straight support leg) stays
    # straight: the hips go round its reach to where the other leg reaches too ...
    straight = [side for side in planted if side not in out and gap[side] > -STRAIGHT_PX]
    least = hips_within_reach(run.skeleton, draft.root, planted, lower=False)
    if len(out) == 1 and len(straight) == 1:
        a, b = straight[0], out[0]
        met = rings_meet(draft.root, planted[a], reach[a], planted[b], reach[b])
        # ... unless that is far round: with the feet close together the rings cross
        # along the line square to the one between them, and a toe's height of
        # difference put the crossing 44 px to one side (a one-frame jump of the whole
        # body, stress 223's stiff walk; the governor slowed it x25.9 to no avail)
        if met is not None and math.dist(met, draft.root) <= (
                MEET_ROUND * math.dist(least, draft.root) + 1e-6):
            draft.root = met
            return
    # ... else they move the least way that brings every planted foot within reach
    draft.root = least


def _knee_low(run: ControllerRun, root: tuple[float, float],
              planted: dict[str, tuple[float, float]]) -> float:
    """How far the lower planted knee is under KNEE_CLEAR_PX over the ground (the legs'
    IK as pose.solve does it, knee forward; negative: clear)."""
    worst = -math.inf
    for side, ankle in planted.items():
        kx, ky = _ik_knee(run, root, ankle, side)
        worst = max(worst, run.ground(kx) + KNEE_CLEAR_PX - ky)
    return worst


def _ik_knee(run: ControllerRun, root: tuple[float, float], ankle: tuple[float, float],
             side: str) -> tuple[float, float]:
    """Where pose.solve's leg IK puts the knee for these hips and ankle."""
    thigh = run.skeleton.length(f"thigh_{side}")
    angle, _ = two_link_ik(root, ankle, thigh, run.skeleton.length(f"shin_{side}"))
    r = math.radians(angle)
    return root[0] + thigh * math.sin(r), root[1] + thigh * math.cos(r)


def _top_at(run: ControllerRun, x: float, planted: dict[str, tuple[float, float]]) -> float:
    """The highest the hips go at x with every planted foot within its leg's reach."""
    top = math.inf
    for side, (ax, ay) in planted.items():
        reach = leg_reach(run.skeleton, side)
        top = min(top, ay + math.sqrt(max(reach * reach - (x - ax) ** 2, 0.0)))
    return top


def _knees_aside(run: ControllerRun, root: tuple[float, float],
                 planted: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """Hips that no rise lifts a planted knee clear from (one leg straight, the other
    folded under them: thighs' 110 px thigh on a 23 px shin, feet a stride apart after a
    step, its knee 8.9 px under the floor in a backward leap's wind-up, review 9 N5) go
    along the straight leg's reach towards its foot, as high as every leg reaches, by the
    least that clears the knees: the folded leg then leans, its knee forward over the
    ground. As they were if no place on the way to that foot clears them."""
    x, y = root
    tops = {side: ay + math.sqrt(max(leg_reach(run.skeleton, side) ** 2 - (x - ax) ** 2, 0.0))
            for side, (ax, ay) in planted.items()}
    straight = min(tops, key=lambda side: tops[side])
    far = planted[straight][0]
    if len(planted) < 2 or abs(far - x) < 1e-9:
        return root

    def at(u: float) -> tuple[float, float]:
        px = x + (far - x) * u
        return px, _top_at(run, px, planted)

    # the first clear place on a grid (nearer the straight leg's foot its own knee folds
    # under the hips in turn), then the least way to it by bisection
    first = next((k for k in range(1, KNEE_ASIDE_GRID + 1)
                  if _knee_low(run, at(k / KNEE_ASIDE_GRID), planted) <= 0.0), None)
    if first is None:
        return root
    low, high = (first - 1) / KNEE_ASIDE_GRID, first / KNEE_ASIDE_GRID
    for _ in range(KNEE_FIT_STEPS):
        mid = 0.5 * (low + high)
        if _knee_low(run, at(mid), planted) > 0.0:
            low = mid
        else:
            high = mid
    return at(high)


def _knees_up(run: ControllerRun, draft: Draft,
              planted: dict[str, tuple[float, float]]) -> None:
    """No knee of a planted leg under the ground, in any move (seventh review F2): the
    hips go up, straight, as little as lifts every planted knee clear of the floor.
    A long thigh on a short shin (thighs: 110 px on 23) folded into a deep crouch (a
    jump's wind-up and landing, a flip's, the cartwheel's REACH) swings its knee forward
    and down below the ankle: 6-10 px under the floor. The hips, not the knee's side:
    the leg's other solution (knee back) mirrors the knee across the hip-ankle line,
    as low for hips over the feet, and a knee bent backwards is not a person's. Raising
    the hips straightens the legs, which lifts the knee towards the hip-ankle line (over
    the ground); never past the reach of any planted leg (straight there). Hips whose
    knees clear the ground are left where they are (every bundled character's but
    thighs')."""
    assert draft.root is not None
    x, y = draft.root
    if _knee_low(run, (x, y), planted) <= 0.0:
        return
    top = math.inf                    # the highest the hips go with every foot reached
    for side, (ax, ay) in planted.items():
        reach = leg_reach(run.skeleton, side)
        top = min(top, ay + math.sqrt(max(reach * reach - (x - ax) ** 2, 0.0)))
    if top <= y:
        draft.root = _knees_aside(run, (x, y), planted)
        return
    low, high = y, top
    if _knee_low(run, (x, high), planted) > 0.0:
        # (no height clears it: as straight as they go, then towards the straight leg)
        draft.root = _knees_aside(run, (x, high), planted)
        return
    for _ in range(KNEE_FIT_STEPS):   # the least rise that clears (the knee rises with it)
        mid = 0.5 * (low + high)
        if _knee_low(run, (x, mid), planted) > 0.0:
            low = mid
        else:
            high = mid
    draft.root = (x, high)


def _hold_band(run: ControllerRun, i: int, side: str) -> float:
    """The share of the leg over which a low free foot is let go (HOLD_BAND_LEG; a step
    backwards' swing foot, on its arc, HOLD_BAND_BACK_LEG)."""
    if run.dir < 0 and side == run.swing and run.uses(i, "swing_arc") is not None:
        return HOLD_BAND_BACK_LEG
    return HOLD_BAND_LEG


def _low_offset(run: ControllerRun, side: str, pitch: float, spin: float,
                then_pitch: float) -> float:
    """How far the ankle must move for the foot's lower point (heel or toe) at `pitch` to
    stand where it stood at `then_pitch` (a foot pitching as it lifts does not drag it)."""
    now = foot_points(run.skeleton, side, (0.0, 0.0), pitch, spin)
    then = foot_points(run.skeleton, side, (0.0, 0.0), then_pitch)
    # the lower of the two, blended over LOW_BLEND_PX of height (a foot pitching through
    # flat hands over from heel to toe without a jump)
    heel = smoothstep(0.5 + (now[1][1] - now[0][1]) / LOW_BLEND_PX)
    return heel * (then[0][0] - now[0][0]) + (1.0 - heel) * (then[1][0] - now[1][0])


def _guided_anchor(run: ControllerRun, side: str, path: tuple[float, float, float, float, float],
                   pitch: float, spin: float) -> float:
    """A planned path's low foot is held where it left, then (between FLIGHT_SWITCH of
    its progress) where it will land."""
    x0, p0, x1, p1, u = path
    w = smoothstep((u - FLIGHT_SWITCH[0]) / (FLIGHT_SWITCH[1] - FLIGHT_SWITCH[0]))
    a = x0 + _low_offset(run, side, pitch, spin, p0)
    b = x1 + _low_offset(run, side, pitch, spin, p1)
    return a + (b - a) * w


def _landing_foot(run: ControllerRun, i: int, side: str) -> bool:
    """Does this foot land on a planned site of the flight state i belongs to (a flight that
    does not spin: a flip's or a wheel's turn lets its feet go, HOLD_SPIN_DEG)?"""
    return (run.flight_state is not None and side in run.landing_sites
            and run.spin is None and run.wheel is None
            and run.flight_state <= i <= run.run_of(run.flight_state, "flight"))


def _anchor(run: ControllerRun, i: int, t: float, side: str, pitch: float,
            spin: float) -> tuple[float | None, float]:
    """The ankle x a low free foot is held at (None: as keyed), and how far it is let go
    to where it is keyed (0 held .. 1 free): its lower point (heel or toe) where it was
    last planted; in a flight, handed over from there to its landing site around the top,
    or, with no landing site (a leap's trailing foot), let go there."""
    lifted = None
    for k in range(i, -1, -1):
        feet = run.entry_feet[k]
        foot = None if feet is None else feet[side]
        if foot is not None and foot.planted:
            lifted = foot.ankle[0] + _low_offset(run, side, pitch, spin, foot.pitch)
            break
    if run.flight is None or run.flight_state is None or i < run.flight_state:
        return lifted, 0.0
    fl = run.flight
    site = run.landing_sites.get(side)
    land = None if site is None else planted_ankle(run.skeleton, side, site, pitch, run.ground)[0]
    if i > run.run_of(run.flight_state, "flight"):
        return land, 0.0
    u = (t - fl.t0) / max(fl.t1 - fl.t0, 1e-9)
    lo, hi = FLIGHT_SWITCH
    mid = 0.5 * (lo + hi)
    if u <= mid:                  # let go of the take-off by the middle of the flight ...
        return lifted, smoothstep((u - lo) / (mid - lo))
    if land is None:              # ... a foot with no landing site stays let go ...
        return None, 1.0
    return land, 1.0 - smoothstep((u - mid) / (hi - mid))     # ... and the others land
