"""The Must shows of issue 3, checked on the real motions the analyser gives for real doodles.

    python bench/synthesis_check.py [--fps 60] [--split tuning stress heldout sessions]
                                    [--show-failures N] [--touch N] [--by-kind]

Every corpus session (tests/corpus/<split>/*.json, sessions/*.yaml) is analysed
(doodles.pipeline.analyze) and simulated at `fps`; each motion is checked, frame by frame:

- landing:   after a jump, hop, jump-stomp or flip the ankles' mean x is within 3 px of
             the motion's end x (thesis A.1: the feet land on the doodle's end); after a
             leap (lands_on: lead) the ankle of the foot that came down first; after a
             skip (a step after the landing) the ankle of the stepping foot
- sink:      no toe or heel more than 1 px below the ground
- planted:   in walk, tiptoe and stomp a heel or toe on the ground (within 0.5 px) in two
             frames in a row moves < 1 px between them (thesis A.3: the support foot does
             not move)
- bones:     every link within 1 % of its length;  finite: no NaN or infinity
- speed:     no joint moves more than 40 px between two frames (scaled to 60 fps)
- apex:      a jump's CoM peaks within 5 px of the doodle's apex height, unless the apex
             was not above the take-off and landing CoM (thesis A.1: then it is raised
             and the CoM must still rise above both)
- duration:  each motion lasts as long as its doodle took to draw (within one frame), or
             is stretched exactly as much as the speed limit needed: it plays drawn time x
             its stretch (within one frame), at its drawn time the governor's trial found
             it too fast, and at its stretch the trial of its own frames finds it exactly
             at the limit (doodles/motion/synth/governor.py: a frame's largest move at
             38 px, or the top speed at 39 px per 1/60 s, whichever is reached first)
- clearance: (config.yaml motion.jump_apex: feet, issue 16) at a jump's top (the frame
             its CoM peaks) the body's lowest point is within 3 px of the drawn apex (a
             hop's or skip's up to behaviours.TUCK_CLEAR_LEG of the leg higher: its feet
             are tucked clear of the bar; in thesis mode, jump_apex: com, this is the
             `apex` check instead)
- over:      (issue 16, review 5 F4) a hop or skip (an airborne move a hat starts, not
             spinning) clears its doodle's drawn top along
             its length, not at one point: over the frames in the air (no foot planted), no
             joint whose x lies within the middle half of the top (the points drawn within
             8 px of its highest, the first doodle's: a skip's hat), and farther than a
             foot's length (heel and toe) from where the feet take off and land (a hat drawn
             with its sides leaning in has its bar over them: no foot can be above the bar
             where it stands), is more than 3 px below the top's height; its figures
             (median and worst depth, how many over 10 px) are printed too. With no
             stroke at hand (a hand-made motion) the motion's own `top` is the top, and a
             motion without one is not checked
- skate:     the foot-skate ratio as the motion-synthesis literature measures it: the
             share of frames in which a heel or toe below 5 cm moves faster than 0.5 m/s
             along the ground, at the character's scale (its leg = 90 cm); states that
             glide a foot on purpose (slide_foot: moonwalk, shuffle, slide) are not counted
- rest:      after the last move of each stroke the character recovers: within 1 s every
             joint is within 2 px of the standing pose at its feet, nothing moving more
             than 40 px a frame on the way (doodles/motion/synth/recover.py)
- (figures, not checks) the recovery's CoM past its rest: how far the CoM goes beyond
             where it comes to rest over the feet, per motion and direction (a recovery
             goes straight to over the feet, never past and back: issue 16); after a
             move travelling leftwards (backwards: the character faces right) the
             stepping knee's lead in front of the hips while its foot is in the air,
             beyond where a straight leg to the foot would put it
- seams:     between two motions no pop (a step more than 3x its neighbours' + 3 px) and
             no frozen stretch (0.2 s with no joint moving 0.05 px); a new stroke that
             starts far from the character places it there (the app's rule), which is
             counted as a teleport, not a seam; a new stroke after the recovery to
             standing starts from rest, so only its pops count there

It prints each check's pass rate (over the motions, or the seams, it applies to), the
failures, how many motions kept their drawn timing and how much the others were slowed
(median and largest factor; --by-kind: per motion kind and direction too, with the worst's
session and motion), and how many times faster than real time the synthesis ran.
A benchmark prints figures; tests/test_synthesis_corpus.py asserts the same checks on a
fixed sample.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from doodles.character.model import character_from_dict  # noqa: E402
from doodles.character.skeleton import END, JOINT_NAMES, START  # noqa: E402
from doodles.config import default_config  # noqa: E402
from doodles.io.character import load_character  # noqa: E402
from doodles.io.session import load_session  # noqa: E402
from doodles.motion.simulate import perform, rest_body  # noqa: E402
from doodles.motion.synth.behaviours import TUCK_CLEAR_LEG  # noqa: E402
from doodles.motion.synth.governor import stretch_cap  # noqa: E402
from doodles.motion.synth.recover import last_of_stroke  # noqa: E402
from doodles.motion.synth.registry import default_controllers  # noqa: E402
from doodles.pipeline import analyze  # noqa: E402
from doodles.places import BUNDLED_SESSIONS  # noqa: E402
from doodles.services.scene import scene_for  # noqa: E402
from doodles.world.goals import airborne_kinds  # noqa: E402
from doodles.world.scene import flat_scene  # noqa: E402

CHECKS = ("landing", "sink", "planted", "bones", "finite", "speed", "apex", "clearance",
          "over", "duration", "rest", "seams")
AIRBORNE = airborne_kinds()      # the controller files' tag: both feet land on the doodle's end
JUMPS = ("jump", "leap", "hop", "jump-stomp")
LEAD_FIRST = frozenset(spec.motion for spec in default_controllers().values()
                       if any(dict(st.behaviours).get("flight", {}).get("lands_on") == "lead"
                              for st in spec.states))
# a step after the landing (a skip: the hop comes down where its hat ends, then steps onto
# the spike's end): the stepping foot lands on the end
STEP_AFTER = frozenset(spec.motion for spec in default_controllers().values()
                       if any(dict(st.behaviours).get("flight") is not None
                              for st in spec.states)
                       and any("swing_arc" in dict(st.behaviours) for st in spec.states))
PLANTED_KINDS = ("walk", "tiptoe", "stomp")
FEET = ("heel_l", "toe_l", "heel_r", "toe_r")
LANDING_PX, SINK_PX, PLANTED_PX, BONE_RATIO, STEP_PX, APEX_PX = 3.0, 1.0, 1.0, 0.01, 40.0, 5.0
APEX_MARGIN_PX = 8.0         # the controllers' apex_margin_px: how far a low apex is raised
ON_GROUND_PX = 0.5
FROZEN_S, FROZEN_PX = 0.2, 0.05
SPLITS = ("tuning", "stress", "heldout", "sessions")
LEG_CM, SKATE_CM, SKATE_M_S = 90.0, 5.0, 0.5      # foot skate: leg = 90 cm, below 5 cm, > 0.5 m/s
CLEARANCE_PX, REST_S, REST_PX = 3.0, 1.0, 2.0
OVER_PX, TOP_BAND_PX, OVER_FIGURE_PX = 3.0, 8.0, 10.0   # the `over` check (its docstring)
# the `over` check's motions: the airborne ones a hat starts (hop, skip), not the spins (a
# cartwheel: review 5 F3)
OVER_KINDS = frozenset(spec.motion for spec in default_controllers().values()
                       if spec.motion in AIRBORNE and "flip" not in spec.tags
                       and any(t.pattern[:1] == ("hat",) for t in spec.triggers))
FEET_CLEAR_APEX = default_config().motion.jump_apex == "feet"


def _gliding() -> frozenset:
    """(motion, state) pairs that glide a foot on purpose (their slide_foot behaviour)."""
    return frozenset((spec.motion, st.name) for spec in default_controllers().values()
                     for st in spec.states if any(b == "slide_foot" for b, _ in st.behaviours))


GLIDING = _gliding()


@dataclass
class Result:
    """Per check: how many items it applied to, and the failures (one line each)."""

    tried: dict = field(default_factory=lambda: defaultdict(int))
    failures: dict = field(default_factory=lambda: defaultdict(list))
    animated_s: float = 0.0
    synth_s: float = 0.0
    errors: list = field(default_factory=list)
    stretches: list = field(default_factory=list)      # every motion's stretch (1.0: literal)
    stretch_of: list = field(default_factory=list)     # (kind direction, stretch, tag) per motion
    teleports: int = 0
    travels: int = 0
    skate_frames: int = 0          # frames with a skating foot (the foot-skate ratio's top)
    skate_of: int = 0              # ... of this many frames
    skate_worst: list = field(default_factory=list)
    skate_by: dict = field(default_factory=lambda: defaultdict(int))   # (motion, state): frames
    # "kind direction" -> the worst recovery after it: CoM past its rest (px, name), and
    # (after backwards moves) the stepping knee's lead in front of the hips (px, name)
    past_rest: dict = field(default_factory=dict)
    knee_lead: dict = field(default_factory=dict)
    over: list = field(default_factory=list)     # (px below the drawn top, name) per motion

    def add(self, check: str, ok: bool, text: str) -> None:
        self.tried[check] += 1
        if not ok:
            self.failures[check].append(text)

    def merge(self, other: Result) -> None:
        for c in CHECKS:
            self.tried[c] += other.tried[c]
            self.failures[c].extend(other.failures[c])
        self.animated_s += other.animated_s
        self.synth_s += other.synth_s
        self.errors.extend(other.errors)
        self.stretches.extend(other.stretches)
        self.stretch_of.extend(other.stretch_of)
        self.teleports += other.teleports
        self.travels += other.travels
        self.skate_frames += other.skate_frames
        self.skate_of += other.skate_of
        self.skate_worst.extend(other.skate_worst)
        self.over.extend(other.over)
        for k, v in other.skate_by.items():
            self.skate_by[k] += v
        for mine, theirs in ((self.past_rest, other.past_rest), (self.knee_lead, other.knee_lead)):
            for k, v in theirs.items():
                if k not in mine or v[0] > mine[k][0]:
                    mine[k] = v

    def rate(self, check: str) -> float:
        n = self.tried[check]
        return 1.0 if n == 0 else 1.0 - len(self.failures[check]) / n


def _arrays(frames) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    pts = np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames], dtype=float)
    com = np.array([f.com for f in frames], dtype=float)
    index = np.array([-1 if f.motion_index is None else f.motion_index for f in frames])
    return pts, com, index


def _ground(scene, x: np.ndarray) -> np.ndarray:
    return np.vectorize(scene.ground_at, otypes=[float])(x)


def _frame_checks(res: Result, tag: str, m, rows: np.ndarray, pts, scene, lengths, step_scale,
                  teleported: bool = False):
    """sink, bones, finite, speed and planted over one motion's frames (rows); the step
    into its first frame counts, unless the character was placed at a new stroke's start."""
    p = pts[rows]
    finite = bool(np.isfinite(p).all())
    res.add("finite", finite, f"{tag}: NaN or inf")
    if not finite:
        return
    feet = p[:, [JOINT_NAMES.index(n) for n in FEET]]
    below = feet[..., 1] - _ground(scene, feet[..., 0])
    res.add("sink", below.max() <= SINK_PX, f"{tag}: a foot {below.max():.2f} px below ground")
    bones = np.hypot(*(p[:, list(END)] - p[:, list(START)]).transpose(2, 0, 1))
    ok = lengths > 0
    err = np.abs(bones[:, ok] / lengths[ok] - 1.0).max()
    res.add("bones", err <= BONE_RATIO, f"{tag}: a bone {100 * err:.2f} % off its length")
    prev = pts[max(rows[0] - (0 if teleported else 1), 0):rows[-1] + 1]
    steps = np.hypot(*(prev[1:] - prev[:-1]).transpose(2, 0, 1)) * step_scale
    worst = steps.max() if steps.size else 0.0
    res.add("speed", worst <= STEP_PX, f"{tag}: a joint moved {worst:.1f} px in a frame")
    if m.kind in PLANTED_KINDS:
        on = below >= -ON_GROUND_PX
        both = on[1:] & on[:-1]
        moved = np.hypot(*(feet[1:] - feet[:-1]).transpose(2, 0, 1))
        drift = moved[both].max() if both.any() else 0.0
        res.add("planted", drift < PLANTED_PX, f"{tag}: a planted foot moved {drift:.2f} px")


def _apex_check(res: Result, tag: str, m, frames, rows, com) -> None:
    states = [frames[r].state or "" for r in rows]
    take = [r for r, s in zip(rows, states, strict=True) if s.startswith(("LAUNCH", "ANTICIPATE"))]
    land = [r for r, s in zip(rows, states, strict=True) if s.startswith("LANDING")]
    if not take or not land:
        res.add("apex", False, f"{tag}: no take-off or no landing state")
        return
    take_y, land_y = com[take[-1], 1], com[land[0], 1]
    peak = com[rows, 1].min()
    floor = min(take_y, land_y) - APEX_MARGIN_PX
    if m.apex[1] <= floor:
        ok, what = abs(peak - m.apex[1]) <= APEX_PX, f"apex {m.apex[1]:.0f}"
    else:                       # raised (thesis A.1): still a real rise above both ends
        ok, what = peak <= min(take_y, land_y) - 0.5 * APEX_MARGIN_PX, f"raised apex {floor:.0f}"
    res.add("apex", ok, f"{tag}: CoM peak {peak:.1f} vs {what}")


def _duration_check(res: Result, tag: str, m, shown: float, timing, fps: float) -> None:
    """Literal timing, or stretched exactly as much as the speed limit needed."""
    frame = 1.0 / fps + 1e-6
    if timing is None or timing.stretch == 1.0:
        res.add("duration", abs(shown - m.duration_s) <= frame,
                f"{tag}: plays {shown:.3f} s, drawn in {m.duration_s:.3f} s")
        return
    k, need = timing.stretch, timing.played.need
    why = (f"plays {shown:.3f} s, drawn in {m.duration_s:.3f} s x stretch {k:.3f}"
           if abs(shown - timing.drawn_s * k) > frame else
           f"stretched x{k:.3f} though its drawn moves were within the limit"
           if not timing.literal.need > 1.0 else
           f"stretched x{k:.3f} to {need:.3f} x the limit, not exactly to it"
           if abs(need - 1.0) > 1e-9 and not (k == stretch_cap(timing.drawn_s) and need > 1.0)
           else "")
    res.add("duration", not why, f"{tag}: {why}")


def check_frames(name: str, motions, frames, scene, character, fps: float,
                 timings=None, strokes=None) -> Result:
    """Every check on one simulated chain of motions (timings: simulate.perform's; strokes:
    the drawn points, where the `over` check finds each doodle's top)."""
    res = Result()
    pts, com, index = _arrays(frames)
    lengths = np.asarray(character.skeleton.lengths)
    step_scale = fps / 60.0
    if timings is not None:
        res.stretches = [t.stretch for t in timings]
        res.stretch_of = [(f"{m.kind} {m.direction}", t.stretch, f"{name} #{i}")
                          for i, (m, t) in enumerate(zip(motions, timings))]
        res.teleports = sum(t.teleported for t in timings)
        res.travels = sum(t.travelled for t in timings)
    for i, m in enumerate(motions):
        rows = np.flatnonzero(index == i)
        tag = f"{name} #{i} {m.kind}"
        timing = timings[i] if timings is not None else None
        if rows.size == 0:
            played = m.duration_s if timing is None else timing.t_end - timing.t_begin
            res.add("duration", played * fps < 1.0, f"{tag}: no frames for {played:.3f} s")
            continue
        _frame_checks(res, tag, m, rows, pts, scene, lengths, step_scale,
                      timing is not None and timing.teleported)
        _duration_check(res, tag, m, (rows[-1] + 1 - rows[0]) / fps, timing, fps)
        if m.kind in AIRBORNE:
            ankles = 0.5 * (pts[rows[-1], JOINT_NAMES.index("ankle_l"), 0]
                            + pts[rows[-1], JOINT_NAMES.index("ankle_r"), 0])
            if m.kind in LEAD_FIRST:         # the foot down first lands on the end
                ankles = pts[rows[-1], JOINT_NAMES.index(f"ankle_{_first_down(frames, rows)}"), 0]
            if m.kind in STEP_AFTER:         # the foot stepping after the landing on it
                ankles = min((pts[rows[-1], JOINT_NAMES.index(f"ankle_{s}"), 0] for s in "lr"),
                             key=lambda x: abs(x - m.end[0]))
            res.add("landing", abs(ankles - m.end[0]) <= LANDING_PX,
                    f"{tag}: ankles at x {ankles:.1f}, doodle ends at {m.end[0]:.1f}")
        if m.kind in OVER_KINDS:
            _over_check(res, tag, m, frames, rows, pts, strokes, character)
        if m.kind in JUMPS and FEET_CLEAR_APEX:
            # a hop's feet are tucked clear of its bar by a margin (behaviours.tuck)
            above = (TUCK_CLEAR_LEG * max(character.skeleton.leg_length(s) for s in "lr")
                     if m.kind in OVER_KINDS else 0.0)
            _clearance_check(res, tag, m, rows, pts, com, above)
        elif m.kind in JUMPS:
            _apex_check(res, tag, m, frames, rows, com)
    jumps = {i for i, t in enumerate(timings or ()) if t.teleported}
    _seam_checks(res, name, motions, pts, index, fps, jumps)
    _skate(res, name, frames, pts, index, scene, character, fps, jumps)
    _rest_checks(res, name, motions, frames, pts, index, scene, character, timings, step_scale)
    return res


def drawn_top(m, strokes=None) -> tuple[float, float, float] | None:
    """(x0, x1, y) of the motion's first doodle's drawn top, screen px: its points within
    TOP_BAND_PX of its highest (a hat's bar); from the motion's `top` without strokes."""
    if strokes is not None and m.gestures:
        g = m.gestures[0]
        points = np.asarray(strokes[g.stroke][g.start:g.end + 1], dtype=float)[:, :2]
        y = float(points[:, 1].min())
        xs = points[points[:, 1] <= y + TOP_BAND_PX, 0]
        return float(xs.min()), float(xs.max()), y
    if m.top is None:
        return None
    return m.top[0], m.top[1], m.apex[1]


def over_depth(m, frames, rows, pts, strokes=None, foot_px: float = 0.0) -> float | None:
    """How far (px) the body's lowest point is below the drawn top (drawn_top) at worst,
    over the frames in the air, among the joints whose x is within the top's middle half
    and not within foot_px of the take-off or landing site (the first doodle's ends: a
    skip's hop lands where its hat ends) (None: no top, or no such frame)."""
    top = drawn_top(m, strokes)
    if top is None:
        return None
    x0, x1, y = top
    lo, hi = x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0)
    sites = (m.parts[0][1], m.parts[0][2]) if m.parts else (m.start[0], m.end[0])
    worst = None
    for r in rows:
        if frames[r].planted:
            continue
        p = pts[r]
        inside = (p[:, 0] >= lo) & (p[:, 0] <= hi)
        for site in sites:
            inside &= np.abs(p[:, 0] - site) >= foot_px
        if inside.any():
            depth = float(p[inside, 1].max() - y)
            worst = depth if worst is None else max(worst, depth)
    return worst


def _over_check(res: Result, tag: str, m, frames, rows, pts, strokes, character) -> None:
    skel = character.skeleton
    foot = max(skel.length(f"heel_{s}") + skel.length(f"toe_{s}") for s in "lr")
    depth = over_depth(m, frames, rows, pts, strokes, foot)
    if depth is None:
        return
    res.over.append((depth, tag))
    res.add("over", depth <= OVER_PX,
            f"{tag}: {depth:.1f} px below the drawn top in its middle half")


def _first_down(frames, rows) -> str:
    """The foot a landing puts on the ground first ("l" or "r")."""
    for r in rows:
        if (frames[r].state or "").startswith("LANDING") and frames[r].planted:
            return frames[r].planted[0]
    return "l"


def _clearance_check(res: Result, tag: str, m, rows, pts, com, above_px: float = 0.0) -> None:
    """The body's lowest point when the CoM peaks: between frames, the peak's time from
    the two half-parabolae through the CoM of the top frame and two on either side
    (_peak_shift), the lowest point interpolated to it (a leg swinging at the top moves
    6 px a frame: the nearest frame alone can miss the drawn apex by that much when the
    plan meets it exactly). It may be up to above_px higher (a hop's feet tucked clear of
    its bar by a margin: behaviours.TUCK_CLEAR_LEG)."""
    k = int(np.argmin(com[rows, 1]))
    top = rows[k]
    lowest = pts[top, :, 1].max()
    if 0 < k < len(rows) - 1:
        shift = _peak_shift(com[rows[max(0, k - 2):k + 3], 1], min(k, 2))
        other = pts[rows[k + 1] if shift > 0 else rows[k - 1], :, 1].max()
        lowest += abs(shift) * (other - lowest)
    res.add("clearance", -above_px - CLEARANCE_PX <= lowest - m.apex[1] <= CLEARANCE_PX,
            f"{tag}: lowest point {lowest:.1f} at the top vs apex {m.apex[1]:.1f}")


def _peak_shift(y: np.ndarray, k: int, grid: int = 100) -> float:
    """When (in frames from frame k, the highest, within a frame) the CoM heights y
    (screen, down) of the frames around the top peak: thesis A.1's flight is two
    half-parabolae that meet level at the top, each with its own curvature (the rise and
    the fall take different times), fitted by least squares for each candidate time. A
    single parabola through three frames puts an uneven top up to half a frame late or
    early, and when the rise is much steeper than the fall (its apex early in the
    flight) the highest frame can be most of a frame after the peak: at a jump-stomp's
    top, its legs tucking up 4-6 px a frame, that read its feet 3.2 px high (tuning 068)
    where the plan has them at the apex."""
    t = np.arange(len(y), dtype=float) - k
    best, shift = math.inf, 0.0
    for s in np.linspace(-1.0, 1.0, 2 * grid + 1):
        d = t - s
        basis = np.stack([np.ones_like(d), np.where(d < 0, d * d, 0.0),
                          np.where(d >= 0, d * d, 0.0)], axis=1)
        coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
        err = float(((basis @ coef - y) ** 2).sum())
        if err < best - 1e-12:
            best, shift = err, float(s)
    return shift


def _state_of(frame) -> tuple[str, str]:
    """(motion, state without its side): a frame's place in its controller."""
    state = frame.state or ""
    base = state.rsplit("_", 1)[0] if state.endswith(("_LEFT", "_RIGHT")) else state
    return frame.motion or "rest", base


def _skate(res: Result, name: str, frames, pts, index, scene, character, fps: float,
           teleported=frozenset()) -> None:
    """The foot-skate ratio's counts over one chain (every frame, recoveries too)."""
    px_cm = character.skeleton.leg_length("l") / LEG_CM
    feet = pts[:, [JOINT_NAMES.index(n) for n in FEET]]
    height = _ground(scene, feet[..., 0]) - feet[..., 1]
    speed = np.abs(np.diff(feet[..., 0], axis=0)) * fps / (100.0 * px_cm)       # m/s
    low = (height[1:] < SKATE_CM * px_cm) & (height[:-1] < SKATE_CM * px_cm)
    skating = (low & (speed > SKATE_M_S)).any(axis=1)
    for k in np.flatnonzero(skating):
        starts = index[k + 1] != index[k]
        # a glide's last step ends in the next frame, which is in the next state
        if (_state_of(frames[k + 1]) in GLIDING or _state_of(frames[k]) in GLIDING
                or (starts and index[k + 1] in teleported)):
            skating[k] = False
    res.skate_of += len(skating)
    res.skate_frames += int(skating.sum())
    for k in np.flatnonzero(skating):
        res.skate_by[_state_of(frames[k + 1])] += 1
    for k in np.flatnonzero(skating)[:3]:
        f = frames[k + 1]
        res.skate_worst.append(f"{name} t={f.t:.2f} {f.motion or 'rest'} {f.state}: "
                               f"{speed[k].max():.2f} m/s")


def _rest_checks(res: Result, name: str, motions, frames, pts, index, scene, character,
                 timings, step_scale: float) -> None:
    """After each stroke's last move: back at the standing pose within REST_S."""
    if timings is None:
        return
    stand = next(iter(default_controllers().values())).keyframes["stand"]
    for i, m in enumerate(motions):
        if not last_of_stroke(motions, i):
            continue
        end = timings[i].t_end
        rows = []
        for k, f in enumerate(frames):
            if f.motion_index is None and end < f.t <= end + REST_S \
                    and (k == 0 or index[k - 1] == i or frames[k - 1].motion_index is None):
                if not f.at_rest and rows:
                    break                            # the recovery is over: what follows
                rows.append(k)
        tag = f"{name} #{i} {m.kind}"
        if not rows:
            res.add("rest", False, f"{tag}: no recovery after the stroke")
            continue
        last = pts[rows[-1]]
        x = 0.5 * (last[JOINT_NAMES.index("ankle_l"), 0] + last[JOINT_NAMES.index("ankle_r"), 0])
        body = rest_body(character, lambda u: -scene.ground_at(u), x, stand)
        want = body.pose.joints * np.array([1.0, -1.0])
        err = np.hypot(*(last - want).T).max()
        seg = pts[rows[0] - 1:rows[-1] + 1]
        step = np.hypot(*(seg[1:] - seg[:-1]).transpose(2, 0, 1)).max() * step_scale
        res.add("rest", err <= REST_PX and step <= STEP_PX,
                f"{tag}: {err:.1f} px from standing {REST_S:.0f} s on, steps up to {step:.1f} px")
        _recovery_figures(res, tag, m, frames, rows, pts)


def _recovery_figures(res: Result, tag: str, m, frames, rows, pts) -> None:
    """The recovery's CoM past where it comes to rest (along its way, over its own frames:
    a move drawn in 0.05 s can end between two frames with its CoM 11 px past its feet,
    stress 080, which the settle after it takes straight back), and after a move
    travelling leftwards the stepping knee's lead in front of the hips while its foot is
    off the ground, beyond a straight leg's (Result.past_rest, knee_lead)."""
    com = np.array([frames[r].com[0] for r in rows])
    travel = m.end[0] - m.start[0]
    way = np.sign(com[-1] - com[0]) if abs(com[-1] - com[0]) > 0.5 else np.sign(travel) or 1.0
    key = f"{m.kind} {'left' if travel < 0 else 'right'}"
    past = float((way * (com - com[-1])).max())
    if key not in res.past_rest or past > res.past_rest[key][0]:
        res.past_rest[key] = (past, tag)
    if travel >= 0:
        return

    def ahead(r: int, joint: str) -> float:
        return float(pts[r, JOINT_NAMES.index(joint), 0] - pts[r, JOINT_NAMES.index("pelvis"), 0])

    # (beyond where a straight leg to the foot puts it: tests/test_backward_knee.py)
    lead = [ahead(r, f"knee_{s}") - 0.5 * max(ahead(r, f"ankle_{s}"), 0.0)
            for r in rows for s in "lr" if s not in frames[r].planted]
    if lead and (key not in res.knee_lead or max(lead) > res.knee_lead[key][0]):
        res.knee_lead[key] = (float(max(lead)), tag)


def _seam_checks(res: Result, name: str, motions, pts, index, fps: float,
                 teleported=frozenset()) -> None:
    steps = np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1)).max(axis=1)   # step into k+1
    still = max(2, int(round(FROZEN_S * fps)))
    for i in range(1, len(motions)):
        firsts = np.flatnonzero(index == i)
        if firsts.size == 0 or firsts[0] == 0 or i in teleported:
            continue
        k = firsts[0] - 1                       # steps[k]: last frame of i-1 -> first of i
        around = np.concatenate([steps[max(k - 2, 0):k], steps[k + 1:k + 3]])
        limit = 3.0 * (around.max() if around.size else 0.0) + 3.0
        lo, hi = max(k - still, 0), min(k + still, len(steps))
        window = steps[lo:hi] < FROZEN_PX * fps / 60.0
        frozen = any(window[j:j + still].all() for j in range(0, max(len(window) - still + 1, 0)))
        if index[k] < 0:                # a new stroke after the recovery: at rest, by design
            frozen = False
        res.add("seams", steps[k] <= limit and not frozen,
                f"{name} #{i - 1}->{i} {motions[i - 1].kind}->{motions[i].kind}: "
                + ("frozen" if frozen else f"pop of {steps[k]:.1f} px (neighbours {limit:.1f})"))


def check_strokes(name: str, strokes, scene, character, fps: float = 60.0) -> Result:
    """Analyse, simulate (timed) and check one doodle."""
    motions = analyze(strokes, scene).motions
    t0 = time.perf_counter()
    frames, timings = perform(motions, character, scene, fps, recover=True)
    synth = time.perf_counter() - t0
    res = check_frames(name, motions, frames, scene, character, fps, timings, strokes)
    res.animated_s, res.synth_s = frames[-1].t, synth
    return res


_CHARACTERS: dict = {}


def check_session(path: Path, fps: float = 60.0) -> Result:
    session = load_session(path)
    if session.mode == "3d":
        # a 3D session's strokes are drawn in perspective over a 3D ground: read as a 2D
        # scene they put steps below the ground line. bench/landing3d.py checks 3D.
        return Result()
    if session.character not in _CHARACTERS:
        _CHARACTERS[session.character] = character_from_dict(
            load_character(session.character), f"characters/{session.character}.yaml")
    scene = scene_for(session.level, session.character)
    return check_strokes(Path(path).name, session.strokes, scene,
                         _CHARACTERS[session.character], fps)


def session_files(splits=SPLITS) -> list[Path]:
    out = []
    for split in splits:
        folder = BUNDLED_SESSIONS if split == "sessions" else ROOT / "tests" / "corpus" / split
        if split != "sessions":             # sessions/*.json are the app's autosaves
            out += sorted(p for p in folder.glob("*.json") if p.name != "labels.json")
        out += sorted(folder.glob("*.yaml"))
    return out


def touch_ms(count: int | None = None) -> list[list]:
    """Real finger-drawn M's (two spikes: jump-stomps or stiff steps), tests/data."""
    data = json.loads((ROOT / "tests" / "data" / "touch-gestures.json").read_text())
    ms = [s["points"] for s in data["samples"] if s["gesture"] == "letter_M"]
    return ms if count is None else ms[:count]


def run_all(files, fps: float, touch: int) -> Result:
    total = Result()
    for path in files:
        try:
            total.merge(check_session(path, fps))
        except Exception as exc:           # a crash is a failure to report, not to hide
            total.errors.append(f"{path.name}: {type(exc).__name__}: {exc}")
    character = character_from_dict(load_character("default"), "characters/default.yaml")
    for i, points in enumerate(touch_ms(touch)):
        try:
            total.merge(check_strokes(f"touch-M {i}", [points], flat_scene(), character, fps))
        except Exception as exc:
            total.errors.append(f"touch-M {i}: {type(exc).__name__}: {exc}")
    return total


def print_by_kind(stretch_of: list) -> None:
    """Per motion kind and direction: how many slowed, median and worst factor (and where)."""
    kinds: dict = defaultdict(list)
    for kind, k, tag in stretch_of:
        kinds[kind].append((k, tag))
    for kind, rows in sorted(kinds.items()):
        slowed = sorted(r for r in rows if r[0] != 1.0)
        line = f"  {kind:22s} {len(slowed):3d}/{len(rows):<3d} slowed"
        if slowed:
            line += (f", x{np.median([k for k, _ in slowed]):.3f} median, "
                     f"x{slowed[-1][0]:.3f} worst ({slowed[-1][1]})")
        print(line)


def print_report(res: Result, show: int, args_by_kind: bool = False) -> None:
    for c in CHECKS:
        print(f"{c:9s} {100 * res.rate(c):6.2f} %  ({res.tried[c] - len(res.failures[c])}"
              f"/{res.tried[c]})")
    print(f"crashes   {len(res.errors)}")
    for line in res.errors[:show]:
        print("  CRASH", line)
    for c in CHECKS:
        for line in res.failures[c][:show]:
            print(f"  {c}: {line}")
    stretched = sorted(k for k in res.stretches if k != 1.0)
    n = len(res.stretches)
    print(f"timing    {100 * (n - len(stretched)) / max(n, 1):6.2f} % of motions literal "
          f"({n - len(stretched)}/{n}); {len(stretched)} slowed to be within the speed limit"
          + (f", by x{np.median(stretched):.3f} median, x{stretched[-1]:.3f} at most"
             if stretched else ""))
    if args_by_kind and res.stretch_of:
        print_by_kind(res.stretch_of)
    if res.over:
        depths = sorted(d for d, _ in res.over)
        worst = max(res.over)
        print(f"over      below the drawn top in its middle half: "
              f"median {np.median(depths):.1f} px, "
              f"worst {worst[0]:.1f} px ({worst[1]}), {sum(d > OVER_FIGURE_PX for d in depths)}"
              f"/{len(depths)} more than {OVER_FIGURE_PX:.0f} px")
    ratio = res.skate_frames / max(res.skate_of, 1)
    print(f"skate     ratio {ratio:.4f} ({res.skate_frames}/{res.skate_of} frames with a foot "
          f"below {SKATE_CM:.0f} cm moving over {SKATE_M_S} m/s, gliding states not counted)")
    if res.skate_by:
        print("  skating frames by motion and state: " + ", ".join(
            f"{m} {st} {n}" for (m, st), n in sorted(res.skate_by.items(), key=lambda kv: -kv[1])))
    for line in res.skate_worst[:show]:
        print(f"  skate: {line}")
    if res.past_rest:
        worst = max(res.past_rest.values())
        print(f"recovery  CoM past its rest over the feet: {worst[0]:.1f} px at most ({worst[1]}); "
              + ", ".join(f"{k} {v[0]:.1f}" for k, v in sorted(res.past_rest.items())))
    if res.knee_lead:
        worst = max(res.knee_lead.values())
        print(f"recovery  after backward moves the stepping knee in front of the hips "
              f"(beyond a straight leg's): "
              f"{worst[0]:.1f} px at most ({worst[1]}); "
              + ", ".join(f"{k} {v[0]:.1f}" for k, v in sorted(res.knee_lead.items())))
    print(f"teleports {res.teleports} (placed at a far stroke's start in one frame), travels "
          f"{res.travels} (jumped there first; their frames count in speed and seams)")
    speed = res.animated_s / max(res.synth_s, 1e-9)
    print(f"{res.animated_s:.1f} s of animation synthesised in {res.synth_s:.1f} s: "
          f"{speed:.0f}x real time")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--fps", type=float, default=60.0)
    parser.add_argument("--split", nargs="*", default=list(SPLITS), choices=SPLITS)
    parser.add_argument("--show-failures", type=int, default=15)
    parser.add_argument("--touch", type=int, default=None, help="how many touch M's (all)")
    parser.add_argument("--by-kind", action="store_true",
                        help="the timing figures per motion kind and direction too")
    args = parser.parse_args()
    res = run_all(session_files(args.split), args.fps, args.touch)
    print_report(res, args.show_failures, args.by_kind)


if __name__ == "__main__":
    main()
