"""`main.py export FILE --out NAME.gif|NAME.mp4|NAME.bvh`: one entry for every format.

The format is the file's suffix. GIF and MP4 are pictures of the scene, the doodle and the
character (pygame paints them, off screen); BVH is the motion itself for animation tools
(doodles/render/bvh.py, no pygame: it is imported only for the picture formats). Every
exporter reports progress(fraction) from 0 to 1 as it goes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from doodles.render.progress import Progress

FORMATS = (".gif", ".mp4", ".bvh")
DEFAULT_FPS = {".gif": 25, ".mp4": 30, ".bvh": 30}
DEFAULT_SIZE = (960, 540)


class ExportProblem(Exception):
    """Why an export cannot be done, in one line for the user."""


@dataclass(frozen=True)
class ExportResult:
    path: Path
    format: str
    frames: int
    fps: float


def export_format(out_path: str | Path) -> str:
    """'.gif', '.mp4' or '.bvh' from the name, or ExportProblem listing them."""
    suffix = Path(out_path).suffix.lower()
    if suffix not in FORMATS:
        raise ExportProblem(f"{out_path}: cannot tell the format; name it NAME"
                            + ", NAME".join(FORMATS))
    return suffix


def session_frames(session, fps: float):
    """The session performed: (frames, character, scene)."""
    from doodles.character.model import load
    from doodles.motion.simulate import simulate_motions
    from doodles.pipeline import analyze
    from doodles.world.build import scene_for
    scene = scene_for(session.level, session.character)
    character = load(session.character)
    motions = analyze(session.strokes, scene).motions
    return simulate_motions(motions, character, scene, fps), character, scene


def export_frames(frames: Sequence, character, scene, strokes: Sequence, out_path: str | Path,
                  fps: float, size: tuple[int, int] = DEFAULT_SIZE,
                  progress: Progress | None = None) -> int:
    """Write already simulated frames in the format the name asks for; the frame count."""
    kind = export_format(out_path)
    if kind == ".bvh":
        from doodles.render.bvh import mapping_for, write_bvh
        mapping = mapping_for(frames, character.skeleton, scene.ground_at)
        return write_bvh(frames, character.skeleton, out_path, fps, mapping, progress)
    if kind == ".gif":
        from doodles.render.gif import write_gif_frames
        return write_gif_frames(frames, character, scene, strokes, out_path, fps, size, progress)
    from doodles.render.mp4 import write_mp4_frames
    return write_mp4_frames(frames, character, scene, strokes, out_path, fps, size, progress)


def check_before_work(kind: str, fps: float) -> None:
    """Refuse early what would fail late: a GIF rate, a missing Pillow or MP4 encoder."""
    if kind == ".gif":
        from doodles.render.gif import GifRateProblem, check_gif_fps
        try:
            check_gif_fps(fps)
        except GifRateProblem as exc:
            raise ExportProblem(str(exc)) from None
        try:
            import PIL  # noqa: F401
        except ModuleNotFoundError:
            raise ExportProblem("GIF export needs Pillow: "
                                "python -m pip install -e '.[export]'") from None
    elif kind == ".mp4":
        from doodles.render.mp4 import Mp4Unavailable, imageio_ffmpeg
        try:
            imageio_ffmpeg()
        except Mp4Unavailable as exc:
            raise ExportProblem(str(exc)) from None


def export_session(session, out_path: str | Path, fps: float | None = None,
                   size: tuple[int, int] = DEFAULT_SIZE,
                   progress: Progress | None = None) -> ExportResult:
    """Simulate the session and write it; ExportProblem for a user-fixable problem."""
    kind = export_format(out_path)
    fps = DEFAULT_FPS[kind] if fps is None else fps
    check_before_work(kind, fps)
    frames, character, scene = session_frames(session, fps)
    count = export_frames(frames, character, scene, session.strokes, out_path, fps, size,
                          progress)
    return ExportResult(Path(out_path), kind[1:], count, fps)
