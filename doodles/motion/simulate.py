"""Motions in, frames out: the character performing a chain of motions (thesis 4.3.2).

The motions play back to back from t = 0 (no frozen gaps). Each lasts exactly as long as
its doodle took to draw, unless a body could not do it that fast: then it is slowed down
just enough (doodles/motion/synth/runner.py) and the ones after it start that much later,
so frames' t runs longer than the drawing while the Motions keep the drawing's times.
A motion that begins a new stroke far from where the character stands starts with the
character placed at the stroke's start, as in the app (starts_elsewhere).
Frames are sampled at a fixed rate; everything is deterministic, so the same input gives
bit-identical frames. Output is in screen pixels (y down); the synthesis works in world
coordinates (y up) and converts here, once.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from doodles.character.model import Character, character_from_dict
from doodles.character.skeleton import JOINT_NAMES, LINK
from doodles.config import default_config
from doodles.motion.synth.behaviours import clamp_reach
from doodles.motion.synth.governor import Moves
from doodles.motion.synth.ik import planted_ankle
from doodles.motion.synth.pose import Draft, solve
from doodles.motion.synth.recover import last_of_stroke, recovery
from doodles.motion.synth.registry import ControllerSpec, controller_for, default_controllers
from doodles.motion.synth.runner import Body, Foot, Run
from doodles.motion.types import Motion

if TYPE_CHECKING:    # the scene is passed in; world/ is a layer above (tests/test_layers.py)
    from doodles.world.scene import Scene

OUTPUT_JOINTS = JOINT_NAMES          # head neck pelvis elbows hands knees ankles heels toes + spine


@dataclass(frozen=True)
class Frame:
    """One sampled pose. Screen px (y down); t in seconds from the start of playback."""

    t: float
    motion: str | None
    state: str | None
    com: tuple[float, float]
    joints: dict[str, tuple[float, float]]
    planted: tuple[str, ...] = ()          # feet on the ground and held there ("l", "r")
    motion_index: int | None = None

    def to_json(self) -> dict:
        return {"t": round(self.t, 6), "motion": self.motion, "state": self.state,
                "com": [round(v, 3) for v in self.com],
                "joints": {k: [round(v[0], 3), round(v[1], 3)] for k, v in self.joints.items()}}


def rest_body(character: Character, ground, x: float, stand: np.ndarray) -> Body:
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


def _frame(t: float, pose, kind: str | None, state: str | None, planted, index) -> Frame:
    joints = {name: (float(p[0]), -float(p[1]))
              for name, p in zip(JOINT_NAMES, pose.joints, strict=True)}
    return Frame(t, kind, state, (float(pose.com[0]), -float(pose.com[1])), joints,
                 tuple(sorted(planted)), index)


@dataclass(frozen=True)
class Timing:
    """How one motion was played: when, for how long, and whether it had to be slowed."""

    t_begin: float             # playback time (s)
    t_end: float
    drawn_s: float             # how long its doodle took to draw
    stretch: float             # t_end - t_begin = drawn_s x stretch (runner.py)
    literal: Moves             # the governor's trial at the drawn time
    played: Moves              # ... and as played (NaN: not governed)
    teleported: bool           # a new stroke far away: the character was placed there first


def teleport_px(scene: Scene) -> float:
    """How far a new stroke may start from the character before it is placed there
    (config.yaml app.teleport_step_ratio x max_step_length, as the app does)."""
    return default_config().app.teleport_step_ratio * scene.max_step_length


def starts_elsewhere(body: Body, motion: Motion, previous: Motion | None, far_px: float) -> bool:
    """A motion that begins a new stroke farther than far_px from where the character
    stands starts with the character placed at the stroke's start (the app's rule)."""
    new_stroke = previous is None or motion.stroke != previous.stroke
    return new_stroke and abs(body.feet_x - motion.start[0]) > far_px


def perform(motions: Sequence[Motion], character: Character, scene: Scene, fps: float = 60.0,
            controllers: Mapping[str, ControllerSpec] | None = None,
            far_px: float | None = None, governed: bool = True,
            recover: bool = False) -> tuple[list[Frame], list[Timing]]:
    """Perform the motions back to back: frames every 1/fps s from 0 to the last run's end,
    and how each motion was timed (each run's own end: slowed motions end later).
    far_px: the teleport distance (teleport_px); governed=False: every motion at its drawn
    time, however fast (for comparisons). recover: after the last move of each stroke the
    character recovers to its standing pose, as in the app (doodles/motion/synth/recover.py;
    its frames have no motion, the state is the recovery's, and the next stroke starts
    after it); without it the motions' own frames, for looking at one motion alone."""
    if not fps > 0 or not math.isfinite(fps):
        raise ValueError("fps must be a positive number")
    controllers = controllers if controllers is not None else default_controllers()
    specs = [controller_for(m.kind, controllers) for m in motions]
    far_px = teleport_px(scene) if far_px is None else far_px

    def ground(x: float) -> float:
        return -scene.ground_at(x)

    stand = next(iter(controllers.values())).keyframes["stand"]
    x0 = motions[0].start[0] if motions else scene.start_x
    body = rest_body(character, ground, x0, stand)
    if not motions:
        return [_frame(0.0, body.pose, None, None, ("l", "r"), None)], []
    run = Run(motions[0], specs[0], character, ground, 0.0, body, governed)
    frames: list[Frame] = []
    timings: list[Timing] = []
    index, jump, resting = 0, False, False
    for k in itertools.count():
        t = k / fps
        while t > run.t_end:
            if not resting and len(timings) == index:
                timings.append(_timing(run, jump))
            body = run.finish()
            if recover and not resting and last_of_stroke(motions, index):
                resting = True
                rest, spec = recovery(motions[index], body, ground)
                run = Run(rest, spec, character, ground, run.t_end, body, governed)
                continue
            if index + 1 >= len(motions):
                break
            resting = False
            index += 1
            jump = starts_elsewhere(body, motions[index], motions[index - 1], far_px)
            if jump:
                body = rest_body(character, ground, motions[index].start[0], stand)
            run = Run(motions[index], specs[index], character, ground, run.t_end, body, governed)
        if k > run.t_end * fps + 1e-9:
            break
        pose, draft = run.pose_at(min(t, run.t_end))
        if resting:
            frames.append(_frame(t, pose, None, run.state_name(), draft.sites, None))
        else:
            frames.append(_frame(t, pose, motions[index].kind, run.state_name(), draft.sites,
                                 index))
    if len(timings) == index:                 # the last motion's, if not taken yet
        timings.append(_timing(run, jump))
    return frames, timings


def _timing(run: Run, teleported: bool) -> Timing:
    governor = run.governor
    return Timing(run.t_begin, run.t_end, run.drawn_s, run.stretch, governor.literal,
                  governor.played, teleported)


def simulate_motions(motions: Sequence[Motion], character: Character, scene: Scene,
                     fps: float = 60.0,
                     controllers: Mapping[str, ControllerSpec] | None = None,
                     recover: bool = False) -> list[Frame]:
    """Perform the motions back to back; frames every 1/fps s from 0 to the last end
    (recover: and after each stroke's last move the recovery to standing, perform's)."""
    return perform(motions, character, scene, fps, controllers, recover=recover)[0]


def simulate_session(session, fps: float = 60.0) -> dict:
    """What `main.py simulate` prints: {"fps", "motions", "frames"} (screen px, y down).

    A `mode: 3d` session is simulated in 3D instead (doodles/motion/sim3d.py: world
    metres, y up, joints as [x, y, z])."""
    if getattr(session, "mode", "2d") == "3d":
        from doodles.motion.sim3d import simulate_session_3d
        return simulate_session_3d(session, fps)
    from doodles.io.character import load_character
    from doodles.pipeline import analyze
    from doodles.world.build import scene_for
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character),
                                    f"characters/{session.character}.yaml")
    analysis = analyze(session.strokes, scene)
    frames = simulate_motions(analysis.motions, character, scene, fps, recover=True)
    return {"fps": fps, "motions": [m.to_json() for m in analysis.motions],
            "frames": [f.to_json() for f in frames]}
