"""A session performed: its characters' motions and frames (what `main.py simulate` prints).

The service between a session file (doodles/io/session.py) and what shows or writes it
(render/, the command line): the session's level and characters are read, its strokes
analysed (2D: doodles/pipeline.py; 3D: doodles/world/plan3d.py) and performed by the one
timeline (doodles/motion/timeline.py) with the recovery to standing after each stroke, as
the app plays them.

Several characters (session version 2): each is performed alone with the strokes that
drive it (character_session), from its own start; perform_cast gives one Performance per
character, simulate_session one JSON entry per character (README, "simulate --json").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from doodles.character.model import Character, character_from_dict
from doodles.io.character import load_character
from doodles.io.session import Session, character_session
from doodles.motion.simulate import Frame, simulate_motions
from doodles.motion.types import Motion
from doodles.pipeline import analyze
from doodles.world.build import scene_for
from doodles.world.camera import Camera
from doodles.world.perform3d import Frame3D, Result3D, simulate_3d
from doodles.world.scene import Scene


@dataclass(frozen=True)
class Performance:
    """One character's part of a session, performed."""

    name: str                       # its character file's name
    character: Character
    scene: Scene
    motions: tuple[Motion, ...]
    frames: list[Frame] | list[Frame3D]     # 2D: screen px, y down; 3D: metres, y up
    camera: Camera | None = None            # 3D only
    result3d: Result3D | None = None        # 3D only: plans, placements, each move's end

    @property
    def mode(self) -> str:
        return "2d" if self.camera is None else "3d"


def character_of(name: str) -> Character:
    """characters/<name>.yaml as a Character (DataError naming the file)."""
    return character_from_dict(load_character(name), f"characters/{name}.yaml")


def perform_session(session: Session, fps: float = 60.0) -> Performance:
    """The session's first (or only) character performing every stroke that drives it."""
    if len(session.cast) > 1:
        session = character_session(session, 0)
    scene = scene_for(session.level, session.character)
    character = character_of(session.character)
    if getattr(session, "mode", "2d") == "3d":
        camera = Camera.from_json(session.camera, scene.width, scene.height)
        result = simulate_3d(session.strokes, character, scene, camera, fps)
        return Performance(session.character, character, scene, result.motions,
                           result.frames, camera, result)
    motions = analyze(session.strokes, scene).motions
    frames = simulate_motions(motions, character, scene, fps, recover=True)
    return Performance(session.character, character, scene, tuple(motions), frames)


def perform_cast(session: Session, fps: float = 60.0) -> list[Performance]:
    """Every character of the session, each performing the strokes that drive it."""
    return [perform_session(character_session(session, i), fps)
            for i in range(len(session.cast))]


def performance_json(performance: Performance, fps: float) -> dict[str, Any]:
    """One character's {"fps", "motions", "frames"} (3D: and mode, units, camera)."""
    frames = [f.to_json() for f in performance.frames]
    if performance.camera is None:
        return {"fps": fps, "motions": [m.to_json() for m in performance.motions],
                "frames": frames}
    result = performance.result3d
    assert result is not None                      # 3D
    return {"fps": fps, "mode": "3d", "units": "m, y up",
            "camera": performance.camera.to_json(),
            # start/end/apex: the unrolled doodle's px; ground_start/end: world metres
            "motions": [{**m.to_json(),
                         "ground_start": [round(float(v), 5) for v in p.start],
                         "ground_end": [round(float(v), 5) for v in p.end]}
                        for m, p in zip(result.motions, result.placements, strict=True)],
            "frames": frames}


def simulate_session(session: Session, fps: float = 60.0) -> dict[str, Any]:
    """What `main.py simulate --json` prints (README, "simulate --json").

    One character (version 1): {"fps", "motions", "frames"} (screen px, y down), a
    `mode: 3d` session's in world metres, y up, joints [x, y, z] (and mode, units, camera).
    Several (version 2): {"fps", "version": 2, "characters": [...]}, per character its
    name, the indices of the strokes that drive it and its own {"motions", "frames", ...}
    as one character's."""
    if len(session.cast) == 1:
        return performance_json(perform_session(session, fps), fps)
    out = []
    for i, performance in enumerate(perform_cast(session, fps)):
        strokes = [k for k in range(len(session.strokes)) if session.driver_of(k) == i]
        out.append({"character": performance.name, "strokes": strokes,
                    **performance_json(performance, fps)})
    return {"fps": fps, "version": 2, "characters": out}


def simulate_session_3d(session: Session, fps: float = 60.0) -> dict[str, Any]:
    """A `mode: 3d` session's JSON (simulate_session of it)."""
    return simulate_session(session, fps)
