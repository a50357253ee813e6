"""A cartwheel on the ground: hand, hand, foot, foot (issue 16, fifth outside review F3).

The body turns a whole turn over its hands, which go down to the ground one after the
other and stay where they were put; the feet leave one after the other and come down one
after the other on the far side, centred on the doodle's end (SPEC 5: the feet land where
the pen went). It was a star turned in the air above the hat, no hand lower than 62 px.

The plan (made once, on entering the first state that runs the `wheel` behaviour) gives
the body's turn over the states that run it, where each hand and foot is planted and
over which part of the turn, and how wide the legs are spread. Each frame the hips are
put where the limbs holding the body up put them (each support's tip as keyed, at its
place on the ground, blended over the turn as the weight passes from one to the next:
the way a wheel rolls over its spokes), then moved the least way that keeps every
planted hand within its arm's reach and every planted foot within its leg's; planted
arms are posed by two-link IK onto their hands' places, planted legs by the leg IK.

What the drawn height means: the hat's top is how high the feet go as they pass over,
the body upside down on straight arms over its hands (SPEC 5: "the apex is the height
the character's feet clear at the top"), within reach of a body standing on its hands:
the legs are spread as wide as puts the ankles there, from nearly together (the highest a
body on its hands can put its feet) to a wide straddle (the lowest with straight arms;
lower would need the arms bent or the head on the ground). Higher or lower hats are done
as high or as low as that reaches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from doodles.character.skeleton import LINK
from doodles.motion.synth.body import SIDES
from doodles.motion.synth.contact import ARM_CLEAR_PX
from doodles.motion.synth.ik import leg_reach, planted_ankle, two_link_ik
from doodles.motion.synth.interp import smoothstep
from doodles.motion.synth.pose import Draft, Pose, foot_points, keyed_absolute

if TYPE_CHECKING:
    from doodles.motion.synth.fsm import ControllerRun

# The turn (degrees: 0 upright at the start, 360 upright at the end). The hips go over
# on two paths, handed from one to the other as the weight passes from the feet to the
# hands and back: standing over the front foot (the trunk folding down towards the hands,
# the foot behind kicking up), and upside down on the hands, the shoulders on the trunk's
# line over the hand with the weight as it passes from the first to the second (an
# inverted pendulum on straight arms); then over the foot down first (the one that left
# first), the other coming down last. A doodle shorter than a child's cartwheel puts the
# hands nearer the feet: the body folds more and goes over more steeply, with the feet
# still where the pen went. Which limb is down when is planned from that path: a hand is
# put down once its shoulder is within its reach, a foot leaves once the hips go out of
# its leg's (but not before the first hand is down), and comes down once they are in it.
ON_HANDS_DEG = (140.0, 175.0)  # the hips go from the feet's path onto the hands' over this
                              # part of the turn (and back over its mirror, 360 - these)
FOLD_LEG = 0.85              # over the feet the hips this share of the leg's reach high
FOLD_AHEAD_LEG = 0.35        # ... and this share of the leg past the foot along the travel
SPREAD_DEG = (10.0, 80.0)    # the legs' spread from the trunk's line: nearly together .. a
                             # wide straddle (the reach of a body on straight arms)
LAND_GAP_LEG = 0.6           # the feet come down this share of the leg apart, about the end
HANDS_APART_MIN = 10.0       # the hands at least this far apart (px) ...
HAND_FROM_FOOT_LEG = 0.5     # ... and each this share of the leg from its foot at least
ARM_STRAIGHT = 0.98          # upside down the arms this share of their length (not locked)
ARM_REACH = 0.995            # a planted arm no straighter than this share of its length
DOWN_REACH = 0.97            # a limb goes down once its place is this share of its reach away
UP_REACH = 0.99              # ... and leaves once it would be farther than this share
APPROACH_DEG = 70.0          # a foot comes down onto its place over this much of the turn,
HAND_APPROACH_DEG = 100.0    # ... a hand (from overhead) over this much
HAND_LEAVE_DEG = 100.0       # ... and goes back up overhead over this much
LEAVE_DEG = 70.0             # ... and goes back to its keyed place over this much (a foot
                             # left on the ground swings up to the star: 200 px)
LAND_FIRST_BY_DEG = 300.0    # the foot over first is down by this point of the turn
LAST_APPROACH_DEG = 100.0    # the foot down last comes over and down over this much
LAST_AFTER_DEG = 60.0        # the foot down last comes down at least this long after the
LAND_LAST_DEG = 300.0        # first, and not before this point of the turn (the body over)
ORDER_DEG = 20.0             # the second hand down, and the first up, this long after the
                             # other's (hand, hand, then foot, foot)
KICK_DEG = (20.0, 80.0)      # the foot behind is down until, and lifted by
TURN_EASE = 0.4             # the turn's share eased in and out (the rest at an even rate)
SETTLE_FROM = 0.6            # a foot this near down (of its blend) eases onto its place
CLEAR_SLOPE = 1.5            # a foot off its place this many px up for each px away ...
CLEAR_LEG = 0.15             # ... up to this share of the leg (the 5 cm band is 0.056)
PROJECTIONS = 16             # alternating projections onto the planted limbs' reaches


@dataclass(frozen=True)
class WheelPlan:
    """One cartwheel: the turn from t0 to t1 (sign: +1 clockwise on screen, the way a
    wheel rolling rightwards turns), each limb's place on the ground (ankle targets for
    the feet, hand points for the hands, world px y up) and when it is down, the arms'
    length upside down, the hips at the start and at the end, and the legs' spread."""

    t0: float
    t1: float
    sign: float
    feet: dict[str, tuple[str, tuple[float, float]]]     # role -> (side, ankle target)
    pitch: dict[str, float]                              # ... the foot's pitch there
    site: dict[str, float]                               # ... and its site (flat ankle x)
    hands: dict[str, tuple[str, tuple[float, float]]]    # role -> (side, hand point)
    # role -> (approach from, planted from, planted to, lifted by), degrees of the turn
    timing: dict[str, tuple[float | None, float, float, float]]
    arm_px: float                     # shoulder to the hand with the weight, upside down
    root0: tuple[float, float]        # the hips as the push-off leaves them
    root1: tuple[float, float]        # ... and standing on both feet at the end
    spread_deg: float
    top_px: float              # how high the ankles are planned to be upside down
    first: int                 # the states it runs over (the first ends upside down)
    last: int
    key0: np.ndarray           # the pose it starts from (the push-off's end), the top's
    top_key: np.ndarray        # (the legs spread for the drawn height) and coming up's,
    over_key: np.ndarray       # whole (rule 1 of limits.py is the governor's here)

    def turn_at(self, t: float) -> float:
        """Degrees of the turn done at time t (0 .. 360): partly eased in and out (the
        push-off's swing goes on into it; it comes up onto its feet slowing), at most
        1 + TURN_EASE / 2 times its mean rate: the feet go round 200-280 px from the hand
        or foot the body turns on."""
        u = min(1.0, max(0.0, (t - self.t0) / max(self.t1 - self.t0, 1e-9)))
        return 360.0 * ((1.0 - TURN_EASE) * u + TURN_EASE * smoothstep(u))

    def contact(self, role: str, turn: float) -> tuple[float, bool]:
        """(0 free as keyed .. 1 on its place, planted?) for a limb at this point."""
        approach, down, up, lifted = self.timing[role]
        if turn < down:
            return (0.0 if approach is None else _ramp(turn, approach, down)), False
        if turn <= up:
            return 1.0, True
        return 1.0 - _ramp(turn, up, lifted), False


def _ramp(turn: float, a: float | None, b: float | None) -> float:
    if a is None or b is None:
        return 1.0
    return smoothstep((turn - a) / max(b - a, 1e-9))


def _star(run: ControllerRun, key: np.ndarray, spread: float) -> np.ndarray:
    """The wheel's keyframe with its legs spread `spread` degrees either side of the trunk
    (the forward one keeps its sign), straight."""
    out = key.copy()
    for side in SIDES:
        link = LINK[f"thigh_{side}"]
        out[link] = math.copysign(spread, out[link] if out[link] != 0 else
                                  (1.0 if side == run.swing else -1.0))
    return out


def _on_hands(draft: Draft, at: tuple[float, float], arm_px: float,
              turn: float, sign: float) -> tuple[float, float]:
    """The hips of the body (draft, turned) with its shoulders arm_px from `at`, on the
    trunk's line: an inverted pendulum on straight arms."""
    a = math.radians(sign * turn)
    neck = draft.relative("neck")
    return (at[0] - arm_px * math.sin(a) - float(neck[0]),
            at[1] - arm_px * math.cos(a) - float(neck[1]))


def _hips(plan: WheelPlan, draft: Draft, turn: float) -> tuple[float, float]:
    """The hips before the limbs' reach is kept: over the front foot, on the hands, over
    the foot down first, handed over from path to path (ON_HANDS_DEG)."""
    hand1, hand2 = plan.hands["hand_first"][1], plan.hands["hand_second"][1]
    shift = smoothstep((turn - ON_HANDS_DEG[0]) / (360.0 - 2.0 * ON_HANDS_DEG[0]))
    on = (hand1[0] + (hand2[0] - hand1[0]) * shift, hand1[1] + (hand2[1] - hand1[1]) * shift)
    hands = _on_hands(draft, on, plan.arm_px, turn, plan.sign)
    lo, hi = ON_HANDS_DEG
    if turn <= 180.0:
        w = smoothstep((turn - lo) / (hi - lo))
        fold, v = plan.feet["foot_front"][1], smoothstep(turn / 180.0)
        start = plan.root0
        over = _over(draft, fold, plan.sign)
        feet = (start[0] + (over[0] - start[0]) * v, start[1] + (over[1] - start[1]) * v)
    else:
        w = smoothstep((360.0 - turn - lo) / (hi - lo))
        fold, v = plan.feet["land_first"][1], smoothstep((turn - 180.0) / 180.0)
        over = _over(draft, fold, -plan.sign)
        feet = (over[0] + (plan.root1[0] - over[0]) * v, over[1] + (plan.root1[1] - over[1]) * v)
    return feet[0] + (hands[0] - feet[0]) * w, feet[1] + (hands[1] - feet[1]) * w


def _over(draft: Draft, ankle: tuple[float, float], ahead: float) -> tuple[float, float]:
    """The hips folded over a foot: FOLD_LEG of its reach high, a little on the way."""
    leg = draft.skeleton.leg_length("l")
    return ankle[0] + ahead * FOLD_AHEAD_LEG * leg, ankle[1] + FOLD_LEG * leg


def plan_wheel(run: ControllerRun, i: int, pose: Pose) -> WheelPlan:
    """The cartwheel from state i over the states after it that run `wheel` (see the
    module's docstring), entered from `pose`. State i ends upside down: its keyframe's
    legs are spread to put the ankles at the drawn height."""
    last = run.run_of(i, "wheel")
    m, skel = run.motion, run.skeleton
    sign = 1.0 if m.end[0] >= m.start[0] else -1.0
    entry = run.entry_feet[i]
    assert entry is not None                      # set leaving the state before
    # the feet stay as the push-off left them (on their toes) until they leave
    feet_ankle = {s: planted_ankle(skel, s, entry[s].site, entry[s].pitch, run.ground)
                  for s in SIDES}
    # which limb is which: the foot keyed ahead along the travel pushes off last and lands
    # last; the hand reaching the travel's way (the body turning towards it) goes down first
    keyed = Draft(skel, run.kfs[i])
    front = max(SIDES, key=lambda s: sign * float(keyed.relative(f"ankle_{s}")[0]))
    back = run.other(front)
    star = Draft(skel, run.kfs[i], spin=90.0 * sign)
    first = min(SIDES, key=lambda s: float(star.relative(f"hand_{s}")[1]))
    # the feet come down about the doodle's end, the one over first behind
    gap = LAND_GAP_LEG * skel.leg_length(front)
    end = float(m.end[0])
    land_first = planted_ankle(skel, back, end - sign * gap / 2.0, 0.0, run.ground)
    land_last = planted_ankle(skel, front, end + sign * gap / 2.0, 0.0, run.ground)
    # the hands between the last foot to leave and the first to come down, as far apart as
    # the arms are keyed upside down, but each far enough from its foot to go over it
    upside = Draft(skel, run.kfs[i], spin=180.0 * sign)
    apart = abs(float(upside.relative("hand_l")[0]) - float(upside.relative("hand_r")[0]))
    span = sign * (land_first[0] - feet_ankle[front][0])
    apart = max(HANDS_APART_MIN, min(apart, span - 2.0 * HAND_FROM_FOOT_LEG
                                     * skel.leg_length(front)))
    mid = 0.5 * (feet_ankle[front][0] + land_first[0])
    arm = skel.length(f"upper_arm_{first}") + skel.length(f"lower_arm_{first}")
    arm_px = math.sqrt(max((ARM_STRAIGHT * arm) ** 2 - (apart / 2.0) ** 2, 1.0))
    hands = {}
    for role, s, off in (("hand_first", first, -0.5), ("hand_second", run.other(first), 0.5)):
        x = mid + sign * off * apart
        hands[role] = (s, (x, run.ground(x) + ARM_CLEAR_PX + 0.05))
    # the legs' spread by bisection: the ankles' height upside down falls as it widens
    drawn = -m.apex[1] - run.ground(m.apex[0])

    def top_of(key: np.ndarray) -> float:
        d = Draft(skel, key, spin=180.0 * sign)
        ankles = sum(float(d.relative(f"ankle_{s}")[1]) for s in SIDES) / 2.0
        return ARM_CLEAR_PX + arm_px + ankles - float(d.relative("neck")[1])

    lo, hi = SPREAD_DEG
    for _ in range(30):
        half = 0.5 * (lo + hi)
        if top_of(_star(run, run.kfs[i], half)) > drawn:
            lo = half
        else:
            hi = half
    spread = 0.5 * (lo + hi)
    run.kfs[i] = _star(run, run.kfs[i], spread)
    # standing at the end: over the feet's middle, as high as the last key's legs reach
    stand = Draft(skel, run.kfs[last])
    reach = leg_reach(skel, front)
    rise = min(-min(float(stand.relative(f"ankle_{s}")[1]) for s in SIDES),
               math.sqrt(max(reach ** 2 - (gap / 2.0) ** 2, 1.0)))
    root1 = (0.5 * (land_first[0] + land_last[0]), 0.5 * (land_first[1] + land_last[1]) + rise)
    feet = {"foot_back": (back, feet_ankle[back]), "foot_front": (front, feet_ankle[front]),
            "land_first": (back, land_first), "land_last": (front, land_last)}
    pitch = {"foot_back": entry[back].pitch, "foot_front": entry[front].pitch,
             "land_first": 0.0, "land_last": 0.0}
    site = {"foot_back": entry[back].site, "foot_front": entry[front].site,
            "land_first": end - sign * gap / 2.0, "land_last": end + sign * gap / 2.0}
    plan = WheelPlan(run.bounds[i][0], run.bounds[last][1], sign, feet, pitch, site, hands, {},
                     arm_px, pose.root, root1, spread, top_of(run.kfs[i]), i, last,
                     pose.key.copy(), run.kfs[i].copy(), run.kfs[last].copy())
    return replace(plan, timing=_timing(run, plan))


def _timing(run: ControllerRun, plan: WheelPlan
            ) -> dict[str, tuple[float | None, float, float, float]]:
    """When each limb is down, from the hips' path (sampled each degree): a hand once its
    shoulder is within DOWN_REACH of its reach, until it would be beyond UP_REACH; the
    feet on the far side where, within reach, the turning body brings each nearest its
    place as keyed (it comes down turning with the body, not swung across to it)."""
    skel = run.skeleton
    turns = np.arange(0.0, 361.0, 1.0)
    near: dict[str, list[float]] = {role: [] for role in (*plan.feet, *plan.hands)}
    keyed: dict[str, list[float]] = {"land_first": [], "land_last": []}
    for turn in turns:
        draft = Draft(skel, _key_at(run, plan, float(turn)), spin=plan.sign * turn)
        hips = _hips(plan, draft, float(turn))
        for role in keyed:
            side, at = plan.feet[role]
            rel = draft.relative(f"ankle_{side}")
            keyed[role].append(math.dist((hips[0] + float(rel[0]), hips[1] + float(rel[1])),
                                         at))
        neck = draft.relative("neck")
        shoulder = (hips[0] + float(neck[0]), hips[1] + float(neck[1]))
        for role, (side, at) in plan.hands.items():
            arm = skel.length(f"upper_arm_{side}") + skel.length(f"lower_arm_{side}")
            near[role].append(math.dist(shoulder, at) / arm)
        for role, (side, at) in plan.feet.items():
            near[role].append(math.dist(hips, at) / leg_reach(skel, side))

    def first(role: str, below: float, lo: float, hi: float) -> float:
        for turn, share in zip(turns, near[role], strict=True):
            if lo <= turn <= hi and share <= below:
                return float(turn)
        return hi

    def leaves(role: str, lo: float, hi: float) -> float:
        for turn, share in zip(turns, near[role], strict=True):
            if lo <= turn <= hi and share > UP_REACH:
                return float(turn)
        return hi

    h1 = first("hand_first", DOWN_REACH, 60.0, 175.0)
    h2 = max(first("hand_second", DOWN_REACH, 60.0, 200.0), h1 + ORDER_DEG)
    # the front foot pushes off as the second hand takes the weight (or sooner, if the
    # hips go out of its reach)
    front_up = max(min(leaves("foot_front", 0.0, 180.0), h2 + 5.0), h1 + 5.0)
    def nearest(role: str, lo: float, hi: float) -> float:
        best = [(gap, float(turn)) for turn, gap, share in
                zip(turns, keyed[role], near[role], strict=True)
                if lo <= turn <= hi and share <= DOWN_REACH]
        return min(best)[1] if best else first(role, DOWN_REACH, lo, hi)

    b_down = nearest("land_first", 195.0, LAND_FIRST_BY_DEG)
    h2_up = max(leaves("hand_second", 181.0, 300.0), b_down + 5.0)
    h1_up = min(max(leaves("hand_first", 160.0, 300.0), h2 + ORDER_DEG), h2_up - ORDER_DEG)
    a_down = nearest("land_last", max(b_down + LAST_AFTER_DEG, LAND_LAST_DEG), 352.0)
    return {"foot_back": (None, 0.0, KICK_DEG[0], KICK_DEG[1]),
            "foot_front": (None, 0.0, front_up, front_up + LEAVE_DEG),
            "hand_first": (max(h1 - HAND_APPROACH_DEG, 0.0), h1, h1_up,
                           h1_up + HAND_LEAVE_DEG),
            "hand_second": (max(h2 - HAND_APPROACH_DEG, 0.0), h2, h2_up,
                            h2_up + HAND_LEAVE_DEG),
            "land_first": (max(b_down - APPROACH_DEG, 180.0), b_down, 360.0, 360.0),
            "land_last": (max(a_down - LAST_APPROACH_DEG, b_down), a_down, 360.0, 360.0)}


def _wrap(deg: float) -> float:
    return (deg + 180.0) % 360.0 - 180.0


def _limb_ik(draft: Draft, limb: str, side: str, base: tuple[float, float],
             target: tuple[float, float]) -> tuple[float, float]:
    """The keyframe channels (relative angles) of one limb reaching `target` from `base`
    in the body as drafted (two-link IK: a leg's knee forwards, an arm's elbow backwards
    as contact.clear_arms bends it)."""
    skel = draft.skeleton
    upper, lower = (("thigh", "shin") if limb == "leg" else ("upper_arm", "lower_arm"))
    iu, il = LINK[f"{upper}_{side}"], LINK[f"{lower}_{side}"]
    if limb == "leg":
        up, low = two_link_ik(base, target, skel.lengths[iu], skel.lengths[il])
    else:
        up, low = two_link_ik((-base[0], base[1]), (-target[0], target[1]),
                              skel.lengths[iu], skel.lengths[il])
        up, low = -up, -low
    # absolute = parent + offset + sign * relative (skeleton.LINK_TABLE): thigh and upper
    # arm 180, -1 from the pelvis and the chest; shin +1, forearm -1 from them
    parent = keyed_absolute(draft.key, draft.spin)[LINK["pelvis" if limb == "leg" else "chest"]]
    return parent + 180.0 - up, (low - up if limb == "leg" else up - low)


def _set_limb(draft: Draft, limb: str, side: str, rel: tuple[float, float]) -> None:
    upper, lower = (("thigh", "shin") if limb == "leg" else ("upper_arm", "lower_arm"))
    for link, value in ((LINK[f"{upper}_{side}"], rel[0]), (LINK[f"{lower}_{side}"], rel[1])):
        keyed = float(draft.key[link])         # the angle nearest the keyed one, not wrapped
        draft.set_key(link, keyed + _wrap(value - keyed))


def _key_at(run: ControllerRun, plan: WheelPlan, turn: float) -> np.ndarray:
    """The keys by the turn alone, not the states' own interpolation: from the push-off to
    the top (upside down), then to coming up, so that the limbs this behaviour places (in
    the state's key as it ends) are not the next state's start."""
    if turn <= 180.0:
        a, b, w = plan.key0, plan.top_key, smoothstep(turn / 180.0)
    else:
        a, b, w = plan.top_key, plan.over_key, smoothstep(turn / 180.0 - 1.0)
    return a + (b - a) * w


def _limb_at(run: ControllerRun, plan: WheelPlan, role: str, turn: float) -> tuple[float, float]:
    """A limb's channels on its place at this point of the turn (the hips on their path):
    what one coming down turns to by the time it is down, or one leaving turns from."""
    draft = Draft(run.skeleton, _key_at(run, plan, turn), spin=plan.sign * turn)
    hips = _root(plan, draft, turn)
    if role.startswith("hand"):
        side, at = plan.hands[role]
        neck = draft.relative("neck")
        return _limb_ik(draft, "arm", side, (hips[0] + float(neck[0]),
                                             hips[1] + float(neck[1])), at)
    side, at = plan.feet[role]
    return _limb_ik(draft, "leg", side, hips, at)


def _within(centre: tuple[float, float], reach: float, p: tuple[float, float]
            ) -> tuple[float, float] | None:
    d = math.dist(centre, p)
    if d <= reach or d < 1e-9:
        return None
    return (centre[0] + (p[0] - centre[0]) * reach / d,
            centre[1] + (p[1] - centre[1]) * reach / d)


def _root(plan: WheelPlan, draft: Draft, turn: float) -> tuple[float, float]:
    """The hips on their path (_hips), moved the least way that keeps every planted limb
    within its reach; a limb coming down or leaving counts as its reach plus twice that
    as far as it is from being down, so that the hips are drawn in as it comes (they
    would jump as it is planted out of reach)."""
    skel = draft.skeleton
    root = _hips(plan, draft, turn)
    neck = draft.relative("neck")
    rings = []
    for role, (side, at) in (*plan.feet.items(), *plan.hands.items()):
        share, planted = plan.contact(role, turn)
        if share <= 0.0:
            continue
        if role.startswith("hand"):
            reach = ARM_REACH * (skel.length(f"upper_arm_{side}")
                                 + skel.length(f"lower_arm_{side}"))
            centre = (at[0] - float(neck[0]), at[1] - float(neck[1]))   # for the hips
        else:
            reach, centre = leg_reach(skel, side), at
        rings.append((centre, reach * (1.0 + 2.0 * (1.0 - smoothstep(share)))))
    for _ in range(PROJECTIONS):
        moved = False
        for centre, reach in rings:
            got = _within(centre, reach, root)
            if got is not None:
                root, moved = got, True
        if not moved:
            break
    return root


def pose_wheel(run: ControllerRun, plan: WheelPlan, t: float, draft: Draft) -> None:
    """The frame at time t: the turn, the hips on the supports, the limbs on the ground."""
    turn = plan.turn_at(t)
    draft.key = _key_at(run, plan, turn)
    draft.spin = plan.sign * turn
    draft._rel = None
    tips: dict[str, tuple[str, str, tuple[float, float]]] = {}
    for role, (side, at) in plan.feet.items():
        tips[role] = (side, f"ankle_{side}", at)
    for role, (side, at) in plan.hands.items():
        tips[role] = (side, f"hand_{side}", at)
    root = _root(plan, draft, turn)
    neck = draft.relative("neck")
    limbs: dict[str, tuple[str, tuple[float, float], float, bool]] = {}
    for role, (side, joint, at) in tips.items():
        share, planted = plan.contact(role, turn)
        if share <= 0.0:
            continue
        u = smoothstep(share)
        if joint.startswith("ankle"):             # a foot on the ground is flat on it,
            link = LINK[f"heel_{side}"]          # whichever way the body has turned (one
            _, down, up, _ = plan.timing[role]   # coming down or leaving: as it is there)
            at_turn = turn if planted else (down if turn < down else up)
            was = float(draft.key[link])
            draft.set_key(link, was + _wrap(plan.pitch[role] - plan.sign * at_turn - was) * u)
        limbs[role] = (side, at, u, planted)
    draft.root = root
    # the wheel places its own feet (contact.hold_low_feet would hold one coming down
    # over where it last stood, the other side of the wheel)
    draft.held.update(SIDES)
    shoulder = (root[0] + float(neck[0]), root[1] + float(neck[1]))
    for role, (side, at, u, planted) in limbs.items():
        limb = "arm" if role.startswith("hand") else "leg"
        if planted and limb == "leg":         # the leg IK holds it (fsm: keep_planted)
            draft.targets[side] = at
            draft.sites[side] = plan.site[role]
        elif planted:
            _set_limb(draft, limb, side, _limb_ik(draft, limb, side, shoulder, at))
        else:
            # coming down or leaving, in the body's own angles: from (or to) as keyed, to
            # (or from) how it is on its place as it goes down (or leaves); it turns with
            # the body rather than being swung across to the ground
            _, down, up, _ = plan.timing[role]
            on = _limb_at(run, plan, role, down if turn < down else up)
            keyed = (float(draft.key[LINK[("thigh" if limb == "leg" else "upper_arm")
                                          + "_" + side]]),
                     float(draft.key[LINK[("shin" if limb == "leg" else "lower_arm")
                                          + "_" + side]]))
            _set_limb(draft, limb, side, (keyed[0] + _wrap(on[0] - keyed[0]) * u,
                                          keyed[1] + _wrap(on[1] - keyed[1]) * u))
            if limb == "leg":                 # (a foot leaving turns with the body)
                _foot_clear(run, draft, side, at, u if turn < down else 0.0)
            else:
                _hand_clear(run, draft, side, shoulder, at)


def _foot_clear(run: ControllerRun, draft: Draft, side: str, at: tuple[float, float],
                u: float) -> None:
    """A foot coming down or leaving goes up and down over its place, not along the
    ground (the foot-skate rule: bench/synthesis_check.py): near its place (u past
    SETTLE_FROM, coming down) its ankle eases onto it in the world, not with the turning
    body (it would touch down still moving), and its lower point is at least CLEAR_SLOPE
    px above the ground for each px its ankle is from its place, up to CLEAR_LEG of the
    leg; lower, the leg IK lifts it there."""
    assert draft.root is not None
    rel = draft.relative(f"ankle_{side}")
    ankle = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
    w = smoothstep((u - SETTLE_FROM) / (1.0 - SETTLE_FROM))
    ankle = (ankle[0] + (at[0] - ankle[0]) * w, ankle[1] + (at[1] - ankle[1]) * w)
    pitch = float(draft.key[LINK[f"heel_{side}"]])
    heel, toe = foot_points(draft.skeleton, side, ankle, pitch, draft.spin)
    low = min(heel[1] - run.ground(heel[0]), toe[1] - run.ground(toe[0]))
    need = min(CLEAR_SLOPE * abs(ankle[0] - at[0]), CLEAR_LEG * draft.skeleton.leg_length(side))
    draft.targets[side] = (ankle[0], ankle[1] + max(need - low, 0.0))


def _hand_clear(run: ControllerRun, draft: Draft, side: str, shoulder: tuple[float, float],
                at: tuple[float, float]) -> None:
    """A hand coming down or leaving touches the ground only on its place (it would rest
    on the floor, contact.clear_arms, and slide along it there): CLEAR_SLOPE px up for
    each px it is from its place, up to CLEAR_LEG of the leg; lower, the arm reaches
    (two-link IK) for the point that high over where it is."""
    assert draft.root is not None
    rel = draft.relative(f"hand_{side}")
    hand = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
    need = run.ground(hand[0]) + ARM_CLEAR_PX + min(CLEAR_SLOPE * abs(hand[0] - at[0]),
                                                    CLEAR_LEG * draft.skeleton.leg_length(side))
    if hand[1] < need:
        _set_limb(draft, "arm", side, _limb_ik(draft, "arm", side, shoulder, (hand[0], need)))
