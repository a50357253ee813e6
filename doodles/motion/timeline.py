"""The one timeline: motions in, the character's pose at any time out (thesis 4.3.2).

Everything that plays motions plays them here: `simulate` (the timeline run to its end,
doodles/motion/simulate.py), the app (the same timeline fed as the analyser finds motions,
doodles/app/performer.py) and 3D (the same timeline with a placement on the ground planes,
doodles/world/perform3d.py). No pygame, no world: where a motion happens is a Placer's.

The chain: each motion is a controller Run (doodles/motion/synth/runner.py) starting from
the body the one before left, back to back, when the one before really ends (a motion too
fast for a body is slowed down, so it ends later than drawn). After the last move of a
stroke (nothing queued, or the next move begins another stroke) the character recovers to
standing (doodles/motion/synth/recover.py; its frames have no motion), and the next stroke
starts after it.

Placement (Placer.begin): in 2D (Flat, the app's rule) the very first motion of a fresh
timeline starts where it is drawn. One that begins a new stroke farther than far_px from
where the character stands (from rest: any far one) is reached by bounds first (Placer.
travel: runs with no motion, like a recovery, from standing to the stroke's start, each a
bound within a bound's reach, bound_reach_px, the way split into the fewest equal ones,
each as quick as the joint-speed limit lets its flight be; one Act per bound, the first
standing in for the cue in a switch's undo): placed there in one frame, the whole body
popped hundreds of px, where between strokes nothing may move more than a frame's
joint-speed limit (issue 16); one jump of any length flew up to a screen's width holding
one shape (fifth review, F8); six bunny hops took 2.8 s, a move of its own nobody drew
(sixth review, F4: the travel is not a move of its own, so it is brief). 3D
places each motion on the ground, and a stroke begun afresh far away is bounded to the
same way, forwards, turning towards it (doodles/world/perform3d.py, Ground3D.travel).

Preparation: a Run is planned and timed before it plays (a trial of the whole motion,
10-60 ms of work at once). `prepare(budget)` does up to `budget` poses of that work for
whatever follows (the next move, or the recovery), so a live caller spreads it over
frames (doodles/motion/synth/pacing.py); `play(t, budget)` hands over runs that end before
t, each prepared by up to `budget` poses first (None: all of it); one not ready then stops
the clock at the end of the run before it (the caller's clock waits). Either way the same
Runs: the result is the same whatever the budget, so the app shows what `simulate` prints.

Switches (issue 14; thesis 4.2.6): the app is handed likely moves before they are certain,
and `withdraw(n)` takes back the last n added when the certain reading turns out
otherwise. One not started yet is simply dropped. One that has started is cut: the
timeline goes back to the body, placement and count it had before the wrong move began,
the right move is prepared from there (the character holds the frame it was cut at
meanwhile, as the clock waits for any move not ready), and it plays as far through its
doodle as the wrong move had got through the same drawing (a step that turns out a
moonwalk's first arc goes on into the glide, not back to the start), the pose shown
easing from the cut frame into it over the shortest blend that keeps every joint within
the frame limit. Everything after is what the right moves alone would have made, so the
character ends where `simulate` ends; a replay, having nothing to take back, is as before.
"""

from __future__ import annotations

import itertools
import math
from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, Protocol

import numpy as np

from doodles.character.model import Character
from doodles.character.skeleton import LINK, centre_of_mass, joint_positions
from doodles.config import default_config, read_yaml
from doodles.motion.synth.behaviours import clamp_reach
from doodles.motion.synth.bounce import BoundRun
from doodles.motion.synth.flight import rise
from doodles.motion.synth.governor import STEP_FPS, TARGET_STEP_PX, Moves
from doodles.motion.synth.ik import planted_ankle
from doodles.motion.synth.interp import smoothstep
from doodles.motion.synth.keyframes import parse_keyframes
from doodles.motion.synth.limits import MAX_SPEED_PX_S
from doodles.motion.synth.pose import Draft, Pose, solve
from doodles.motion.synth.recover import recovery
from doodles.motion.synth.registry import (
    ControllerSpec,
    controller_for,
    default_controllers,
    parse_controller,
)
from doodles.motion.synth.runner import Body, Foot, Run
from doodles.motion.types import Motion
from doodles.places import CONTROLLERS_DIR

Ground = Callable[[float], float]        # world height (y up) of the ground at x


def rest_body(character: Character, ground: Ground, x: float, stand: np.ndarray) -> Body:
    """Standing still, feet together with their ankles at x (thesis A.3: starts at rest)."""
    key = stand.copy()
    for link, value in character.rest_pose.items():
        key[LINK[link]] = value
    draft = Draft(character.skeleton, key)
    targets = {s: planted_ankle(character.skeleton, s, x, 0.0, ground) for s in ("l", "r")}
    rx = sum(targets[s][0] - draft.relative(f"ankle_{s}")[0] for s in targets) / 2
    ry = sum(targets[s][1] - draft.relative(f"ankle_{s}")[1] for s in targets) / 2
    draft.root = clamp_reach(draft, (rx, ry), targets)
    draft.targets = targets
    pose = solve(draft)
    feet = {s: Foot(True, x, tuple(pose.joint(f"ankle_{s}")), 0.0) for s in ("l", "r")}
    return Body(pose, feet)


@dataclass(frozen=True)
class Cue:
    """A motion to perform. stroke: the motions of one stroke share it (a recovery follows
    the last of them); place: what a Placer needs to place it (3D), else None."""

    motion: Motion
    stroke: Hashable
    place: Any = None


@dataclass
class Act:
    """One Run of the timeline: a cue's move, or the recovery after one (cue: that move's)."""

    cue: Cue
    run: Run
    recovery: bool                  # a run with no motion: a recovery, or a travel
    placed: bool                    # the character was placed at the move's start first
    where: Any                      # the Placer's: where on the ground this run is
    base: Act | None                # the act it follows (None: it starts from rest)
    steps: Iterator[None] = field(repr=False)
    done: int = 0                   # poses of its preparation made so far
    index: int | None = None        # moves performed before it (its motion_index)
    travel: bool = False            # the jump to a far stroke's start, before its move
    start: Body | None = None       # the body it starts from
    blend: Blend | None = None      # a switch eases into it (Timeline.withdraw)
    undo: tuple | None = None       # the timeline as it was before it started (a switch
                                    # rewinds to it: previous, fresh, count, timings, ended)

    def advance(self, count: int | None) -> bool:
        """Prepare up to `count` more poses (None: all); is it ready to play?"""
        if count is None:
            self.run.prepare_now()
            return True
        for _ in range(count):
            if self.run.prepared:
                break
            next(self.steps, None)
            self.done += 1
        return self.run.prepared


# A switch (issue 14: the character started a likely move that the certain reading has
# turned out otherwise; Timeline.withdraw): the right move is played from the body the
# wrong one started from, as far through its doodle as the wrong one had got through the
# same drawing, and the pose shown eases from the frame shown at the switch into it
# (link angles and hips, smoothstep) over the shortest of these that keeps every joint
# within the joint-speed limit, seams included (issue 3: 40 px a 60 fps frame):
BLEND_S = (0.15, 0.25, 0.4, 0.6, 0.9, 1.4)


@dataclass
class Blend:
    """A switch's ease from the frame shown at the cut into the right move's run: what is
    shown is the run's own pose plus the difference the cut left (link angles the short
    way round, and the hips), fading from all of it at t0 to none after `seconds`
    (smoothstep). The run's own movement shows from the first frame (a flip's spin goes
    on turning), and the difference is a fixed one that only fades: it cannot grow."""

    pose: Pose                  # the frame shown at the cut
    start: Pose                 # the run's own pose then
    t0: float
    seconds: float = BLEND_S[0]

    def __post_init__(self) -> None:
        turn = np.asarray(self.pose.absolute) - np.asarray(self.start.absolute)
        self._turn = (turn + 180.0) % 360.0 - 180.0
        self._shift = np.asarray(self.pose.root) - np.asarray(self.start.root)
        self._key = self.pose.key - self.start.key

    def weight(self, t: float) -> float:
        return smoothstep(min(1.0, max(0.0, (t - self.t0) / max(self.seconds, 1e-9))))

    def apply(self, skeleton, b: Pose, t: float) -> Pose:
        """What is shown at t, the run's pose being b (a skeleton at every step: link
        angles and hips are eased, joints follow by forward kinematics)."""
        left = 1.0 - self.weight(t)
        if left <= 0.0:
            return b
        root = (float(b.root[0] + self._shift[0] * left), float(b.root[1] + self._shift[1] * left))
        absolute = tuple(float(v) for v in np.asarray(b.absolute) + self._turn * left)
        joints = joint_positions(skeleton, root, list(absolute))
        return Pose(root, absolute, joints, b.key + self._key * left,
                    centre_of_mass(skeleton, joints), b.spin)


def _largest_move(a: np.ndarray, b: np.ndarray) -> float:
    step = b - a
    return float(np.sqrt((step * step).sum(axis=1).max()))


@dataclass
class Pending:
    """A switch waiting for the right move to be prepared: the pose shown meanwhile (the
    frame the switch cut at), how far through the drawing the wrong moves had got (pen
    time), and the act the right move follows (None: it starts from rest)."""

    pose: Pose
    drawn_to: float
    base: Act | None
    cue: Cue                    # the first move taken back
    by_place: bool = False      # the right move is the wrong one drawn further (a grown
                                # line): go on from where the body is along it


@dataclass(frozen=True)
class Timing:
    """How one motion was played: when, for how long, and whether it had to be slowed."""

    t_begin: float             # playback time (s)
    t_end: float
    drawn_s: float             # how long its doodle took to draw
    stretch: float             # t_end - t_begin = drawn_s x stretch (runner.py)
    literal: Moves             # the governor's trial at the drawn time
    played: Moves              # ... and as played (NaN: not governed)
    teleported: bool           # placed at its start in one frame (3D: a plan afresh)
    travelled: bool = False    # a new stroke far away: the character jumped there first


@dataclass(frozen=True)
class Shown:
    """The character at one time: its pose, and what it is doing (kind None: resting or
    recovering, state None: resting)."""

    t: float
    pose: Pose
    kind: str | None
    state: str | None
    planted: tuple[str, ...]
    index: int | None
    act: Act | None             # the run it comes from (None: standing at rest)
    where: Any                  # the Placer's: where on the ground


class Placer(Protocol):
    def begin(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
              ) -> tuple[Body, Motion, bool, Any]:
        """The body `cue`'s motion starts from (given the body it would), the motion as it
        is performed, whether the character was placed at its start, and where it is."""
        ...

    def held(self, act: Act) -> Any:
        """Where a recovery after `act` is (it stays where the move left the character)."""
        ...

    def travel(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
               ) -> tuple[Motion, Any] | None:
        """The motion that takes the character from `body` to where `cue` starts, played
        before it, and where it is played (None: it starts from `body`, or is placed by
        begin)."""
        ...


# The way to a far stroke's start (Placer.travel), as a body gets there: a run of bounds,
# each a real jump (crouch, push, tuck, reach and landing, backwards with the jump's
# backward keys: doodles/controllers/travel/), the way split into the fewest equal ones
# within a bound's reach (config.yaml app.travel_bound_legs). It was placed there in one
# frame (issue 16), then one jump of any length, a cut-out thrown across the screen (fifth
# review, F8), then bounds within a standing jump's reach (2 legs, 1.6 backwards) of
# 0.4-0.55 s each with a held landing: in the bundled `moves` 974 px in 6 bounds, 4.85 s
# of the session's 21.3 with the 690 px one, the longest continuous move of the session,
# one nobody drew (sixth review, F4). The travel is not a move of its own (the owners'
# decision): fewer, bigger bounds, each as quick as the joint-speed limit lets its flight
# be (travel_jump; config.yaml app.travel_flight_share), a rebound from each landing, the
# landing between two a bounce (doodles/motion/synth/bounce.py; seventh review, F4).
BOUND_HEIGHT = 0.25                 # the feet clear a quarter of the bound ...
BOUND_HEIGHT_LEGS = (30.0 / 112.0, 100.0 / 112.0)   # ... within these (legs; 30-100 px
                                    # for the default's 112 px leg): up to 60 px, a 450-600
                                    # px bound flew with the CoM 33-43 px over standing,
                                    # towed on a wire (seventh review F4: rise 0.055-0.092
                                    # per px flown; drawn jumps 0.21-1.56); 100 doubles it
                                    # (0.12-0.19) and keeps the travel's time within ~6 %
                                    # (120: 0.16-0.21, but 900 px in 1.22 s, `moves`' 975 px
                                    # 1.32). In legs, as the bound's reach is: in px, stilts'
                                    # 783 px bound rose 0.10 of its length, sitting in the
                                    # air (eighth review N4)
ARRIVED_LEGS = 0.1                  # bounding ends within this many legs of the start
ARRIVE = "arrive"                   # ... and then settles there (travel/arrive.yaml)
BOUNCING = "-on"                    # a bound's kind when another follows (travel_controllers)
CLEAR_PX = 45.0                     # the feet's arc passes this far over ground on the way
                                    # (the legs reach down for the landing below it: at 20
                                    # px levels/steps.yaml's bounds were slowed x5.9)


def bound_reach_px(character: Character) -> float:
    """The longest bound of the way to a far stroke (config.yaml app.travel_bound_legs)."""
    return default_config().app.travel_bound_legs * character.skeleton.leg_length("l")


def bound_px(distance_px: float, reach_px: float) -> float:
    """The next bound's length towards a point distance_px away: the way left split into
    the fewest equal bounds within reach_px (each bound of one travel the same length)."""
    bounds = max(1, math.ceil(distance_px / reach_px - 1e-6))
    return distance_px / bounds


# Holes on the way (a level's pit): a body bounds to the edge and over, it does not land in
# one and climb out (levels/gap.yaml: an equal split put a bound in the pit, 5.9 s and a
# joint 57 px in a frame climbing out, where the one jump had cleared it). A hole is
# ground this far below both ends of the way behind a cliff (a drop as deep within a
# foot's length); a valley between hills is ground to land on (levels/hills.yaml).
PIT_LEGS = 0.25                     # (28 px for the default character; steps.yaml's are 25)
EDGE_LEGS = 0.15                    # the feet land no nearer a hole's edge than this
PIT_STRETCH = 1.25                  # a hole wider than a bound's reach: one this much longer


def bound_landing(x0: float, x1: float, reach_px: float, leg_px: float, ground: Ground
                  ) -> float:
    """Where the next bound from x0 towards x1 lands (ground: world height, y up): the way
    split into the fewest equal bounds within reach_px (bound_px); if that is in a hole or
    the way to it crosses a bump, the farthest solid ground within reach (not nearer than a
    quarter of it) it can fly to clear, else the nearest past the hole within PIT_STRETCH x
    reach, else the even split after all."""
    way = x1 - x0
    sign = 1.0 if way > 0 else -1.0
    deep, edge = PIT_LEGS * leg_px, EDGE_LEGS * leg_px
    along = np.arange(0.0, abs(way) + edge, 2.0)
    height = np.array([ground(x0 + sign * d) for d in along])
    window = max(1, int(round(edge / 2.0)))
    drops = np.abs(height[window:] - height[:-window]) > deep
    cliff = float(along[int(np.argmax(drops))]) if drops.any() else math.inf   # the first
    floor = min(ground(x0), ground(x1)) - deep                                 # cliff's

    def solid(d: float) -> bool:
        return all(d + e < cliff or ground(x0 + sign * (d + e)) >= floor
                   for e in (-edge, 0.0, edge))

    def clear(d: float) -> bool:        # nothing on the way higher than both ends by more
        over = height[along <= d]       # than a hole is deep (a box, a platform: bumps)
        return over.max() <= max(ground(x0), ground(x0 + sign * d)) + deep

    if abs(way) <= reach_px and clear(abs(way)):
        return x1                                # the last bound: on the stroke's start
    even = x0 + math.copysign(bound_px(abs(way), reach_px), way)
    if solid(abs(even - x0)) and clear(abs(even - x0)):
        return even
    for d in np.arange(min(reach_px, abs(way)), 0.25 * reach_px, -2.0):
        if solid(float(d)) and clear(float(d)):
            return float(x0 + sign * d)
    for d in np.arange(reach_px, min(abs(way), PIT_STRETCH * reach_px), 2.0):
        if solid(float(d)) and clear(float(d)):
            return float(x0 + sign * d)
    return even if abs(way) > reach_px else x1


def travel_jump(x0: float, y0: float, x1: float, y1: float, t0: float, stroke: int,
                kind: str = "bound", top: float = math.inf, goes_on: bool = False, *,
                leg_px: float) -> Motion:
    """One bound on the way to a far stroke's start: from (x0, y0) to (x1, y1) (screen px,
    y down; within a bound's reach), drawn from t0 (a run's own clock: only its length
    counts); kind: "bound" from standing, "rebound" from the landing of the one before
    (doodles/controllers/travel/); top: the screen y the apex must reach at least for the
    feet to clear the ground on the way (clearing_apex). It is drawn in its flight's time
    over the flight's share
    of its controller: the CoM rising and falling its height on two half-parabolae as it
    goes the bound's length, leaving and meeting the ground at app.travel_flight_share of the
    joint-speed limit (limits.min_rise_time's rule, with the travel's share): the body can
    do it as planned, so the speed governor never has to slow it; never shorter than
    app.travel_bound_min_s. goes_on: another bound follows this one's landing, which is
    then a bounce's contact (kind + BOUNCING: doodles/motion/synth/bounce.py). leg_px:
    the character's leg, which the bound's height follows (BOUND_HEIGHT_LEGS)."""
    settings = default_config().app
    kind = kind + BOUNCING if goes_on else kind
    distance = abs(x1 - x0)
    lo, hi = (legs * leg_px for legs in BOUND_HEIGHT_LEGS)
    height = min(max(BOUND_HEIGHT * distance, lo), hi)
    speed = settings.travel_flight_share * MAX_SPEED_PX_S
    # the rise from the take-off's ground and the fall to the landing's, each half of the
    # flight, half the way along (flight.plan_flight)
    apex_y = min(min(y0, y1) - height, top)
    climb = max(y0, y1) - apex_y
    flight_s = 2.0 * math.hypot(2.0 * climb, distance / 2.0) / speed
    seconds = max(flight_s / air_share(travel_controllers()[kind]), settings.travel_bound_min_s)
    return Motion(kind, 0, t0, t0 + seconds, (x0, y0), (x1, y1), ((x0 + x1) / 2, apex_y),
                  "right" if x1 >= x0 else "left", stroke=stroke)


def clearing_apex(x0: float, x1: float, ground: Ground) -> float:
    """The screen y a bound's apex (half-way) must reach at least for the feet's arc, two
    half-parabolae from the ground at x0 to the ground at x1 (flight.rise), to pass over
    any ground on the way higher than the end it rises from or falls to, by CLEAR_PX at
    the apex and by that share of it nearer the ends (ground: world height, y up). A box
    between the ends was cleared by 10 px (levels/park.yaml): the feet were pushed up
    over its corner 60-95 px a frame and the governor slowed the bound x5-x9."""
    y0, y1, mid = -ground(x0), -ground(x1), 0.5 * (x0 + x1)
    top = math.inf
    for x in np.linspace(x0, x1, 2 + int(abs(x1 - x0) // 4))[1:-1]:
        rising = abs(x - x0) <= abs(mid - x0)
        base = y0 if rising else y1
        u = abs(x - x0) / abs(mid - x0) if rising else abs(x1 - x) / abs(x1 - mid)
        above = base + ground(x)                # how much higher than this half's end
        if above > 0.0:                         # the arc over it by CLEAR_PX at the apex,
            top = min(top, base - above / max(rise(u), 1e-3) - CLEAR_PX)   # less near the
    return top                                                            # ends


def arrival(before: Act, t0: float) -> Motion | None:
    """After the last bound has landed on the stroke's start (before): the settle over the
    feet there (doodles/controllers/travel/arrive.yaml), or None once it has settled."""
    landed = before.run.motion
    if landed.kind == ARRIVE:
        return None
    seconds = default_config().app.travel_arrive_s
    return Motion(ARRIVE, 0, t0, t0 + seconds, landed.end, landed.end, landed.end,
                  landed.direction, stroke=landed.stroke)


def air_share(spec: ControllerSpec) -> float:
    """The share of a controller's time its flight states have (its YAML's fractions,
    normalised to sum 1 as planning's are: a bounce's landing is not a bound's)."""
    return sum(st.fraction for st in spec.states
               if any(name == "flight" for name, _ in st.behaviours)) / sum(
                   st.fraction for st in spec.states)


@lru_cache(maxsize=1)
def travel_controllers() -> dict[str, ControllerSpec]:
    """The travel's bounds (doodles/controllers/travel/*.yaml) by name; no doodle makes them.
    A bound another follows is a bounce (kind + BOUNCING): the same controller with its
    landing as brief as its param bounce_landing says (the contact, with the next one's
    push, in about 0.08 s), where the travel's last landing runs out (seventh review F4)."""
    keyframes = CONTROLLERS_DIR / "keyframes.yaml"
    shared = parse_keyframes(read_yaml(keyframes), str(keyframes))
    specs = [parse_controller(read_yaml(p), str(p), shared, triggered=False)
             for p in sorted((CONTROLLERS_DIR / "travel").glob("*.yaml"))]
    out = {spec.motion: spec for spec in specs}
    for spec in specs:
        share = spec.params.get("bounce_landing")
        if share is None:
            continue
        last = max(j for j, st in enumerate(spec.states) if st.until == "contact") + 1
        states = tuple(replace(st, fraction=float(share)) if j == last else st
                       for j, st in enumerate(spec.states))
        params = {**spec.params, "landing_keep": float(spec.params.get("bounce_keep", 0.7)),
                  "landing_lead_leg": float(spec.params.get("bounce_lead_leg", 0.6))}
        out[spec.motion + BOUNCING] = replace(spec, motion=spec.motion + BOUNCING,
                                              states=states, params=params)
    return out


class Flat:
    """2D: the unrolled ground is the scene's own (module doc: placing a far stroke)."""

    def __init__(self, far_px: float) -> None:
        self.far_px = far_px

    def begin(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
              ) -> tuple[Body, Motion, bool, Any]:
        motion = cue.motion
        # the very first move starts where drawn; any other far one was jumped to (travel)
        placed = before is None and timeline.fresh
        if placed:
            body = timeline.rest_body(motion.start[0])
        return body, motion, placed, None

    def held(self, act: Act) -> Any:
        return None

    def travel(self, timeline: Timeline, cue: Cue, body: Body, before: Act | None
               ) -> tuple[Motion, Any] | None:
        motion, previous = cue.motion, timeline.previous
        x0, x1 = body.feet_x, motion.start[0]
        leg = timeline.character.skeleton.leg_length("l")
        if before is not None and before.travel:
            if abs(x1 - x0) <= ARRIVED_LEGS * leg:   # the last bound has landed there
                settle = arrival(before, motion.start_time)
                return None if settle is None else (settle, self.held(before))
        elif before is None and timeline.fresh:
            return None                          # the first move: starts where drawn
        elif before is not None and previous is not None and previous.stroke == cue.stroke:
            return None                          # its stroke goes on from the body
        elif not abs(x1 - x0) > self.far_px:
            return None
        ground = timeline.ground                 # screen y (down) of the ground at both ends
        land = bound_landing(x0, x1, bound_reach_px(timeline.character), leg, ground)
        kind = "rebound" if before is not None and before.travel else "bound"
        top = clearing_apex(x0, land, ground)
        hop = travel_jump(x0, -ground(x0), land, -ground(land), motion.start_time,
                          motion.stroke, kind, top, abs(x1 - land) > ARRIVED_LEGS * leg,
                          leg_px=leg)
        return hop, self.held(before) if before is not None else timeline.where


STARTED_KEPT = 64     # cues started that a switch may still take back (within a stroke)


class Timeline:
    """Motions queued (add), prepared (prepare), played (play), shown (shown); the last
    ones added taken back (withdraw)."""

    def __init__(self, character: Character, ground: Ground, placer: Placer, x: float,
                 fresh: bool = True, governed: bool = True, recover: bool = True,
                 controllers: Mapping[str, ControllerSpec] | None = None,
                 where: Any = None) -> None:
        self.character, self.ground, self.placer = character, ground, placer
        self.governed, self.recover = governed, recover
        self.controllers = dict(controllers) if controllers is not None \
            else default_controllers()
        self.stand = next(iter(self.controllers.values())).keyframes["stand"]
        self.queue: deque[Cue] = deque()
        self.timings: list[Timing] = []
        self.ended: list[Shown] = []       # each move exactly as it ends (t: its run's end)
        self.switches = {"replaced": 0, "cut": 0}    # withdraw(): not started / started
        self.rest_at(x, fresh, where)

    def rest_body(self, x: float) -> Body:
        return rest_body(self.character, self.ground, x, self.stand)

    # --- control ------------------------------------------------------------------------
    def rest_at(self, x: float, fresh: bool = False, where: Any = None) -> None:
        """Stand still at x, forgetting everything queued (clear, undo, a new session)."""
        self.body: Body = self.rest_body(x)
        self.where = where
        self.queue.clear()
        self.t = 0.0
        self.fresh = fresh          # nothing performed yet: the first move may start anywhere
        self.previous: Cue | None = None    # the move performed last
        self.current: Act | None = None     # the run playing
        self.next: Act | None = None        # what follows it, being prepared
        self.count = 0
        self.started: deque[Act] = deque(maxlen=STARTED_KEPT)   # each cue's first act
        self.pending: Pending | None = None  # a switch, the right move being prepared

    def add(self, cues: Iterable[Cue | Motion]) -> None:
        """Queue motions (a Motion alone: a cue of its own stroke number)."""
        self.queue.extend(c if isinstance(c, Cue) else Cue(c, c.stroke) for c in cues)

    def withdraw(self, count: int, grown: bool = False) -> str | None:
        """Take back the last `count` motions added (likely moves the certain reading has
        turned out otherwise), before adding the right ones. Those not started are simply
        dropped ("replaced"). If one has started ("cut"), the timeline goes back to the
        body and state it had before the first of them started, and the right move plays
        from there, as far through its doodle as the wrong ones had got through the same
        drawing, eased into from the frame shown now (Blend); until it is prepared the
        character holds that frame. So everything after the switch is what the right
        moves alone would have made: it ends where the batch reading ends.

        grown: the right move is the first one taken back drawn further (a line read
        longer, pipeline.grows): its time drawn is not its place (a step's rest is part of
        it), so it goes on from the point of its run where the hips are as far along as
        they are in the frame shown, never back over ground already covered."""
        if count <= 0:
            return None
        queued = min(count, len(self.queue))
        for _ in range(queued):
            self.queue.pop()
        if self.next is not None and not self.next.recovery and self.next.cue not in self.queue:
            self.next = None
        late = count - queued
        if late <= 0:
            self.switches["replaced"] += 1
            return "replaced"
        late = min(late, len(self.started))
        first = self.started[-late]
        newest = self.started[-1]
        shown = self.shown()
        now, motion = self.current, newest.cue.motion
        if self.pending is not None:
            drawn_to = self.pending.drawn_to
        elif now is not None and now.cue is newest.cue and not now.recovery:
            run = now.run                        # the wrong move playing: how far it is
            drawn_to = motion.start_time + max(0.0, self.t - run.t_begin) / run.stretch
        elif now is not None and now.cue is newest.cue and now.travel:
            drawn_to = motion.start_time         # still jumping to its start
        else:
            drawn_to = motion.end_time           # played (its recovery, or resting)
        drawn_to = min(drawn_to, motion.end_time)
        assert first.undo is not None           # (every act a switch reaches has one)
        previous, fresh, count0, timings, ended = first.undo
        for _ in range(late):
            self.started.pop()
        self.previous, self.fresh, self.count = previous, fresh, count0
        del self.timings[timings:], self.ended[ended:]
        assert first.start is not None          # every act knows its start body
        self.body = first.start
        self.where = first.where
        self.current = self.next = None
        self.queue.clear()
        self.pending = Pending(shown.pose, drawn_to, first.base, first.cue, grown)
        self.switches["cut"] += 1
        return "cut"

    @property
    def run(self) -> Run | None:
        return None if self.current is None else self.current.run

    @property
    def busy(self) -> bool:
        return self.current is not None or bool(self.queue) or self.pending is not None

    # --- what follows -------------------------------------------------------------------
    def _stroke_ends(self, act: Act) -> bool:
        """Is this move the last of its stroke so far? Then the recovery follows it."""
        return not act.recovery and (not self.queue or self.queue[0].stroke != act.cue.stroke)

    def following(self) -> Act | None:
        """What starts when the current run ends (at rest: now), made if need be (not
        prepared); None when nothing does."""
        now = self.current
        if now is not None and self.recover and self._stroke_ends(now):
            if self.next is None or not self.next.recovery or self.next.base is not now:
                self.next = self._recovery_after(now)
            return self.next
        if now is None and self.pending is not None:       # a switch: what is right
            return self._switched(self.pending)
        if not self.queue:
            return None
        cue = self.queue[0]
        ready = self.next
        if ready is None or (ready.recovery and not ready.travel) or ready.cue is not cue \
                or ready.base is not now or (now is None and ready.run.t_begin != self.t):
            ready = self.next = self._move(cue, now)
        return ready

    def _switched(self, pending: Pending) -> Act:
        """After a switch: the right move from the body the wrong one started from, or,
        when the stroke has no more moves, the recovery the move before would have had
        (from rest: a settle where the character stood)."""
        ready, base = self.next, pending.base
        if self.queue:
            cue = self.queue[0]
            if ready is None or ready.cue is not cue or ready.recovery and not ready.travel:
                ready = self.next = self._move(cue, base, self.body, self.t)
            return ready
        if ready is None or not ready.recovery or ready.travel:
            if base is not None and not base.recovery and self.recover:
                ready = self._recovery_after(base)
            else:
                motion, spec = recovery(pending.cue.motion, self.body, self.ground)
                run = Run(motion, spec, self.character, self.ground, self.t, self.body,
                          self.governed, deferred=True)
                ready = Act(pending.cue, run, True, False, self.where, None,
                            run.preparing(), start=self.body)
            self.next = ready
        return ready

    def _move(self, cue: Cue, before: Act | None, body: Body | None = None,
              t_begin: float | None = None) -> Act:
        """The act of cue after `before` (None: from rest), from `body` at t_begin
        (default: the body `before` leaves, when it ends; a switch gives both)."""
        if body is None or t_begin is None:
            if before is None:
                body, t_begin = self.body, self.t
            else:
                body, t_begin = before.run.body_after(), before.run.t_end
        travel = self.placer.travel(self, cue, body, before)
        if travel is not None:                   # a far stroke: jump to its start first
            hop, where = travel
            spec = travel_controllers()[hop.kind]
            # a bound out of a bounce goes on at the speed the one before left it with
            carry = (before.run.carry_out if before is not None and before.travel
                     and isinstance(before.run, BoundRun) else None)
            bound = BoundRun(hop, spec, self.character, self.ground, t_begin, body,
                             self.governed, deferred=True, carry_in=carry)
            return Act(cue, bound, True, False, where, before, bound.preparing(), travel=True,
                       start=body)
        body, motion, placed, where = self.placer.begin(self, cue, body, before)
        spec = controller_for(motion.kind, self.controllers)
        run = Run(motion, spec, self.character, self.ground, t_begin, body, self.governed,
                  deferred=True)
        return Act(cue, run, False, placed, where, before, run.preparing(), start=body)

    def _recovery_after(self, act: Act) -> Act:
        body = act.run.body_after()
        motion, spec = recovery(act.run.motion, body, self.ground)
        run = Run(motion, spec, self.character, self.ground, act.run.t_end, body,
                  self.governed, deferred=True)
        return Act(act.cue, run, True, False, self.placer.held(act), act, run.preparing(),
                   start=body)

    def prepare(self, budget: int | None) -> bool:
        """Prepare what follows by up to `budget` poses (None: all); is it ready?"""
        ready = self.following()
        return ready is not None and ready.advance(budget)

    def next_ready(self) -> bool:
        """Is what follows made and prepared (so starting it costs nothing)?"""
        ready = self.next
        return ready is not None and ready is self.following() and ready.run.prepared

    # --- playing ------------------------------------------------------------------------
    def _start(self, act: Act) -> None:
        self.next = None
        if act.travel or not act.recovery:      # a cue's first run (its first bound, or
            if act.base is None or not act.base.travel:     # its move): a switch's undo
                act.undo = (self.previous, self.fresh, self.count, len(self.timings),
                            len(self.ended))
                self.started.append(act)
        if self.pending is not None:
            self._ease_into(act, self.pending)
            self.pending = None
        if not act.recovery:
            popped = self.queue.popleft()
            assert popped is act.cue, "a move starts in the order it was queued"
            self.previous = act.cue
            self.fresh = False
            act.index = self.count
            self.count += 1
        self.current = act
        self.where = act.where

    def start(self, budget: int | None = None) -> str | None:
        """At rest: start what is queued, once prepared (up to `budget` poses more now);
        the kind of the move begun ("" for the jump to a far stroke's start: its move
        begins later, in play), or None when it is not ready (the caller's clock waits)."""
        assert self.current is None, "start() is for a character at rest"
        if (not self.queue and self.pending is None) or not self.prepare(budget):
            return None
        act = self.next
        assert act is not None
        self._start(act)
        return "" if act.recovery else act.cue.motion.kind

    def _finish(self, act: Act) -> None:
        self.body = act.run.finish()
        self.where = self.placer.held(act)          # at rest, it stays there
        if not act.recovery:
            run = act.run
            self.timings.append(Timing(run.t_begin, run.t_end, run.drawn_s, run.stretch,
                                       run.governor.literal, run.governor.played,
                                       act.placed and (act.base is not None or
                                                       act.index != 0),
                                       act.base is not None and act.base.travel))
            planted = tuple(sorted(s for s, f in self.body.feet.items() if f.planted))
            self.ended.append(Shown(run.t_end, self.body.pose, act.cue.motion.kind,
                                    run.state_name(), planted, act.index, act, act.where))

    def play(self, t: float, budget: int | None = None) -> tuple[float, list[str]]:
        """Move the clock to t (never back): runs that end before t hand over to what
        follows, each prepared by up to `budget` more poses (None: all); one not ready
        stops the clock at the end of the run before it. (clock, kinds of moves begun)."""
        started: list[str] = []
        while self.current is not None and t > self.current.run.t_end:
            ending = self.current
            ready = self.following()   # a recovery: all that is left (spread over the move)
            if ready is not None and not ready.advance(None if ready.recovery else budget):
                self.t = ending.run.t_end            # not ready in time: the clock waits
                return self.t, started
            self._finish(ending)
            self.current = None
            if ready is None:
                break
            self._start(ready)
            blend = ending.blend        # a switch's blend longer than its move: it eases
            if blend is not None and blend.t0 + blend.seconds > ready.run.t_begin:
                ready.blend = blend     # on into what follows it, the same way
            if not ready.recovery:
                started.append(ready.cue.motion.kind)
        self.t = max(self.t, t)
        return self.t, started

    def shown(self, t: float | None = None) -> Shown:
        """The character at t (default: the clock): the current run's pose, or resting."""
        t = self.t if t is None else t
        act = self.current
        if act is None:
            pose = self.body.pose if self.pending is None else self.pending.pose
            return Shown(t, pose, None, None, ("l", "r"), None, None, self.where)
        pose, draft = act.run.pose_at(min(t, act.run.t_end))
        if act.blend is not None:
            pose = act.blend.apply(self.character.skeleton, pose, t)
        kind = None if act.recovery else act.cue.motion.kind
        return Shown(t, pose, kind, act.run.state_name(), tuple(sorted(draft.sites)),
                     None if act.recovery else act.index, act, act.where)

    def _ease_into(self, act: Act, pending: Pending) -> None:
        """A switch's right move starts now (the clock: self.t): as far through its doodle
        as the wrong moves had got (pending.drawn_to; at most so far that the blend ends
        within it), eased into from the frame the switch cut at, over the shortest
        BLEND_S whose frames (at two phases of a 60 fps grid, from the cut frame on and
        into the unblended move) keep every joint within TARGET_STEP_PX."""
        run = act.run
        played = run.drawn_s * run.stretch
        motion = act.cue.motion
        into = 0.0
        if not act.recovery and pending.by_place:
            into = self._as_far_along(run, motion, pending.pose)
        elif not act.recovery:
            into = max(0.0, pending.drawn_to - motion.start_time) * run.stretch
        for seconds in BLEND_S:           # (a longer blend starts that much earlier on)
            run.t_begin = self.t - min(into, max(0.0, played - seconds))
            blend = Blend(pending.pose, run.pose_at(self.t)[0], self.t, seconds)
            if self._blend_ok(run, blend):
                break
        act.blend = blend

    def _as_far_along(self, run: Run, motion: Motion, pose: Pose) -> float:
        """How far into the run (playback s) its hips first get as far along the travel
        as they are in `pose` (a grown line goes on from there; frames at STEP_FPS)."""
        played = run.drawn_s * run.stretch
        sign = -1.0 if motion.direction == "left" else 1.0
        frames = int(math.ceil(played * STEP_FPS))
        for k in range(frames + 1):
            s = min(played, k / STEP_FPS)
            here, _ = run.pose_at(run.t_begin + s)
            if (here.root[0] - pose.root[0]) * sign >= 0.0:
                return s
        return played

    def _blend_ok(self, run: Run, blend: Blend) -> bool:
        step = 1.0 / (2 * STEP_FPS)
        frames = int(math.ceil((blend.seconds + 1.0 / STEP_FPS) / step)) + 1
        skeleton = self.character.skeleton
        joints = [blend.pose.joints]
        for k in range(1, frames + 1):
            t = blend.t0 + k * step
            pose, _ = run.pose_at(min(t, run.t_end))
            joints.append(blend.apply(skeleton, pose, t).joints)
        return all(_largest_move(joints[k - 2], joints[k]) <= TARGET_STEP_PX
                   for k in range(2, len(joints))) and \
            _largest_move(joints[0], joints[1]) <= TARGET_STEP_PX

    def prepare_ahead(self, frames_left: float, minimum: int) -> None:
        """While a run plays: prepare what follows it a few poses (pacing.py), spread over
        part of the frames the current run has left."""
        from doodles.motion.synth import pacing
        ready = self.following() if self.current is not None else None
        if ready is not None:
            ready.advance(pacing.poses_this_frame(ready.done, ready.run.drawn_s,
                                                  frames_left, minimum))

    def run_to_end(self, fps: float) -> list[Shown]:
        """Every pose from t = 0 every 1/fps s to the end of the last run, everything
        queued performed back to back (what `simulate` prints)."""
        if not fps > 0 or not math.isfinite(fps):
            raise ValueError("fps must be a positive number")
        if not self.queue:
            return [self.shown(0.0)]
        self.start(None)
        out: list[Shown] = []
        for k in itertools.count():
            t = k / fps
            last = self.current
            assert last is not None
            if t > last.run.t_end and self.following() is None:    # past the last run
                if k > last.run.t_end * fps + 1e-9:
                    break
                out.append(self.shown(t))              # (within rounding of its end)
                continue
            self.play(t)
            out.append(self.shown(t))
        self.end()
        return out

    def end(self) -> None:
        """The run playing ends now, nothing after it (its Timing and end pose kept)."""
        if self.current is not None:
            self._finish(self.current)
            self.current = None
