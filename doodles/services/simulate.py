"""A session performed: its characters' motions and frames (what `main.py simulate` prints).

The service between a session file (doodles/io/session.py) and what shows or writes it
(render/, the command line): the session's level and characters are read, its strokes
analysed (2D: doodles/pipeline.py; 3D: doodles/world/plan3d.py) and performed by the one
timeline (doodles/motion/timeline.py) with the recovery to standing after each stroke, as
the app plays them.

Several characters (session version 2): each is performed alone with the strokes that
drive it (character_session), from its own start (the level's cast_starts, where the app
stands them); perform_cast gives one Performance per character (what a renderer of the
scene draws), simulate_session one JSON entry per character (README, "simulate --json").
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from doodles.character.model import Character, character_from_dict
from doodles.io.character import load_character
from doodles.io.level import load_level
from doodles.io.session import Session, character_session
from doodles.motion.simulate import Frame, simulate_motions
from doodles.motion.types import Motion
from doodles.pipeline import analyze
from doodles.services.scene import scene_for
from doodles.sketch.types import Gesture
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
    strokes: tuple[int, ...] = ()           # the session's indices of the strokes it plays
    gestures: tuple[Gesture, ...] = ()      # 2D: its doodles (Gesture.stroke: its own
                                            # stroke numbers, strokes[g.stroke] the session's)
    camera: Camera | None = None            # 3D only
    result3d: Result3D | None = None        # 3D only: plans, placements, each move's end

    @property
    def mode(self) -> str:
        return "2d" if self.camera is None else "3d"


def character_of(name: str) -> Character:
    """characters/<name>.yaml as a Character (DataError naming the file)."""
    return character_from_dict(load_character(name), f"characters/{name}.yaml")


def perform_session(session: Session, fps: float = 60.0,
                    start_x: float | None = None) -> Performance:
    """The session's first (or only) character performing every stroke that drives it
    (start_x: where it stands at first, in 2D; default: the level's start)."""
    strokes = tuple(k for k in range(len(session.strokes)) if session.driver_of(k) == 0)
    if len(session.cast) > 1:
        session = character_session(session, 0)
    scene = scene_for(session.level, session.character)
    character = character_of(session.character)
    if getattr(session, "mode", "2d") == "3d":
        camera = Camera.from_json(session.camera, scene.width, scene.height)
        result = simulate_3d(session.strokes, character, scene, camera, fps)
        return Performance(session.character, character, scene, result.motions,
                           result.frames, strokes, camera=camera, result3d=result)
    if start_x is not None and start_x != scene.start_x:
        scene = replace(scene, start_x=start_x)
    analysis = analyze(session.strokes, scene)
    frames = simulate_motions(analysis.motions, character, scene, fps, recover=True)
    return Performance(session.character, character, scene, tuple(analysis.motions), frames,
                       strokes, tuple(analysis.gestures))


def perform_cast(session: Session, fps: float = 60.0) -> list[Performance]:
    """Every character of the session (one for a version 1 session), each alone with the
    strokes that drive it and from its own start (module doc)."""
    cast = session.cast
    if len(cast) == 1:
        return [perform_session(session, fps)]
    starts = load_level(session.level).cast_starts(len(cast))
    out = []
    for i, start in enumerate(starts):
        part = perform_session(character_session(session, i), fps, start)
        mine = tuple(k for k in range(len(session.strokes)) if session.driver_of(k) == i)
        out.append(replace(part, strokes=mine))
    return out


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
    out = [{"character": part.name, "strokes": list(part.strokes),
            **performance_json(part, fps)} for part in perform_cast(session, fps)]
    return {"fps": fps, "version": 2, "characters": out}

