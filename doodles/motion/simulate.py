"""Motions in, frames out: the character performing a chain of motions (thesis 4.3.2).

`perform` is the one timeline (doodles/motion/timeline.py) run to its end: the motions
play back to back from t = 0 (no frozen gaps). Each lasts exactly as long as its doodle
took to draw, unless a body could not do it that fast: then it is slowed down just enough
(doodles/motion/synth/runner.py) and the ones after it start that much later, so frames'
t runs longer than the drawing while the Motions keep the drawing's times. A motion that
begins a new stroke far from where the character stands is reached by a jump to the
stroke's start first, as in the app (timeline.Flat.travel). Frames are sampled at a fixed rate;
everything is deterministic, so the same input gives bit-identical frames. Output is in
screen pixels (y down); the synthesis works in world coordinates (y up) and converts
here, once.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from doodles.character.model import Character
from doodles.character.skeleton import JOINT_NAMES
from doodles.config import default_config
from doodles.motion.synth.registry import ControllerSpec
from doodles.motion.timeline import Flat, Shown, Timeline, Timing, rest_body
from doodles.motion.types import Motion

if TYPE_CHECKING:    # the scene is passed in; world/ is a layer above (tests/test_layers.py)
    from doodles.world.scene import Scene

__all__ = ["OUTPUT_JOINTS", "Frame", "Timing", "frame_of", "perform", "rest_body",
           "simulate_motions", "teleport_px", "timeline_2d"]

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
    # no motion, and not the jump to a far stroke's start: standing, or recovering to it
    at_rest: bool = False

    def to_json(self) -> dict:
        return {"t": round(self.t, 6), "motion": self.motion, "state": self.state,
                "com": [round(v, 3) for v in self.com],
                "joints": {k: [round(v[0], 3), round(v[1], 3)] for k, v in self.joints.items()}}


def frame_of(shown: Shown) -> Frame:
    """The timeline's pose in screen px (y down)."""
    pose = shown.pose
    joints = {name: (float(p[0]), -float(p[1]))
              for name, p in zip(JOINT_NAMES, pose.joints, strict=True)}
    at_rest = shown.act is None or (shown.act.recovery and not shown.act.travel)
    return Frame(shown.t, shown.kind, shown.state, (float(pose.com[0]), -float(pose.com[1])),
                 joints, shown.planted, shown.index, at_rest)


def teleport_px(scene: Scene) -> float:
    """How far a new stroke may start from the character before it jumps there first
    (config.yaml app.teleport_step_ratio x max_step_length, as the app does)."""
    return default_config().app.teleport_step_ratio * scene.max_step_length


def timeline_2d(character: Character, scene: Scene, x: float | None = None,
                far_px: float | None = None, governed: bool = True, recover: bool = True,
                controllers: Mapping[str, ControllerSpec] | None = None) -> Timeline:
    """The timeline on the scene's ground, the character standing at x (default: where
    the level starts), fresh (its first move starts where it is drawn)."""
    def ground(at: float) -> float:
        return -scene.ground_at(at)

    far_px = teleport_px(scene) if far_px is None else far_px
    return Timeline(character, ground, Flat(far_px), scene.start_x if x is None else x,
                    fresh=True, governed=governed, recover=recover, controllers=controllers)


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
    x0 = motions[0].start[0] if motions else None
    timeline = timeline_2d(character, scene, x0, far_px, governed, recover, controllers)
    timeline.add(motions)
    frames = [frame_of(s) for s in timeline.run_to_end(fps)]
    return frames, timeline.timings


def simulate_motions(motions: Sequence[Motion], character: Character, scene: Scene,
                     fps: float = 60.0,
                     controllers: Mapping[str, ControllerSpec] | None = None,
                     recover: bool = False) -> list[Frame]:
    """Perform the motions back to back; frames every 1/fps s from 0 to the last end
    (recover: and after each stroke's last move the recovery to standing, perform's)."""
    return perform(motions, character, scene, fps, controllers, recover=recover)[0]
