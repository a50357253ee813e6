"""`main.py export FILE --out NAME.gif|NAME.mp4|NAME.bvh` and `render`: one entry for all.

The format is the file's suffix. GIF and MP4 are pictures of the scene, the doodle and the
character (pygame paints them, off screen; a `mode: 3d` session in 3D through its camera,
doodles/render/pictures.py); BVH is the motion itself for animation tools
(doodles/render/bvh.py, no pygame: the picture modules are imported only for pictures).

Everything that can be refused is refused before any work (issue 13): the suffix, the
rate, a missing optional extra, an unknown BVH skeleton or a native-skeleton BVH of a
3D session, and an output that cannot be written (doodles.io.atomic.check_writable: a
folder, a device, a read-only file, a missing or read-only folder). The progress callback
covers the whole job: 0 at once, the analysis and synthesis up to SYNTHESIS_SHARE, then
the frames as they are written, 1 at the end.

BVH (issue 18): `skeleton="mixamo"` (the default) writes the Mixamo / HumanIK named
skeleton of doodles/render/bvh_mixamo.py, of a 2D or a 3D session; `"native"` our own
16 links (doodles/render/bvh.py, 2D only).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from doodles.io.atomic import check_writable
from doodles.render.progress import Progress, scaled

FORMATS = (".gif", ".mp4", ".bvh")
DEFAULT_FPS = {".gif": 25, ".mp4": 30, ".bvh": 30}
DEFAULT_SIZE = (960, 540)
SKELETONS = ("mixamo", "native")      # BVH joint names: retarget-ready, or our links
SYNTHESIS_SHARE = 0.25     # of the bar: analysis and synthesis (about a quarter of the time)


class ExportProblem(Exception):
    """Why an export cannot be done, in one line for the user."""


@dataclass(frozen=True)
class ExportResult:
    path: Path
    format: str
    frames: int
    fps: float
    tpose_frame: bool = False     # a Mixamo BVH: one more frame, the T-pose, before them
    paths: tuple[Path, ...] = ()  # several characters: every file written (path is the first)


def export_format(out_path: str | Path, only: str | None = None) -> str:
    """'.gif', '.mp4' or '.bvh' from the name, or ExportProblem listing them (only: the
    one suffix a command writes, e.g. `render`'s GIF)."""
    suffix = Path(out_path).suffix.lower()
    if only is not None and suffix != only:
        raise ExportProblem(f"{out_path}: this command writes {only[1:].upper()} files only; "
                            f"name it NAME{only} (`export` writes "
                            + ", ".join(FORMATS) + ")")
    if suffix not in FORMATS:
        raise ExportProblem(f"{out_path}: cannot tell the format; name it NAME"
                            + ", NAME".join(FORMATS))
    return suffix


def session_frames(session, fps: float):
    """The 2D session performed: (frames, character, scene); a scene of several
    characters: its first, with the strokes that drive it."""
    part = cast_frames(session, fps)[0]
    return part.frames, part.character, part.scene


def cast_frames(session, fps: float) -> list:
    """Every character of a 2D session performed (one for a version 1 session), each
    alone with the strokes that drive it and from its own start: the simulate service's
    Performances (doodles/services/simulate.py perform_cast, what `simulate --json`
    gives), with their doodles for the picture."""
    from doodles.services.simulate import perform_cast
    return perform_cast(session, fps)


def stroke_gestures(parts: list, strokes: int) -> list[list]:
    """Per stroke of the session, its doodles (each character's, put back in place)."""
    out: list[list] = [[] for _ in range(strokes)]
    for part in parts:
        for gesture in part.gestures:
            if 0 <= gesture.stroke < len(part.strokes):
                out[part.strokes[gesture.stroke]].append(gesture)
    return out


def session_frames_3d(session, fps: float):
    """The 3D session performed: (Frame3Ds in world metres, character)."""
    from doodles.character.model import character_from_dict
    from doodles.io.character import load_character
    from doodles.services.scene import scene_for
    from doodles.world.camera import Camera
    from doodles.world.perform3d import simulate_3d
    scene = scene_for(session.level, session.character)
    character = character_from_dict(load_character(session.character),
                                    f"characters/{session.character}.yaml")
    camera = Camera.from_json(session.camera, scene.width, scene.height)
    return simulate_3d(session.strokes, character, scene, camera, fps).frames, character


def check_before_work(session, kind: str, fps: float, out_path: str | Path,
                      skeleton: str = "mixamo") -> None:
    """Refuse early what would fail late; ExportProblem, or WriteProblem for the output."""
    if kind == ".bvh" and skeleton not in SKELETONS:
        raise ExportProblem(f"--skeleton: {skeleton!r} is not one of " + ", ".join(SKELETONS))
    if kind == ".bvh" and skeleton == "native" and getattr(session, "mode", "2d") == "3d":
        raise ExportProblem(f"{out_path}: the native skeleton is 2D only; a 3D session's "
                            "BVH uses --skeleton mixamo (the default)")
    if kind == ".gif":
        from doodles.render.gif import GifRateProblem, check_gif_fps
        try:
            check_gif_fps(fps)
        except GifRateProblem as exc:
            raise ExportProblem(f"--fps: {exc}") from None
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
    check_writable(out_path)


def export_session(session, out_path: str | Path, fps: float | None = None,
                   size: tuple[int, int] = DEFAULT_SIZE, progress: Progress | None = None,
                   only: str | None = None, skeleton: str = "mixamo") -> ExportResult:
    """Perform the session and write it; ExportProblem (or WriteProblem, a DataError) for
    a problem the user can fix, always before the work when it can be known then.

    A session of several characters (session version 2) writes one BVH per character,
    NAME-1.bvh, NAME-2.bvh, ... (character_paths), and one GIF or MP4 with all of them
    (a 3D one: its first character doing every stroke, as the 3D stage plays it)."""
    kind = export_format(out_path, only)
    fps = DEFAULT_FPS[kind] if fps is None else fps
    cast = len(getattr(session, "cast", ("",)))
    # one BVH per character; one film with every character (3D: its first, as the app)
    paths = character_paths(out_path, cast if kind == ".bvh" else 1)
    for path in paths:
        check_before_work(session, kind, fps, path, skeleton)
    report = progress if progress is not None else _ignore
    report(0.0)
    if kind == ".bvh":
        from doodles.io.session import character_session
        counts = []
        for i, path in enumerate(paths):
            part = scaled(report, i / cast, (i + 1) / cast)
            alone = character_session(session, i) if cast > 1 else session
            counts.append(_write_bvh(alone, path, fps, skeleton, part,
                                     scaled(part, SYNTHESIS_SHARE, 1.0)))
        report(1.0)
        return ExportResult(paths[0], "bvh", max(counts), fps, skeleton == "mixamo", paths)
    from doodles.render.pictures import session_pictures
    writing = scaled(report, SYNTHESIS_SHARE, 1.0)
    pictures = session_pictures(session, fps, size)
    report(SYNTHESIS_SHARE)
    if kind == ".gif":
        from doodles.render.gif import write_gif
        count = write_gif(pictures, out_path, fps, writing)
    else:
        from doodles.render.mp4 import write_mp4
        count = write_mp4(pictures, out_path, fps, writing)
    report(1.0)
    return ExportResult(Path(out_path), kind[1:], count, fps)


def character_paths(out_path: str | Path, characters: int) -> tuple[Path, ...]:
    """NAME.bvh for one character; NAME-1.bvh .. NAME-N.bvh for several (issue 18)."""
    path = Path(out_path)
    if characters <= 1:
        return (path,)
    return tuple(path.with_name(f"{path.stem}-{i}{path.suffix}")
                 for i in range(1, characters + 1))


def _write_bvh(session, out_path, fps: float, skeleton: str, report: Progress,
               writing: Progress) -> int:
    from doodles.render.bvh import mapping_for, write_bvh
    from doodles.render.bvh_mixamo import pose_2d, pose_3d, write_mixamo_bvh
    if getattr(session, "mode", "2d") == "3d":
        from doodles.world.map3d import PX_PER_M
        from doodles.world.place3d import side_widths
        frames3d, character = session_frames_3d(session, fps)
        report(SYNTHESIS_SHARE)
        bones = character.skeleton
        widths = side_widths(bones.length("pelvis"), bones.length("chest"))
        return write_mixamo_bvh([pose_3d(f.joints, f.heading_deg) for f in frames3d], bones,
                                100.0 / PX_PER_M, (widths[0] * 100.0, widths[1] * 100.0),
                                out_path, fps, writing)
    frames, character, scene = session_frames(session, fps)
    report(SYNTHESIS_SHARE)
    mapping = mapping_for(frames, character.skeleton, scene.ground_at)
    if skeleton == "native":
        return write_bvh(frames, character.skeleton, out_path, fps, mapping, writing)
    return write_mixamo_bvh([pose_2d(f.joints, mapping) for f in frames], character.skeleton,
                            mapping.cm_per_px, (0.0, 0.0), out_path, fps, writing)


def _ignore(fraction: float) -> None:
    """No progress wanted."""
