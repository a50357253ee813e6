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

How it moves (wheel21, what kept the first version off main: a knee 25-43 px through
the floor, a foot skating 5-7 frames, the body lying on the ground, the CoM 6-12 px back,
x1.85 drawn in 1 s): the hips' path is tabulated each degree of the turn, made to go
only the way of the travel and smoothed, and moved on where the CoM would go back; a
limb off the ground swings between its contacts in the body's own angles (a cubic from
how it leaves its place to how it goes down on the next), drawn over its place and above
the foot-skate band near the ground; the turn's pace follows its fastest joint, so that
no joint is faster than it must be anywhere round (issue 3's 40 px a frame).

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

from doodles.character.skeleton import JOINT, LINK
from doodles.motion.synth.body import SIDES
from doodles.motion.synth.contact import ARM_CLEAR_PX
from doodles.motion.synth.governor import STEP_FPS, TARGET_STEP_PX
from doodles.motion.synth.ik import leg_reach, planted_ankle, two_link_ik
from doodles.motion.synth.interp import hermite, smoothstep
from doodles.motion.synth.pose import Draft, Pose, foot_points, keyed_absolute, solve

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
OFF_HANDS_REACH = 1.2        # the weight stays on the hands until the first foot is down
                             # if that foot is this share of its reach from its place then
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
TURN_EASE = 0.25            # the turn's share eased in and out (the rest at an even rate)
SETTLE_DEG = 25.0            # a foot this near leaving or going down (degrees of the
                             # turn) is drawn over its place
CLEAR_SLOPE = 1.5            # a foot off its place this many px up for each px away ...
CLEAR_LEG = 0.15             # ... up to this share of the leg (the 5 cm band is 0.056),
CLEAR_BAND_LEG = 0.08        # and above the 5 cm band (this share of the leg) once it is
CLEAR_OFF_PX = 0.2           # this far off its place (it would skate, low, going to it)
HAND_RISE_DEG = 8.0          # a hand rises to above the band over this much of the turn
CLOCK_DEG = np.arange(0.0, 361.0, 3.0)  # the turn's pace is measured this often (deg)
CLOCK_SMOOTH_DEG = 8        # the turn's pace (_timed) smoothed over this either side,
CLOCK_FLOOR = 0.3            # ... and no faster than this share of its mean slowness
TOP_LINGER = 1.0             # upside down up to this much more time a degree (_lingered)
TOP_LINGER_DEG = 45.0        # ... tapering off over this either side of the top
LINGER_SPEED_SHARE = 0.8     # ... while its fastest joint stays under this share of the limit
                             # (as sampled each 3 degrees: a foot's pop off the ground is
                             # faster between; at the whole limit, x1.0 drawn in 2.4 s at 39.9)
DESCENT_DEG = 50.0           # the leading foot comes down from the top over this at least
RELEASE_DEG = 20.0           # a foot leaving lets the hips go over this much of the turn
SWING_RATE_CAP = 1.0         # a swing ends no faster than this times its mean rate
PATH_DEG = np.arange(0.0, 361.0, 1.0)   # the hips' path is tabulated each degree ...
PATH_SMOOTH_DEG = 20         # ... and smoothed over this much either side (along the
PATH_SMOOTH_Y_DEG = 8        # travel; up and down less: upside down it is on straight arms)
TOP_KEEP_DEG = 30.0
HANDS_DEG = (130.0, 230.0)   # the hands' places within reach of the path over this
REACH_SLOPE = 0.015          # ... and out of it this share more of the reach a degree
PROJECTIONS = 16             # alternating projections onto the planted limbs' reaches


# a limb's swing off the ground: (from, to) degrees of the turn and, at both ends, its
# two channels (thigh and shin, or upper and lower arm) and their rates per degree
Swing = tuple[float, float, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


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
    path: tuple[np.ndarray, np.ndarray] | None = None     # the hips each degree (_hips)
    # "leg_l", "arm_r", ...: the limb's swings between its contacts, each (from, to, its
    # channels and their rates per degree at both ends): _swings
    swings: dict[str, list[Swing]] | None = None
    clock: np.ndarray | None = None   # the share of the time at each degree (_timed)
    # off the hands onto the foot down first over this part of the turn (_supported; the
    # mirror of ON_HANDS_DEG, or ending as that foot is down, whichever is later)
    off_hands: tuple[float, float] = (360.0 - ON_HANDS_DEG[1], 360.0 - ON_HANDS_DEG[0])
    # the turn by which the hands have left where the body cannot have them down as its
    # head passes under (_last_reachable: bobble), going over its head in the air; else None
    flight: float | None = None
    head_keep_px: float = 0.0          # the head's circle this far above the ground, at least
    head_tilt_deg: float = 0.0         # the head's tilt off the trunk's line (_head_tilt)
    # the hips moved on from where the supports put them, each degree, in the air (_ballistic)
    lofted: tuple[np.ndarray, np.ndarray] | None = None

    def turn_at(self, t: float) -> float:
        """Degrees of the turn done at time t (0 .. 360): as timed (_timed: the limbs'
        fastest point moving at one speed all the way round), else partly eased in and
        out at an even rate between."""
        u = min(1.0, max(0.0, (t - self.t0) / max(self.t1 - self.t0, 1e-9)))
        if self.clock is not None:
            return float(np.interp(u, self.clock, PATH_DEG))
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
    """The hips before the limbs' reach is kept: _supported's path, made to go only the
    way the wheel travels and smoothed (plan_wheel tabulates it each degree)."""
    if plan.path is None:
        return _supported(plan, draft, turn)
    u = min(max(turn, 0.0), 360.0)
    return (float(np.interp(u, PATH_DEG, plan.path[0])),
            float(np.interp(u, PATH_DEG, plan.path[1])))


def _smoothed(values: np.ndarray, width: int = 0) -> np.ndarray:
    """A moving mean over `width` (PATH_SMOOTH_DEG) either side, narrowing to nothing at
    the ends (the path still starts at the push-off's hips and ends standing)."""
    n = len(values)
    k = np.arange(n)
    w = np.minimum(np.minimum(width or PATH_SMOOTH_DEG, k), n - 1 - k)
    sums = np.concatenate([[0.0], np.cumsum(values)])     # (each window's sum at once)
    return (sums[k + w + 1] - sums[k - w]) / (2 * w + 1)


def _bodies(run: ControllerRun, plan: WheelPlan) -> list[Draft]:
    """The body as keyed by the turn alone (_key_at) each degree, its keyed pose worked
    out once: _tabulate and _timing both read it (each worked it out again, twice over:
    0.3-0.5 s of a cartwheel's planning)."""
    out = []
    for u in PATH_DEG:
        draft = Draft(run.skeleton, _key_at(run, plan, float(u)), spin=plan.sign * float(u))
        draft.relative_joints()
        out.append(draft)
    return out


def _tabulate(plan: WheelPlan, bodies: list[Draft], run: ControllerRun | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """The hips' path each degree: _supported's, never going back against the travel (it
    handed over from over the front foot to over the hands 15-25 px behind it: the CoM
    went back 6-10 px before the feet left, and 10 px again as the hips went over onto the
    foot down first), then smoothed (the handing over moved the hips 40 px in 15 degrees)."""
    pts = np.array([_supported(plan, body, float(u)) for u, body in zip(PATH_DEG, bodies,
                                                                       strict=True)])
    if run is not None:
        pts = _reached(run, plan, bodies, pts)
    along = np.maximum.accumulate(plan.sign * pts[:, 0])
    along = np.maximum.accumulate(_smoothed(along))
    # upside down on straight arms all the same (smoothed, the top was 5 px lower): the
    # difference put back there, tapering off over TOP_KEEP_DEG either side
    ys = _smoothed(pts[:, 1], PATH_SMOOTH_Y_DEG)
    near = np.clip(1.0 - np.abs(PATH_DEG - 180.0) / TOP_KEEP_DEG, 0.0, 1.0)
    ys = ys + (pts[180, 1] - ys[180]) * (near * near * (3.0 - 2.0 * near))
    if run is None:
        return plan.sign * along, ys
    # never lower than keeps the trunk and the head's circle off the ground (_trunk_floor):
    # in the path, so that a foot leaves and a hand is put down where the body so lifted
    # is out of and within their reach (_timing); smoothed again, and kept so
    floor = np.array([_trunk_floor(run, body, float(x), plan.head_keep_px) for x, body in
                      zip(plan.sign * along, bodies, strict=True)])
    lift = np.maximum(floor - ys, 0.0)      # (none: the path as it was)
    ys = ys + np.maximum(_smoothed(lift, PATH_SMOOTH_Y_DEG), lift)
    return plan.sign * along, ys


def _reached(run: ControllerRun, plan: WheelPlan, bodies: list[Draft], pts: np.ndarray
             ) -> np.ndarray:
    """The supports' path moved the least way that keeps each hand's place within
    DOWN_REACH of its arm over its part of the turn (HANDS_DEG, the first hand's ending
    and the second's starting ORDER_DEG in), the reach widening by REACH_SLOPE a degree
    outside that (issue 16, seventh review F1: a body whose legs are long for its arms,
    stilts, was held over its front foot so high that its shoulders came within reach of
    the hands only upside down, and the second hand went down as the first left: both
    down in 1 of 7 cartwheels, the other hand held up at CLEAR_LEG). Where the path
    already keeps them in reach it is as it was. (Keeping the front foot's reach too
    held reach's hips back leftwards: x8.0.) Thesis 4.3: the contacts are the motion's,
    the body moves to make them."""
    skel = run.skeleton
    lo, hi = HANDS_DEG
    windows = {"hand_first": (lo, hi - ORDER_DEG), "hand_second": (lo + ORDER_DEG, hi)}
    share = DOWN_REACH
    if plan.flight is not None:      # (the hands down as the trunk is sideways: _flight)
        # a little nearer: the trunk's floor lifts the path just after (smoothed, _tabulate)
        share = DOWN_REACH - FLIGHT_REACH_MARGIN
        windows = {"hand_first": (plan.flight - ORDER_DEG, plan.flight),
                   "hand_second": (plan.flight - 0.5 * ORDER_DEG, plan.flight)}
    out = pts.copy()
    for k, (u, body) in enumerate(zip(PATH_DEG, bodies, strict=True)):
        neck = body.relative("neck")
        rings = []
        for role, (side, at) in plan.hands.items():
            a, b = windows[role]
            outside = max(a - u, u - b, 0.0)
            arm = skel.length(f"upper_arm_{side}") + skel.length(f"lower_arm_{side}")
            rings.append(((at[0] - float(neck[0]), at[1] - float(neck[1])),
                          arm * (share + REACH_SLOPE * outside)))
        root = (float(out[k, 0]), float(out[k, 1]))
        for _ in range(PROJECTIONS):
            root, moved = _onto_rings(rings, root)
            if not moved:
                break
        # eased in from the start of the turn to the first hand's part (begun early, a
        # flight's, bobble's, pulled the hips 20 px down at once as the wheel began: its
        # head 44 px in a frame)
        w = smoothstep(float(u) / max(windows["hand_first"][0], 1.0))
        out[k] = out[k] + (np.array(root) - out[k]) * w
    return out


def _flight(run: ControllerRun, plan: WheelPlan, bodies: list[Draft]) -> WheelPlan:
    """A body whose head is longer than its arms (bobble: head 109 px, its drawn circle
    reaching 100 px past the neck pointing down, arms 66) cannot have a hand on the ground
    as its head passes under it, nor a foot (its hips, at least 44 px up, 67 px legs... the
    neck 101 px up): on main it rested on its head, both hands 31-56 px up (seventh review
    F1). Its hands go down while the trunk is still sideways, the head beside them, and it
    goes over its head in the air off them (a round-off's flight), its head's circle
    FLIGHT_KEEP_LEG of its leg off the ground, then foot, foot. Every other bundled body
    can have its hands down at HANDS_DEG[0] (a cartwheel on its hands, as before), its
    head's circle at least HEAD_KEEP_LEG of its leg off the ground all the way round."""
    pts = np.array([_supported(plan, body, float(u)) for u, body in zip(PATH_DEG, bodies,
                                                                       strict=True)])
    leg = run.skeleton.leg_length(plan.feet["foot_front"][0])
    on_hands = max(HEAD_KEEP_PX, HEAD_KEEP_LEG * leg)
    if _last_reachable(run, plan, bodies, pts, HANDS_DEG[0], on_hands) >= HANDS_DEG[0]:
        return replace(plan, flight=None, head_keep_px=on_hands)
    keep = max(on_hands, FLIGHT_KEEP_LEG * leg)
    last = _last_reachable(run, plan, bodies, pts, HANDS_DEG[0], keep)
    if last <= 2.0 * ORDER_DEG + PATH_SMOOTH_Y_DEG:
        return replace(plan, flight=None, head_keep_px=on_hands)
    # (ended where the smoothed lift of the path, _tabulate, has not yet come) the hands
    # side by side, so that both are within reach at once (45 px apart, as its arms are
    # keyed upside down, the second came within reach as the first had to leave)
    # keyed upside down, the second came within reach as the first had to leave), under
    # the shoulders as they come sideways (the path goes only the way of the travel: put
    # between the feet, they were behind them, and both were down for a degree)
    (s1, _), (s2, _) = plan.hands["hand_first"], plan.hands["hand_second"]
    k = int(last - PATH_SMOOTH_Y_DEG - 0.5 * ORDER_DEG)
    mid = float(pts[k, 0]) + float(bodies[k].relative("neck")[0])
    half = 0.5 * HANDS_APART_MIN * plan.sign
    hands = {"hand_first": (s1, (mid - half, run.ground(mid - half) + ARM_CLEAR_PX + 0.05)),
             "hand_second": (s2, (mid + half, run.ground(mid + half) + ARM_CLEAR_PX + 0.05))}
    return replace(plan, flight=last - PATH_SMOOTH_Y_DEG, head_keep_px=keep, hands=hands)


def _last_reachable(run: ControllerRun, plan: WheelPlan, bodies: list[Draft], pts: np.ndarray,
                    by: float, head_keep: float) -> float:
    """The last turn up to `by` at which both hands' places can be within DOWN_REACH of
    their arms with the hips no lower than the trunk's floor (_trunk_floor); `by` if they
    can there (every bundled character but bobble), 0 if nowhere."""
    skel = run.skeleton
    for k in range(int(by), int(SPREAD_DEG[0]), -1):
        body = bodies[k]
        y = _trunk_floor(run, body, float(pts[k, 0]), head_keep) + float(
            body.relative("neck")[1])
        if all(y - at[1] <= DOWN_REACH * (skel.length(f"upper_arm_{side}")
                                          + skel.length(f"lower_arm_{side}"))
               for side, at in plan.hands.values()):
            return float(PATH_DEG[k])
    return 0.0


def _trunk_floor(run: ControllerRun, draft: Draft, x: float, head_keep: float) -> float:
    """The lowest the hips can be (world y, at x) with the trunk's joints and the head's
    drawn circle (about the middle of its link, render/draw.py) GROUND_KEEP_PX above the
    ground under each."""
    need = -math.inf
    for joint in TRUNK_JOINTS:
        rel = draft.relative(joint)
        need = max(need, run.ground(x + float(rel[0])) + GROUND_KEEP_PX - float(rel[1]))
    mid = 0.5 * (draft.relative("neck") + draft.relative("head"))
    return max(need, run.ground(x + float(mid[0])) + run.head_radius_px + head_keep
               - float(mid[1]))


def _hands_hips(plan: WheelPlan, draft: Draft, turn: float) -> tuple[float, float]:
    """The hips on the hands' path: on straight arms over the hand the weight is on as it
    passes from the first to the second (_on_hands)."""
    hand1, hand2 = plan.hands["hand_first"][1], plan.hands["hand_second"][1]
    shift = smoothstep((turn - ON_HANDS_DEG[0]) / (360.0 - 2.0 * ON_HANDS_DEG[0]))
    on = (hand1[0] + (hand2[0] - hand1[0]) * shift, hand1[1] + (hand2[1] - hand1[1]) * shift)
    return _on_hands(draft, on, plan.arm_px, turn, plan.sign)


def _supported(plan: WheelPlan, draft: Draft, turn: float) -> tuple[float, float]:
    """The hips on the supports: over the front foot, on the hands, over the foot down
    first, handed over from path to path (ON_HANDS_DEG)."""
    hands = _hands_hips(plan, draft, turn)
    lo, hi = ON_HANDS_DEG
    if turn <= 180.0:
        w = smoothstep((turn - lo) / (hi - lo))
        fold, v = plan.feet["foot_front"][1], smoothstep(turn / 180.0)
        start = plan.root0
        over = _over(draft, fold, plan.sign)
        feet = (start[0] + (over[0] - start[0]) * v, start[1] + (over[1] - start[1]) * v)
    else:
        w = 1.0 - smoothstep((turn - plan.off_hands[0]) / (plan.off_hands[1] - plan.off_hands[0]))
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
    # ... and the first no nearer than the hips as the push-off left them (the path goes
    # only the way of the travel: thighs leftwards pushed off with its hips 84 px past its
    # front foot, over the hands' middle, and its shoulders never came within reach of
    # them until upside down; seventh review F1)
    mid += sign * max(sign * (pose.root[0] - (mid - sign * 0.5 * apart)), 0.0)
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

    def spread_for(lower: float) -> float:
        lo, hi = SPREAD_DEG
        for _ in range(30):
            half = 0.5 * (lo + hi)
            if top_of(_star(run, run.kfs[i], half)) - lower > drawn:
                lo = half
            else:
                hi = half
        return 0.5 * (lo + hi)

    keyed_top = run.kfs[i].copy()
    spread = spread_for(0.0)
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
    leg = skel.leg_length(front)
    plan = replace(plan, head_tilt_deg=_head_tilt(run, arm_px,
                                                  max(HEAD_KEEP_PX, HEAD_KEEP_LEG * leg)))
    bodies = _bodies(run, plan)
    plan = _flight(run, plan, bodies)
    plan = replace(plan, path=_tabulate(plan, bodies, run))
    # the path is smoothed: upside down the hips are lower than on straight arms (by 10
    # px); the legs are spread again for where they are (the feet at the drawn height)
    assert plan.path is not None
    lower = (ARM_CLEAR_PX + arm_px
             - float(Draft(skel, run.kfs[i], spin=180.0 * sign).relative("neck")[1])
             - (float(plan.path[1][180]) - run.ground(float(plan.path[0][180]))))
    if abs(lower) > 0.5:
        spread = spread_for(lower)
        run.kfs[i] = _star(run, keyed_top, spread)
        plan = replace(plan, spread_deg=spread, top_key=run.kfs[i].copy(),
                       top_px=top_of(run.kfs[i]) - lower)
        bodies = _bodies(run, plan)
        plan = replace(plan, path=_tabulate(plan, bodies, run))
    plan = replace(plan, timing=_timing(run, plan, bodies))
    # the weight stays on the hands until the foot over first is down (handed over as
    # the mirror of the way onto them, the hips came down over that foot 20-30 degrees
    # before it was: the body crouched like a crab, its head 13 px off the ground)
    # (where the foot nearly reaches its place from the hands' path, OFF_HANDS_REACH of
    # its reach, as _root draws the hips in to it: with arms twice as long as its legs,
    # the reach character, the body on them holds its feet 2.3 reaches off their place,
    # and drawn down onto it from the hands it was slowed x5.5)
    down = plan.timing["land_first"][1]
    side, place = plan.feet["land_first"]
    if (down > plan.off_hands[1] and math.dist(_hands_hips(plan, bodies[int(down)], down),
                                               place) <= OFF_HANDS_REACH * leg_reach(skel, side)):
        plan = replace(plan, off_hands=(down - (ON_HANDS_DEG[1] - ON_HANDS_DEG[0]), down))
        plan = replace(plan, path=_tabulate(plan, bodies, run))
        plan = replace(plan, timing=_timing(run, plan, bodies))
    plan = replace(plan, swings=_swings(run, plan))
    _, coms = _sampled(run, plan, CLOCK_DEG[::2])
    # the CoM, not only the hips, goes only the way of the travel: upside down the legs
    # going over behind the hips drew it 6 px back before the front foot left (the hips
    # held where they were): the hips go on so much further there
    along = plan.sign * coms[:, 0]
    back = np.interp(PATH_DEG, CLOCK_DEG[::2], np.maximum.accumulate(along) - along)
    if float(back.max()) > 0.25:
        assert plan.path is not None
        u = np.clip((PATH_DEG - 300.0) / 60.0, 0.0, 1.0)
        taper = 1.0 - u * u * (3.0 - 2.0 * u)
        xs = plan.path[0] + plan.sign * _smoothed(back, PATH_SMOOTH_DEG) * taper
        plan = replace(plan, path=(xs, plan.path[1]))
        plan = replace(plan, timing=_timing(run, plan, bodies))
        plan = replace(plan, swings=_swings(run, plan))
    plan = replace(plan, clock=_clocked(run, plan))
    if plan.head_tilt_deg:
        plan = _ballistic(run, plan)
        plan = replace(plan, clock=_clocked(run, plan))
    return plan


def _clocked(run: ControllerRun, plan: WheelPlan) -> np.ndarray:
    """The turn's clock: paced by its fastest joint (_timed), through the air at the
    fastest pace it may have there (_flown)."""
    joints = _sampled(run, plan, CLOCK_DEG)[0]
    clock = _timed(joints, plan.t1 - plan.t0)
    airborne = _airborne(run, joints)
    if airborne.any():
        clock = _flown(clock, _sampled(run, plan, FLOWN_DEG)[0], airborne, plan.t1 - plan.t0)
    return clock


BALLISTIC_PASSES = 3         # the hips moved this many times onto the CoM's flight


def _ballistic(run: ControllerRun, plan: WheelPlan) -> WheelPlan:
    """Off the ground (a head that passes under the neck in the air: _head_tilt) the CoM
    flies: along the travel at an even speed from where it leaves the ground to where it
    comes down, and up and down on a parabola in time through both, as high as keeps the
    body where the path held it up (the head's circle off the ground), never lower (the
    hips moved on by the difference after the supports placed them, WheelPlan.lofted,
    each degree, BALLISTIC_PASSES times). Left to the
    supports' path, the heavy head's swing under the neck (a third of the body's mass)
    drew the bobble character's CoM 25-36 px back against the travel in the air, and
    15-31 px in a frame forwards (review8 N2)."""
    assert plan.clock is not None
    us = PATH_DEG
    xs, ys = np.zeros(len(us)), np.zeros(len(us))
    for _ in range(BALLISTIC_PASSES):
        joints, coms = _sampled(run, plan, us)
        air = np.flatnonzero(_airborne(run, joints))
        if len(air) == 0 or air[0] == 0 or air[-1] == len(us) - 1:
            break
        k0, k1 = int(air[0]) - 1, int(air[-1]) + 1      # the last down, the first down again
        t = np.interp(us[k0:k1 + 1], PATH_DEG, plan.clock)
        tau = (t - t[0]) / max(t[-1] - t[0], 1e-9)
        com = coms[k0:k1 + 1]
        line = com[0] + (com[-1] - com[0]) * tau[:, None]
        hump = 4.0 * tau * (1.0 - tau)
        inner = hump > 0.1
        lift = float(np.max((com[inner, 1] - line[inner, 1]) / hump[inner])) if inner.any() else 0.0
        dx = line[:, 0] - com[:, 0]
        dy = line[:, 1] + max(lift, 0.0) * hump - com[:, 1]
        xs[k0:k1 + 1] += dx
        ys[k0:k1 + 1] += np.maximum(dy, 0.0)
        plan = replace(plan, lofted=(xs.copy(), ys.copy()))
    return plan


TIPS = tuple(JOINT[f"{tip}_{side}"] for tip in ("hand", "toe", "heel") for side in SIDES)
BEARING_PX = 2.0             # a hand, toe or heel this near the ground bears the body
FLOWN_DEG = np.arange(0.0, 360.001, 0.25)   # the pace off the ground measured this often


def _airborne(run: ControllerRun, joints: np.ndarray) -> np.ndarray:
    """Whether the body is off the ground (no hand, toe or heel within BEARING_PX of it)
    at each sampled degree (CLOCK_DEG)."""
    ground = np.vectorize(run.ground)
    tips = joints[:, TIPS, :]
    return np.asarray((tips[..., 1] - ground(tips[..., 0])).min(axis=1) > BEARING_PX)


def _flown(clock: np.ndarray, joints: np.ndarray, airborne: np.ndarray,
           duration_s: float) -> np.ndarray:
    """The clock with the turn through any part off the ground (a head that passes under
    the neck in the air, _head_tilt) at the pace of its fastest joint at
    LINGER_SPEED_SHARE of the speed limit, the rest of the turn given the time it saves,
    in the same shares as before: a body in the air is up only as long as it must be (a
    cartwheel on the hands, hand, hand, foot, foot; thesis A.4). Paced as the rest, the
    head's swing under the neck of the bobble character, fast for each degree, held it
    in the air for a third of the turn's time. Unchanged where it is never off the ground
    (every other bundled body) or the flight is already as quick."""
    air = np.interp(0.5 * (PATH_DEG[1:] + PATH_DEG[:-1]), CLOCK_DEG, airborne.astype(float)) > 0.5
    # (sampled finely, FLOWN_DEG: its limbs let go of the ground and swing round within a
    # few degrees there, 20 px a degree, between CLOCK_DEG's samples; paced on those, the
    # governor slowed the whole cartwheel x1.4)
    moved = np.hypot(*(joints[1:] - joints[:-1]).transpose(2, 0, 1)).max(axis=1)
    step = np.array([float(moved[(FLOWN_DEG[1:] > a) & (FLOWN_DEG[:-1] < b)].sum())
                     for a, b in zip(PATH_DEG[:-1], PATH_DEG[1:], strict=True)])   # px
    spent = np.diff(clock) * duration_s                                    # s a degree
    quick = step / (LINGER_SPEED_SHARE * TARGET_STEP_PX * STEP_FPS)
    fly = float(quick[air].sum())
    rest = float(spent[~air].sum())
    if fly >= float(spent[air].sum()) or rest <= 0.0:
        return clock
    spent = np.where(air, quick, spent * (duration_s - fly) / rest)
    out = np.concatenate([[0.0], np.cumsum(spent)])
    return out / out[-1]


def _sampled(run: ControllerRun, plan: WheelPlan, turns: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
    """The wheel's joints and CoM at these degrees of its turn, posed as the frames are."""
    joints, coms = [], []
    for u in turns:
        draft = Draft(run.skeleton, plan.key0.copy())
        _pose_turn(run, plan, float(u), draft)
        pose = solve(draft)
        joints.append(pose.joints)
        coms.append(pose.com)
    return np.array(joints), np.array(coms)


def _timed(joints: np.ndarray, duration_s: float) -> np.ndarray:
    """The share of the wheel's time by each degree of its turn: in proportion to how far
    the fastest joint moves over that degree (smoothed over CLOCK_SMOOTH_DEG, and no less
    than CLOCK_FLOOR of its mean), so that nothing is faster than it needs to be anywhere
    round (issue 3's 40 px a frame), then lingering upside down as long as that leaves
    every joint under the speed limit (_lingered). At an even rate, a foot coming down
    off the hands or leaving the ground for the far side swept 45-50 px a frame while the
    trunk turned slowly: drawn in 1 s it played x1.35 (the governor slowing the whole
    move)."""
    moved = (np.hypot(*(joints[1:] - joints[:-1]).transpose(2, 0, 1)).max(axis=1)
             / np.diff(CLOCK_DEG))
    mids = 0.5 * (CLOCK_DEG[1:] + CLOCK_DEG[:-1])
    step = np.interp(PATH_DEG, mids, moved)                      # px a degree
    # smoothed, but no faster than the fastest joint's own pace anywhere (smoothed alone,
    # a foot's kick off the ground went by at 39.4-39.5 px a frame drawn in 1 s: x1.01)
    step = np.maximum(_smoothed(step, CLOCK_SMOOTH_DEG), step)
    step = np.maximum(step, CLOCK_FLOOR * float(step.mean()))
    return _lingered(step, np.interp(PATH_DEG, mids, moved), duration_s)


def _clock(slowness: np.ndarray) -> np.ndarray:
    clock = np.concatenate([[0.0], np.cumsum(0.5 * (slowness[1:] + slowness[:-1]))])
    return clock / clock[-1]


def _lingered(step: np.ndarray, moved: np.ndarray, duration_s: float) -> np.ndarray:
    """The clock with the turn slowed about the top (upside down, where the drawn height
    shows) by up to TOP_LINGER more time a degree, as much as keeps the fastest joint
    anywhere round under the speed limit (governor.TARGET_STEP_PX a 60 fps frame; none
    when it is not under it at the fastest joint's pace alone). A wide straddle's leading
    foot falls 3 px a degree as the body passes upside down: drawn small and quick (120
    by 120 px at 400 px/s) the frames fell 4.2 degrees apart there, and the frame nearest
    upside down showed the feet 6.4 px off their planned height (tests/
    test_cartwheel_hands.py). Drawn in a second it has no speed to spare and turns at
    its fastest joint's pace."""
    near = np.clip(1.0 - np.abs(PATH_DEG - 180.0) / TOP_LINGER_DEG, 0.0, 1.0)
    bump = near * near * (3.0 - 2.0 * near)

    def fastest(linger: float) -> float:
        slowness = step * (1.0 + linger * bump)
        per_deg_s = duration_s * slowness / float(np.trapezoid(slowness, PATH_DEG))
        return float((moved / per_deg_s).max())         # px/s

    limit = LINGER_SPEED_SHARE * TARGET_STEP_PX * STEP_FPS
    lo, hi = 0.0, TOP_LINGER
    if fastest(0.0) >= limit:
        hi = 0.0
    elif fastest(hi) <= limit:
        lo = hi
    else:
        for _ in range(12):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if fastest(mid) <= limit else (lo, mid)
    return _clock(step * (1.0 + lo * bump))


def _timing(run: ControllerRun, plan: WheelPlan, bodies: list[Draft]
            ) -> dict[str, tuple[float | None, float, float, float]]:
    """When each limb is down, from the hips' path (sampled each degree): a hand once its
    shoulder is within DOWN_REACH of its reach, until it would be beyond UP_REACH; the
    feet on the far side where, within reach, the turning body brings each nearest its
    place as keyed (it comes down turning with the body, not swung across to it)."""
    skel = run.skeleton
    turns = np.arange(0.0, 361.0, 1.0)
    near: dict[str, list[float]] = {role: [] for role in (*plan.feet, *plan.hands)}
    keyed: dict[str, list[float]] = {"land_first": [], "land_last": []}
    arms = {s: skel.length(f"upper_arm_{s}") + skel.length(f"lower_arm_{s}") for s in SIDES}
    legs = {s: leg_reach(skel, s) for s in SIDES}
    for turn, draft in zip(turns, bodies, strict=True):
        hips = _hips(plan, draft, float(turn))
        for role in keyed:
            side, at = plan.feet[role]
            rel = draft.relative(f"ankle_{side}")
            keyed[role].append(math.dist((hips[0] + float(rel[0]), hips[1] + float(rel[1])),
                                         at))
        neck = draft.relative("neck")
        shoulder = (hips[0] + float(neck[0]), hips[1] + float(neck[1]))
        for role, (side, at) in plan.hands.items():
            near[role].append(math.dist(shoulder, at) / arms[side])
        for role, (side, at) in plan.feet.items():
            near[role].append(math.dist(hips, at) / legs[side])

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
    if plan.flight is not None:
        # down before the head passes under (a head longer than the arms, _flight)
        h1 = first("hand_first", DOWN_REACH, 0.0, plan.flight - 0.5 * ORDER_DEG)
        h2 = max(first("hand_second", DOWN_REACH, 0.0, plan.flight), h1 + 1.0)
    # the front foot pushes off as the second hand takes the weight (or sooner, if the
    # hips go out of its reach)
    front_up = max(min(leaves("foot_front", 0.0, 180.0), h2 + 5.0), h1 + 5.0)
    def nearest(role: str, lo: float, hi: float) -> float:
        best = [(gap, float(turn)) for turn, gap, share in
                zip(turns, keyed[role], near[role], strict=True)
                if lo <= turn <= hi and share <= DOWN_REACH]
        return min(best)[1] if best else first(role, DOWN_REACH, lo, hi)

    # the foot over first is down by the time the second hand has to leave (it was held
    # down to 305 degrees waiting for it, the trunk lying flat), the hand up after it
    h2_leaves = leaves("hand_second", 181.0, 300.0)
    b_down = nearest("land_first", 195.0, max(min(LAND_FIRST_BY_DEG, h2_leaves - 5.0), 196.0))
    h2_up = max(h2_leaves, b_down + 5.0)
    h1_up = min(max(leaves("hand_first", 160.0, 300.0), h2 + ORDER_DEG), h2_up - ORDER_DEG)
    if plan.flight is not None:
        # ... and off them as they go out of reach, over its head in the air
        h2_up = max(leaves("hand_second", h2 + 1.0, 180.0), h2 + 1.0)
        h1_up = max(min(leaves("hand_first", h2 + 1.0, 180.0), h2_up), h2 + 1.0)
    a_down = nearest("land_last", max(b_down + LAST_AFTER_DEG, LAND_LAST_DEG), 352.0)
    return {"foot_back": (None, 0.0, KICK_DEG[0], KICK_DEG[1]),
            "foot_front": (None, 0.0, front_up, front_up + LEAVE_DEG),
            "hand_first": (max(h1 - HAND_APPROACH_DEG, 0.0), h1, h1_up,
                           h1_up + HAND_LEAVE_DEG),
            "hand_second": (max(h2 - HAND_APPROACH_DEG, 0.0), h2, h2_up,
                            h2_up + HAND_LEAVE_DEG),
            "land_first": (max(b_down - APPROACH_DEG, 180.0), b_down, 360.0, 360.0),
            "land_last": (max(a_down - LAST_APPROACH_DEG, b_down), a_down, 360.0, 360.0)}


def _channels(limb: str, side: str) -> tuple[int, int]:
    upper, lower = (("thigh", "shin") if limb == "leg" else ("upper_arm", "lower_arm"))
    return LINK[f"{upper}_{side}"], LINK[f"{lower}_{side}"]


def _keyed_channels(run: ControllerRun, plan: WheelPlan, limb: str, side: str,
                    turn: float) -> np.ndarray:
    key = _key_at(run, plan, turn)
    return np.array([float(key[c]) for c in _channels(limb, side)])


def _near_keyed(run: ControllerRun, plan: WheelPlan, limb: str, side: str, turn: float,
                value: tuple[float, float]) -> np.ndarray:
    """The channels as the angles nearest the keyed ones (not wrapped), as _set_limb."""
    keyed = _keyed_channels(run, plan, limb, side, turn)
    return keyed + np.array([_wrap(v - k) for v, k in zip(value, keyed, strict=True)])


def _swings(run: ControllerRun, plan: WheelPlan) -> dict[str, list[Swing]]:
    """How each limb swings between its contacts, in the body's own angles (the channels),
    smoothly from how it is as it leaves its place to how it is as it goes down on the
    next: the feet go round with the wheel, the one that kicked up first through the top's
    spread (the drawn height) on its way, the arms from overhead down to their hands'
    places and back up. Each swing starts and ends at the rate the limb has on the ground
    (the hips moving over it), so that a foot or a hand leaves and lands without sliding.
    (The limbs came down as keyed then were pulled onto their places over 60-70 degrees:
    the foot over first went 100 px past its place and swung back, 57-86 px a frame in a
    cartwheel drawn in 1 s, which played x2.7; the front foot's leaving swung it to the
    top's spread in 35 degrees, 55 px a frame.)"""
    tm = plan.timing
    front, back = plan.feet["foot_front"][0], plan.feet["foot_back"][0]

    def on(role: str, turn: float) -> tuple[np.ndarray, np.ndarray]:
        limb = "arm" if role.startswith("hand") else "leg"
        side = (plan.hands if limb == "arm" else plan.feet)[role][0]
        a = _near_keyed(run, plan, limb, side, turn, _limb_at(run, plan, role, turn))
        b = _near_keyed(run, plan, limb, side, turn + 1.0,
                        _limb_at(run, plan, role, turn + 1.0))
        b = a + np.array([_wrap(v) for v in b - a])
        return a, b - a

    def keyed(limb: str, side: str, turn: float) -> tuple[np.ndarray, np.ndarray]:
        a = _keyed_channels(run, plan, limb, side, turn)
        b = _keyed_channels(run, plan, limb, side, min(turn + 1.0, 360.0))
        return a, (b - a) if turn < 360.0 else np.zeros(2)

    def swing(a: float, b: float, start: tuple[np.ndarray, np.ndarray],
              end: tuple[np.ndarray, np.ndarray]) -> Swing:
        v1 = start[0] + np.array([_wrap(v) for v in end[0] - start[0]])
        return a, b, start[0], _capped(start[1], v1 - start[0], b - a), v1, \
            _capped(end[1], v1 - start[0], b - a)

    out: dict[str, list[Swing]] = {}
    kick, down = tm["foot_back"][2], tm["land_first"][1]
    lead = [swing(kick, down, on("foot_back", kick), on("land_first", down))]
    # the leading leg through the top's spread (the drawn height) upside down, or as near
    # it as leaves the foot DESCENT_DEG to come down on the far side (a doodle shorter than
    # a body lands it soon after the top: 16 degrees, the foot 50-60 px a frame)
    over = min(180.0, down - DESCENT_DEG)
    if over > kick + DESCENT_DEG:
        top = keyed("leg", back, over)[0]
        top = lead[0][2] + np.array([_wrap(v) for v in top - lead[0][2]])
        end = lead[0][4]
        # through the top at the rate of a monotone cubic (Fritsch and Carlson: the
        # harmonic mean of the two sides' mean rates, none where they differ in sign; the
        # mean rate of the whole swing sent the foot 50 px past its place and back)
        m1, m2 = (top - lead[0][2]) / (over - kick), (end - top) / (down - over)
        rate = np.where(m1 * m2 > 0.0, 2.0 * m1 * m2 / np.where(m1 * m2 > 0.0, m1 + m2, 1.0),
                        0.0)
        lead = [(kick, over, lead[0][2], _capped(on("foot_back", kick)[1], top - lead[0][2],
                                                 over - kick), top, rate),
                (over, down, top, rate, end, _capped(on("land_first", down)[1], end - top,
                                                     down - over))]
    out[f"leg_{back}"] = lead
    up, down = tm["foot_front"][2], tm["land_last"][1]
    out[f"leg_{front}"] = [swing(up, down, on("foot_front", up), on("land_last", down))]
    for role, (side, _) in plan.hands.items():
        _, hand_down, hand_up, _ = tm[role]
        out[f"arm_{side}"] = [swing(0.0, hand_down, keyed("arm", side, 0.0), on(role, hand_down)),
                              swing(hand_up, 360.0, on(role, hand_up), keyed("arm", side, 360.0))]
    return out


def _capped(rate: np.ndarray, change: np.ndarray, span: float) -> np.ndarray:
    """A swing's end rate, no faster than SWING_RATE_CAP times its mean rate, nor against
    it (Fritsch and Carlson's bounds for a monotone cubic): the front leg leaving the
    ground as the hips rise off it had its shin turning 8 degrees a degree of the turn,
    which over its 200-degree swing bent the knee round backwards."""
    mean = change / max(span, 1e-9)
    out = np.where(np.sign(rate) == np.sign(mean), rate, 0.0)
    return np.clip(out, -SWING_RATE_CAP * np.abs(mean), SWING_RATE_CAP * np.abs(mean))


def _swung(sw: Swing, turn: float) -> np.ndarray:
    """A limb's channels along its swing at `turn` (degrees of the wheel)."""
    a, b, v0, s0, v1, s1 = sw
    span = max(b - a, 1e-9)
    u = min(1.0, max(0.0, (turn - a) / span))
    return np.asarray(hermite(v0, span * s0, v1, span * s1, u))


def _swinging(plan: WheelPlan, limb: str, side: str, turn: float) -> np.ndarray | None:
    for sw in (plan.swings or {}).get(f"{limb}_{side}", []):
        if sw[0] <= turn <= sw[1]:
            return _swung(sw, turn)
    return None


def _wrap(deg: float) -> float:
    return (deg + 180.0) % 360.0 - 180.0


def _limb_ik(draft: Draft, limb: str, side: str, base: tuple[float, float],
             target: tuple[float, float]) -> tuple[float, float]:
    """The keyframe channels (relative angles) of one limb reaching `target` from `base`
    in the body as drafted (two-link IK: a leg's knee forwards, an arm's elbow backwards
    as contact.clear_arms bends it; always the same side, so that a swinging leg lifted
    clear of the ground bends as it does on its place: the nearer of the two flipped a
    knee 70-100 px in a frame)."""
    skel = draft.skeleton
    iu, il = _channels(limb, side)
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
    for link, value in zip(_channels(limb, side), rel, strict=True):
        keyed = float(draft.key[link])         # the angle nearest the keyed one, not wrapped
        draft.set_key(link, keyed + _wrap(value - keyed))


def _key_at(run: ControllerRun, plan: WheelPlan, turn: float) -> np.ndarray:
    """The keys by the turn alone, not the states' own interpolation: from the push-off to
    the top (upside down), then to coming up, so that the limbs this behaviour places (in
    the state's key as it ends) are not the next state's start; the head tilted off the
    trunk's line as _tilt_at says."""
    if turn <= 180.0:
        a, b, w = plan.key0, plan.top_key, smoothstep(turn / 180.0)
    else:
        a, b, w = plan.top_key, plan.over_key, smoothstep(turn / 180.0 - 1.0)
    key = a + (b - a) * w
    if plan.head_tilt_deg:
        key[LINK["head"]] += plan.sign * HEAD_TILT_SIGN * _tilt_at(plan.head_tilt_deg, turn)
    return key


TILT_LAG_BY_DEG = 150.0      # the head tilted back by this point of the turn, held so ...
TILT_SWITCH_DEG = (180.0, 215.0)   # ... to the top, swung over to ahead over this part
                             # of the turn (the body off the ground), back in line by 360
HEAD_TILT_SIGN = 1.0


def _tilt_at(tilt: float, turn: float) -> float:
    """How far the head is tilted off the trunk's line at this point of the turn (degrees,
    - back against the turn, + ahead of it): back while the hands go down and the body
    goes over them (the head held up, the way it came from), swung over to ahead at the
    top, in the air (it cannot pass under the neck with anything on the ground: _head_tilt),
    so that it points the way the body comes up as the feet come down."""
    lo, hi = TILT_SWITCH_DEG
    if turn < lo:
        return -tilt * smoothstep(turn / TILT_LAG_BY_DEG)
    if turn < hi:
        return tilt * (2.0 * smoothstep((turn - lo) / (hi - lo)) - 1.0)
    return tilt * (1.0 - smoothstep((turn - hi) / (360.0 - hi)))


def _head_tilt(run: ControllerRun, arm_px: float, keep_px: float) -> float:
    """How far the head must tilt off the trunk's line for its drawn circle to be keep_px
    above the ground with the body upside down on straight arms (arm_px from the hands to
    the shoulders): 0 where the circle's reach past the neck (half the head and its radius,
    render/draw.py) is within that, as for every bundled body but bobble; bobble's reaches
    100.6 px past its neck on 65.5 px arms, so that on its hands its head would be 36 px
    in the ground (review8 N2: the wheel held it up off its hands, 54 frames in the air).
    Neither hand nor foot can be on the ground as such a head passes under the neck (the
    neck would have to be 103 px up: the hands put it 64 up at most, a foot 70 plus the
    trunk's rise), so it passes under in the air, as the head swings over from back to
    ahead at the top (_tilt_at), and is tilted off the ground's way on either side."""
    half = 0.5 * run.skeleton.length("head")
    share = (arm_px - run.head_radius_px - keep_px) / max(half, 1e-9)
    return 0.0 if share >= 1.0 else math.degrees(math.acos(max(share, -1.0)))


def _limb_at(run: ControllerRun, plan: WheelPlan, role: str, turn: float) -> tuple[float, float]:
    """A limb's channels on its place at this point of the turn (the hips on their path):
    what one coming down turns to by the time it is down, or one leaving turns from."""
    draft = Draft(run.skeleton, _key_at(run, plan, turn), spin=plan.sign * turn)
    hips, _ = _root(plan, draft, turn, run)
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


def _onto_rings(rings: list[tuple[tuple[float, float], float]], root: tuple[float, float]
                ) -> tuple[tuple[float, float], bool]:
    """One pass of the hips moved onto each ring (centre, reach) it is outside, in turn;
    and whether any moved them (repeated up to PROJECTIONS times by the callers)."""
    moved = False
    for centre, reach in rings:
        got = _within(centre, reach, root)
        if got is not None:
            root, moved = got, True
    return root, moved


def _root(plan: WheelPlan, draft: Draft, turn: float, run: ControllerRun
          ) -> tuple[tuple[float, float], bool]:
    """The hips on their path (_hips), moved the least way that keeps every planted limb
    within its reach; a foot coming down or leaving counts as its reach plus twice that
    as far as it is from being down, so that the hips are drawn in as it comes (they
    would jump as it is planted out of reach) and let go as it leaves."""
    skel = draft.skeleton
    root = _hips(plan, draft, turn)
    neck = draft.relative("neck")
    rings = []
    for role, (side, at) in (*plan.feet.items(), *plan.hands.items()):
        share, planted = plan.contact(role, turn)
        if share <= 0.0 or (role.startswith("hand") and not planted):
            # a hand off the ground follows the body: leaving, it does not hold the hips
            # (the second hand, its reach growing as it rose, pulled them down to 17 px:
            # the body lay flat on the ground as the feet came down), coming down it does
            # not draw them in (back against the travel, 9 px: the hips are planned within
            # its reach as it goes down, _timing); a foot leaving lets them go gradually
            # (let go at once, the hips jumped 41 px as the front foot left)
            continue
        if role.startswith("hand"):
            reach = ARM_REACH * (skel.length(f"upper_arm_{side}")
                                 + skel.length(f"lower_arm_{side}"))
            centre = (at[0] - float(neck[0]), at[1] - float(neck[1]))   # for the hips
        else:
            reach, centre = leg_reach(skel, side), at
        if not planted and turn > plan.timing[role][2]:     # a foot letting go
            share = 1.0 - smoothstep((turn - plan.timing[role][2]) / RELEASE_DEG)
        rings.append((centre, reach * (1.0 + 2.0 * (1.0 - smoothstep(share)))))
    held = False
    for _ in range(PROJECTIONS):
        root, moved = _onto_rings(rings, root)
        # never drawn below the trunk's floor (_trunk_floor): the reach of the limbs kept
        # with it where they can, else the hips held up off them (drawn down to a foot
        # the bobble character could not reach, then let go of it, its hips jumped 31 px)
        floor = _trunk_floor(run, draft, root[0], plan.head_keep_px)
        held = root[1] < floor + 1e-6 and moved
        if root[1] < floor:
            root = (root[0], floor)
        if not moved:
            break
    kept = _kept_up(run, plan, draft, turn, root)
    return kept, held or math.dist(kept, root) > 1e-6


TRUNK_JOINTS = ("pelvis", "belly", "chest", "neck", "head")
GROUND_KEEP_PX = 1.0         # the trunk, head and elbows at least this far above the ground
HEAD_KEEP_PX = GROUND_KEEP_PX  # (the head's drawn circle)
HEAD_KEEP_LEG = 0.1          # ... over the whole turn, this share of the leg (review7 F1:
                             # reach, arms 178 px on 94 px legs, leant on its bent arms
                             # until its head's circle was 1.0 px off the floor between its
                             # hands, which read as going over on its head; the default's
                             # is 14-16 px off, above it: unchanged)
FLIGHT_KEEP_LEG = 0.3        # ... in a flight over the head, this share of the leg (_flight;
                             # a head 1 px off the floor read as resting on it: bobble)
FLIGHT_REACH_MARGIN = 0.03   # (_reached)


def _elbow(draft: Draft, side: str, shoulder: tuple[float, float],
           hand: tuple[float, float]) -> tuple[float, float]:
    """Where the elbow of an arm reaching from `shoulder` to `hand` is (as _limb_ik
    bends it: backwards, two-link IK mirrored)."""
    skel = draft.skeleton
    upper = skel.length(f"upper_arm_{side}")
    up, _ = two_link_ik((-shoulder[0], shoulder[1]), (-hand[0], hand[1]), upper,
                        skel.length(f"lower_arm_{side}"))
    r = math.radians(up)
    return shoulder[0] - upper * math.sin(r), shoulder[1] + upper * math.cos(r)


def _kept_up(run: ControllerRun, plan: WheelPlan, draft: Draft, turn: float,
             root: tuple[float, float]) -> tuple[float, float]:
    """The hips no lower than keeps the trunk, the head (its drawn circle) and the elbows
    of the planted arms above the ground (issue 16: a body whose head is longer than its
    arms, the bobble character, went 60 px into the ground upside down on its hands; one
    whose arms are twice its legs, reach, bent its elbows 47-77 px through the floor as
    its shoulders came nearer its hands than the arms are long; thighs, its head 11 px).
    Lifted off straight arms, the hands reach for their places but do not get there: a
    body that cannot stand on its hands turns with them just off the ground, as the
    aerial cartwheel did (thesis 4.3: the contacts are the motion's, the body's own
    proportions decide which it can make). A planted arm whose elbow would go under is
    straightened (the shoulder moved away from the hand, towards its whole reach: a
    straight arm is above the ground wherever its hand is on it)."""
    x, y = root
    # the trunk and head lifted straight up (the path is, _tabulate; the reach of the
    # planted limbs may have drawn the hips down again)
    y = max(y, _trunk_floor(run, draft, x, plan.head_keep_px))
    neck = draft.relative("neck")
    for role, (side, at) in plan.hands.items():
        _, planted = plan.contact(role, turn)
        if not planted:
            continue
        shoulder = (x + float(neck[0]), y + float(neck[1]))
        elbow = _elbow(draft, side, shoulder, at)
        floor = run.ground(elbow[0]) + GROUND_KEEP_PX
        if elbow[1] >= floor:
            continue
        arm = ARM_REACH * (draft.skeleton.length(f"upper_arm_{side}")
                           + draft.skeleton.length(f"lower_arm_{side}"))
        d = math.dist(shoulder, at)
        if d < 1e-9 or d >= arm:
            continue
        ux, uy = (shoulder[0] - at[0]) / d, (shoulder[1] - at[1]) / d
        lo, hi = d, arm                      # the least straightening that keeps it up
        for _ in range(20):
            m = 0.5 * (lo + hi)
            e = _elbow(draft, side, (at[0] + ux * m, at[1] + uy * m), at)
            lo, hi = (lo, m) if e[1] >= run.ground(e[0]) + GROUND_KEEP_PX else (m, hi)
        x, y = at[0] + ux * hi - float(neck[0]), at[1] + uy * hi - float(neck[1])
    return x, y


def pose_wheel(run: ControllerRun, plan: WheelPlan, t: float, draft: Draft) -> None:
    """The frame at time t: the turn, the hips on the supports, the limbs on the ground."""
    _pose_turn(run, plan, plan.turn_at(t), draft)


def _lofted_root(plan: WheelPlan, draft: Draft, turn: float, run: ControllerRun
                 ) -> tuple[tuple[float, float], bool]:
    """The hips on the supports (_root), moved on in the air (WheelPlan.lofted:
    _ballistic), and whether they are held up off a limb planned down (moved on, they
    are: pulled down onto a foot out of reach, keep_planted, they snapped 21 px)."""
    root, held_up = _root(plan, draft, turn, run)
    if plan.lofted is None:
        return root, held_up
    u = min(max(turn, 0.0), 360.0)
    lofted = (float(np.interp(u, PATH_DEG, plan.lofted[0])),
              float(np.interp(u, PATH_DEG, plan.lofted[1])))
    return (root[0] + lofted[0], root[1] + lofted[1]), held_up or math.hypot(*lofted) > 1e-6


def _pose_turn(run: ControllerRun, plan: WheelPlan, turn: float, draft: Draft) -> None:
    draft.key = _key_at(run, plan, turn)
    draft.spin = plan.sign * turn
    draft._rel = None
    tips: dict[str, tuple[str, str, tuple[float, float]]] = {}
    for role, (side, at) in plan.feet.items():
        tips[role] = (side, f"ankle_{side}", at)
    for role, (side, at) in plan.hands.items():
        tips[role] = (side, f"hand_{side}", at)
    root, held_up = _lofted_root(plan, draft, turn, run)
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
            # (the way round as it is on its place: wrapped about the pitch keyed now, a
            # foot part-way round flipped over as the keys went on, its toe 27 px a frame)
            then = float(_key_at(run, plan, at_turn)[link])
            on = then + _wrap(plan.pitch[role] - plan.sign * at_turn - then)
            draft.set_key(link, was + (on - was) * u)
        limbs[role] = (side, at, u, planted)
    draft.root = root
    # the wheel places its own feet (contact.hold_low_feet would hold one coming down
    # over where it last stood, the other side of the wheel)
    draft.held.update(SIDES)
    shoulder = (root[0] + float(neck[0]), root[1] + float(neck[1]))
    for role, (side, at, _, planted) in limbs.items():
        limb = "arm" if role.startswith("hand") else "leg"
        if (planted and limb == "leg" and held_up
                and math.dist(root, at) > leg_reach(draft.skeleton, side)):
            # the hips held up off the ground (_kept_up) out of its reach: the leg reaches
            # for its place but is not held there (keep_planted would pull the hips down
            # to it, the head of the bobble character 60-80 px into the ground)
            _set_limb(draft, limb, side, _limb_ik(draft, limb, side, root, at))
        elif planted and limb == "leg":       # the leg IK holds it (fsm: keep_planted)
            draft.targets[side] = at
            draft.sites[side] = plan.site[role]
        elif planted:
            _set_limb(draft, limb, side, _limb_ik(draft, limb, side, shoulder, at))
            draft.placed_arms.add(side)      # (on its place: contact.clear_arms leaves it)
    for limb in ("leg", "arm"):
        for side in SIDES:
            if any(planted and (limb == "arm") == role.startswith("hand")
                   and side == limbs[role][0]
                   for role, (_, _, _, planted) in limbs.items()):
                continue
            swung = _swinging(plan, limb, side, turn)
            if swung is None:
                continue
            _set_limb(draft, limb, side, (float(swung[0]), float(swung[1])))
            # off the ground but near it: over its place, not along the ground (the
            # place it left or goes down on, whichever is nearer in the turn)
            places = [(min(abs(turn - tm[1]), abs(turn - tm[2])), r, at)
                      for r, (sd, at) in (plan.hands if limb == "arm" else plan.feet).items()
                      for tm in (plan.timing[r],) if sd == side]
            away, role, at = min(places, key=lambda p: p[0])
            if limb == "leg":
                _foot_clear(run, draft, side, at, plan.pitch[role], away)
            else:
                _hand_clear(run, draft, side, shoulder, at, away)
                draft.placed_arms.add(side)  # (over its place, as low as it may be there)


def _foot_clear(run: ControllerRun, draft: Draft, side: str, at: tuple[float, float],
                pitch_at: float, away: float) -> None:
    """A foot off the ground goes up and down over its place, not along the ground (the
    foot-skate rule: bench/synthesis_check.py): within SETTLE_DEG of the turn of leaving
    or going down its lower point (toe or heel, as low now) is drawn over where that
    point is on its place (all the way as it leaves or lands: it peels off about its toe,
    or its heel, as a real foot does), and it is above the 5 cm band once it is
    CLEAR_OFF_PX off there, and CLEAR_SLOPE px higher for each px more, up to CLEAR_LEG
    of the leg; the leg reaches (two-link IK, its knee forwards as on its place) for the
    ankle so placed. (Swinging as the body turned, a foot left and landed 2-5 px a frame
    along the ground: 2 skating frames a cartwheel; its ankle held over its place, the
    foot pitching about it as it left slid its toe 0.8 px a frame along the ground as it
    rose 1.6, wheel21, the bobble character: 0.64 m/s.)"""
    assert draft.root is not None
    rel = draft.relative(f"ankle_{side}")
    swung = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
    w = 1.0 - smoothstep(away / SETTLE_DEG)
    pitch, leg = float(draft.key[LINK[f"heel_{side}"]]), draft.skeleton.leg_length(side)
    heel, toe = foot_points(draft.skeleton, side, swung, pitch, draft.spin)
    heel0, toe0 = foot_points(draft.skeleton, side, at, pitch_at)
    # which point is held: the lower one, blended over the 5 cm band's height (level,
    # both are: on the ground each is over its own place at once)
    toe_w = smoothstep(0.5 + (heel[1] - toe[1]) / (2.0 * CLEAR_BAND_LEG * leg))
    low_x = heel[0] + (toe[0] - heel[0]) * toe_w            # the held point, swung ...
    low_at = heel0[0] + (toe0[0] - heel0[0]) * toe_w        # ... and on its place
    # the point held goes from the lower one to the ankle as that rises from the top of
    # the 5 cm band to twice as high (it cannot skate there; held there, the foot caught
    # up after at 39.4 px a 60 fps frame: drawn in 1 s it played x1.06; gone over by the
    # top of the band, a toe rising 3.6 px went 0.74 along the ground, bobble)
    band = CLEAR_BAND_LEG * draft.skeleton.leg_length(side)
    up = smoothstep(min(heel[1] - run.ground(heel[0]), toe[1] - run.ground(toe[0])) / band
                    - 1.0)
    low_x += (swung[0] - low_x) * up
    low_at += (at[0] - low_at) * up
    ankle = (swung[0] + (low_at - low_x) * w, swung[1])
    heel, toe = foot_points(draft.skeleton, side, ankle, pitch, draft.spin)
    low = min(heel[1] - run.ground(heel[0]), toe[1] - run.ground(toe[0]))
    off = abs(low_x + ankle[0] - swung[0] - low_at)
    need = min(CLEAR_SLOPE * off + CLEAR_BAND_LEG * leg * smoothstep(off / CLEAR_OFF_PX),
               CLEAR_LEG * leg)
    target = (ankle[0], ankle[1] + max(need - low, 0.0))
    if math.dist(target, swung) > 1e-6:          # (the knee forwards, as on its place)
        _set_limb(draft, "leg", side, _limb_ik(draft, "leg", side, draft.root, target))


def _hand_clear(run: ControllerRun, draft: Draft, side: str, shoulder: tuple[float, float],
                at: tuple[float, float], away: float) -> None:
    """A hand coming down or leaving touches the ground only on its place (it would rest
    on the floor, contact.clear_arms, and slide along it there): as a foot (_foot_clear),
    within SETTLE_DEG of the turn of leaving or going down it is drawn over its place,
    and it is above the 5 cm band once CLEAR_OFF_PX off its place (1-3 frames of a hand
    skating), and CLEAR_SLOPE px up for each px more, up to CLEAR_LEG of the leg; lower,
    the arm reaches (two-link IK) for the point that high over where it is."""
    assert draft.root is not None
    rel = draft.relative(f"hand_{side}")
    swung = (draft.root[0] + float(rel[0]), draft.root[1] + float(rel[1]))
    w = 1.0 - smoothstep(away / SETTLE_DEG)
    hand = (swung[0] + (at[0] - swung[0]) * w, swung[1])
    off, leg = abs(hand[0] - at[0]), draft.skeleton.leg_length(side)
    # above the band as it goes away from its place, but risen to it over HAND_RISE_DEG of
    # the turn (once off its place by CLEAR_OFF_PX at once, the hand popped 9 px up as it
    # left and the elbow 15 px in a tenth of a degree: the governor slowed the 1 s
    # cartwheel x1.13 for it; it starts off its place at the speed of the ground, still)
    band = CLEAR_BAND_LEG * leg * smoothstep(off / CLEAR_OFF_PX) * smoothstep(away / HAND_RISE_DEG)
    need = run.ground(hand[0]) + ARM_CLEAR_PX + min(CLEAR_SLOPE * off + band, CLEAR_LEG * leg)
    target = (hand[0], max(hand[1], need))
    elbow = draft.relative(f"elbow_{side}")
    low = draft.root[1] + float(elbow[1]) - run.ground(draft.root[0] + float(elbow[0]))
    if math.dist(target, swung) > 1e-6 or low < GROUND_KEEP_PX:
        _set_limb(draft, "arm", side, _limb_ik(draft, "arm", side, shoulder,
                                               _elbow_up(run, draft, side, shoulder, target)))


def _elbow_up(run: ControllerRun, draft: Draft, side: str, shoulder: tuple[float, float],
              target: tuple[float, float]) -> tuple[float, float]:
    """The hand's target raised as little as keeps its elbow GROUND_KEEP_PX above the
    ground (issue 16: a hand of the reach character, its arms twice its legs, leaving the
    ground with its shoulder low put the elbow 4-10 px through the floor)."""
    def ok(y: float) -> bool:
        e = _elbow(draft, side, shoulder, (target[0], y))
        return e[1] >= run.ground(e[0]) + GROUND_KEEP_PX

    if ok(target[1]):
        return target
    lo, hi = target[1], max(target[1], shoulder[1]) + draft.skeleton.length(f"upper_arm_{side}")
    if not ok(hi):
        return target
    for _ in range(20):
        m = 0.5 * (lo + hi)
        lo, hi = (lo, m) if ok(m) else (m, hi)
    return target[0], hi
