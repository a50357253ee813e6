"""A stroke drawn in 3D as motions placed on the ground: a Plan3D (thesis 5.1-5.2.1).

plan_stroke maps a screen stroke into its vertical planes Q and unrolls it
(doodles/world/map3d.py), parses the SCREEN's gestures (all forward) into motions on the
unrolled doodle with the unchanged motion table (doodles/motion/parse.py), and places each
motion on the ground (doodles/world/place3d.py). doodles/world/perform3d.py performs plans.

Strokes (thesis 5.1.2, resolved as the 2D app does): a stroke that starts within
teleport_step_ratio x max_step_length of where the character stands continues from there
(its first motion goes from the character's feet to its first gesture's end); one that
starts farther away, or the first, starts afresh at the stroke's first ground point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from doodles.config import Config, default_config
from doodles.motion.doodle import stroke_arrays
from doodles.motion.parse import ParseState, parse_motions
from doodles.motion.types import Motion
from doodles.sketch.clock import session_strokes
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, UNROLL_GROUND_Y, UNROLL_START_X, Mapped, map_strokes
from doodles.world.place3d import Placement, place_motions
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Plan3D:
    """One stroke ready to perform: its mapping, motions and their placements."""

    mapped: Mapped
    motions: tuple[Motion, ...]
    placements: tuple[Placement, ...]
    teleport: bool                  # starts afresh at mapped.origin (else carries on)
    end_heading: float

    @property
    def end_point(self) -> np.ndarray:
        return self.placements[-1].end if self.placements else self.mapped.origin

    @property
    def end_x(self) -> float:
        return self.motions[-1].end[0] if self.motions else UNROLL_START_X


def unrolled_scene(scene: Scene) -> Scene:
    """Flat ground for the unrolled doodle, with the character's thresholds."""
    return Scene(scene.width, scene.height, ((-1e6, UNROLL_GROUND_Y), (1e6, UNROLL_GROUND_Y)),
                 UNROLL_START_X, scene.jump_threshold, scene.max_step_length)


def plan_stroke(points, scene: Scene, camera: Camera, config: Config | None = None,
                after=None, heading: float | None = None,
                state: ParseState | None = None, gestures=None, done: bool = True) -> Plan3D:
    """A screen stroke ([x, y, t] px) as motions on the ground (module doc).

    after: the ground point the character stands on when the stroke starts (None: the
    first stroke); heading: the way it faces then; state: the motion parser's state,
    carried from stroke to stroke (its registry; every stroke starts feet together); gestures:
    the stroke's, if already found on the screen (else it is analysed here); done: False
    for a stroke still being drawn (only the motions already certain, as the 2D parser
    gives them while drawing: the app performs them before pen-up)."""
    config = config or default_config()
    flat = unrolled_scene(scene)
    far = config.app.teleport_step_ratio * scene.max_step_length / PX_PER_M
    mapped = map_strokes([points], camera, config, None if gestures is None else [gestures])
    origin = mapped.origin
    teleport = after is None or math.hypot(origin[0] - after[0], origin[2] - after[2]) > far
    state = state or ParseState(flat, config.motion, clock=config.sketch)
    state.new_stroke()
    xs, ys, ts = stroke_arrays(mapped.strokes[0])
    motions, _ = parse_motions(mapped.gestures[0], xs, ys, ts, state, done=done)
    if heading is None:
        heading = _first_heading(mapped, camera)
    placements = place_motions(motions, mapped, heading, None if teleport else after)
    end = placements[-1].heading if placements else heading
    return Plan3D(mapped, tuple(motions), tuple(placements), teleport, end)


def _first_heading(mapped: Mapped, camera: Camera) -> float:
    for seg in mapped.segments:
        if seg.length > 1e-6:
            return math.atan2(seg.direction[2], seg.direction[0])
    right = camera.basis()[0]
    return math.atan2(right[2], right[0])


def plan_strokes(strokes, scene: Scene, camera: Camera, config: Config | None = None,
                 previous_heading: float | None = None) -> list[Plan3D]:
    """Plans of consecutive strokes, each from where the one before leaves the character."""
    config = config or default_config()
    state = ParseState(unrolled_scene(scene), config.motion, clock=config.sketch)
    plans: list[Plan3D] = []
    after, heading = None, previous_heading
    # one timeline, long rests bounded, as a loaded session's (a loaded one: no change)
    for points in session_strokes(strokes, config.sketch):
        if len(points) < 1:
            continue
        plan = plan_stroke(points, scene, camera, config, after, heading, state)
        plans.append(plan)
        after, heading = plan.end_point, plan.end_heading
    return plans
