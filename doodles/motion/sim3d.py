"""The character moving in 3D (thesis 5.2; SPEC section 7; issue 6).

A stroke drawn on the screen becomes a Plan3D (doodles/world/plan3d.py: mapped into its
vertical planes Q, its screen gestures parsed into motions, each motion placed on the
ground from where it starts to its gesture end ray's ground point, so the feet land
there). A Timeline3D (doodles/world/perform3d.py) performs the plans one after another
with the unchanged 2D controllers and places every 2D pose in the world (metres, y up),
turning on the heel at each motion. A stroke that continues from where the character
stands keeps its body (feet apart or together); one that starts afresh starts it
standing at the stroke's first ground point. The heading always carries over.

Runs are built as the frames are read and each ends when its Run says (Run.t_end, which
may be later than the doodle's drawing time: the 2D speed governor, or a turn too sharp
for the time, TURN_MAX_SHARE), so nothing here assumes a motion lasts as drawn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from doodles.character.model import Character
from doodles.config import Config
from doodles.motion.types import Motion
from doodles.world.camera import Camera
from doodles.world.map3d import PX_PER_M, Mapped
from doodles.world.perform3d import Frame3D, Timeline3D, shift_body
from doodles.world.place3d import HIP_HALF_WIDTH_RATIO, Placement, left_of
from doodles.world.plan3d import Plan3D, plan_strokes
from doodles.world.scene import Scene

__all__ = ["Frame3D", "Result3D", "Timeline3D", "foot_site", "shift_body", "simulate_3d",
           "simulate_session_3d"]


@dataclass(frozen=True)
class Result3D:
    plans: tuple[Plan3D, ...]
    motions: tuple[Motion, ...]
    placements: tuple[Placement, ...]
    frames: list[Frame3D]
    ends: tuple[Frame3D, ...] = ()     # per motion: the character as it ends (feet down)

    @property
    def mapped(self) -> Mapped:
        return self.plans[0].mapped


def simulate_3d(strokes, character: Character, scene: Scene, camera: Camera,
                fps: float = 60.0, config: Config | None = None,
                previous_heading: float | None = None) -> Result3D:
    """Screen strokes -> 3D frames (metres, y up) seen through camera, every 1/fps s.

    previous_heading (radians): the heading the character already has; its first motion
    then turns from it on its heel (else it starts facing its first motion)."""
    plans = plan_strokes(strokes, scene, camera, config, previous_heading)
    if plans:
        point, heading = plans[0].mapped.origin, plans[0].placements[0].heading \
            if plans[0].placements else plans[0].end_heading
    else:
        right = camera.basis()[0]
        point, heading = np.zeros(3), math.atan2(right[2], right[0])
    fresh = previous_heading is None
    start_heading = heading if previous_heading is None else previous_heading
    timeline = Timeline3D(character, point, start_heading, fresh)
    for plan in plans:
        timeline.add(plan)
    frames = timeline.frames(fps)
    return Result3D(tuple(plans), tuple(m for p in plans for m in p.motions),
                    tuple(q for p in plans for q in p.placements), frames,
                    tuple(timeline.ends))


def simulate_session_3d(session, fps: float = 60.0) -> dict:
    """What `main.py simulate` prints for a `mode: 3d` session (world metres, y up)."""
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.world.build import scene_for
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character),
                                    f"characters/{session.character}.yaml")
    camera = Camera.from_json(session.camera, scene.width, scene.height)
    result = simulate_3d(session.strokes, character, scene, camera, fps)
    return {"fps": fps, "mode": "3d", "units": "m, y up", "camera": camera.to_json(),
            # start/end/apex: the unrolled doodle's px; ground_start/end: world metres
            "motions": [{**m.to_json(),
                         "ground_start": [round(float(v), 5) for v in p.start],
                         "ground_end": [round(float(v), 5) for v in p.end]}
                        for m, p in zip(result.motions, result.placements, strict=True)],
            "frames": [f.to_json() for f in result.frames]}


def foot_site(frame: Frame3D, side: str, character: Character) -> np.ndarray:
    """Where a foot stands on the ground, on the plane Q (its side offset taken off).

    The flat-ankle point, as the 2D synthesis places feet (doodles/motion/synth/ik.py):
    from the heel when the heel is the lower end, else from the toe. For checks and tests.
    """
    from doodles.motion.synth.ik import flat_offsets
    heel_dx, toe_dx, _ = flat_offsets(character.skeleton, side)
    heading = math.radians(frame.heading_deg)
    fwd = np.array([math.cos(heading), 0.0, math.sin(heading)])
    hip = HIP_HALF_WIDTH_RATIO * character.skeleton.length("pelvis") / PX_PER_M
    shift = (hip if side == "l" else -hip) * left_of(heading)
    heel = np.asarray(frame.joints[f"heel_{side}"]) - shift
    toe = np.asarray(frame.joints[f"toe_{side}"]) - shift
    site = heel - heel_dx / PX_PER_M * fwd if heel[1] <= toe[1] else toe - toe_dx / PX_PER_M * fwd
    return np.array([site[0], 0.0, site[2]])
