"""Session files: format motion-doodles-session, versions 1 and 2 (SPEC; issues 2, 18).

CONTRACT (shared by every module): the Session dataclass below.

A session is YAML or JSON (by its suffix when saving; either is read). Loading is safe
loading only and every problem is one DataError naming the file and what is wrong. Odd
strokes are not errors: an empty stroke, one point, a pen held still, timestamps that
repeat or go backwards, far off-screen points all load; times are put on one timeline from
0 with long rests shortened (doodles/sketch/clock.py, as the live pen's are). What no
drawing can be (a point beyond the drawing range, more than MAX_POINTS points, more than
MAX_DRAWING_S of drawing) is refused in one line.
Saving goes through doodles.io.atomic, the one writer: a failed save never harms an
existing session.

Version 2 (issue 18, several characters): `characters:` lists up to MAX_CHARACTERS
character names instead of the one `character:`, and `drives:` says, per stroke, which of
them it drives (0-based, one entry per stroke). A session with one character is saved as
version 1, exactly as before; a version 1 file opens as one character driven by every
stroke. Session.character is always the first character, so a reader that knows only one
character reads a version 2 file as its first character's; `character_session(session, i)`
is character i alone with its own strokes (a version 1 session).
Two children draw at once (issue 18), so in version 2 strokes may overlap in time: a
stroke that starts while an earlier one is still being drawn keeps its place beside it
(cast_timeline); version 1 puts every stroke after the one before, as always.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from doodles.config import default_config, read_data_text, read_yaml
from doodles.errors import DataError
from doodles.io.atomic import write_atomic
from doodles.io.checks import finite_number, mapping, require_keys, short_repr, type_name
from doodles.io.names import Folders, character_file, level_file
from doodles.sketch.clock import (
    DRAWING_RANGE_PX,
    in_seconds,
    session_clock,
    session_strokes,
    stroke_times,
)

Stroke = tuple[tuple[float, float, float], ...]   # (x, y, t): screen px, y down; seconds

FORMAT = "motion-doodles-session"
VERSION = 1                # one character (the version every one-character save writes)
VERSION_CAST = 2           # several characters: `characters:` and `drives:` (issue 18)
VERSIONS = (VERSION, VERSION_CAST)
MAX_CHARACTERS = 4
MODES = ("2d", "3d")
REQUIRED_KEYS = ("format", "version", "level", "character", "mode", "strokes")
REQUIRED_KEYS_CAST = ("format", "version", "level", "characters", "drives", "mode", "strokes")
# Guards on the size of the work (issue 13), far above a child's page (a doodle is a few
# seconds) yet small enough that the largest session they let through is analysed and
# synthesised in seconds, not minutes (figures: tests/test_absurd_numbers.py). The
# frames follow the drawing's time, so MAX_DRAWING_S bounds the strokes' own times
# summed, after the clock has shortened their rests (doodles/sketch/clock.py); MAX_POINTS
# is that much drawing from a 200 Hz pen, and stops a tiny YAML file full of aliases from
# expanding into millions of points.
MAX_DRAWING_S = 60.0
MAX_POINTS = 12_000
SafeDumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


@dataclass(frozen=True)
class Session:
    level: str = "default"
    character: str = "default"
    mode: str = "2d"
    strokes: tuple[Stroke, ...] = ()
    version: int = 1
    camera: dict | None = None     # 3D mode only (issue 6)
    # several characters (version 2, issue 18): all of them, `character` first, and per
    # stroke the index of the one it drives; () for one character driven by every stroke
    characters: tuple[str, ...] = ()
    drives: tuple[int, ...] = ()

    @property
    def cast(self) -> tuple[str, ...]:
        """Every character of the session, the first one `character`."""
        return self.characters or (self.character,)

    def driver_of(self, stroke: int) -> int:
        """The index (into cast) of the character stroke number `stroke` drives."""
        return self.drives[stroke] if self.drives else 0


def character_session(session: Session, index: int) -> Session:
    """Character `index` of the session alone, with the strokes that drive it (in order,
    times as they are): a one-character session, as version 1 holds."""
    strokes = tuple(s for i, s in enumerate(session.strokes) if session.driver_of(i) == index)
    return Session(level=session.level, character=session.cast[index], mode=session.mode,
                   strokes=strokes, camera=session.camera)


def load_session(path: Path | str, *, levels_dir: Folders = None,
                 characters_dir: Folders = None) -> Session:
    """Read and validate one session file; any problem is a DataError naming the file."""
    name = str(path)
    data = _read_json(name) if name.lower().endswith(".json") else _read_yaml(name)
    return session_from_data(data, name, levels_dir=levels_dir, characters_dir=characters_dir)


def session_from_data(data: Any, path: str, *, levels_dir: Folders = None,
                      characters_dir: Folders = None) -> Session:
    """Validate already-parsed session data (a mapping); path is only used in messages."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise DataError(path, f"is not a Motion Doodles session (needs format: {FORMAT})")
    require_keys(data, ("version",), path)
    version = data["version"]
    if isinstance(version, bool) or not isinstance(version, int):
        raise DataError(path, f"version must be a whole number, not {short_repr(version)}")
    if version not in VERSIONS:
        raise DataError(path, f"version {version} is not supported "
                              f"(this program reads versions {VERSION} and {VERSION_CAST})")
    require_keys(data, REQUIRED_KEYS_CAST if version == VERSION_CAST else REQUIRED_KEYS, path)
    if version == VERSION_CAST:
        cast = _characters(data["characters"], path, characters_dir)
    else:
        cast = (character_file(data["character"], path, characters_dir).stem,)
    level = level_file(data["level"], path, levels_dir).stem
    mode = data["mode"]
    if mode not in MODES:
        raise DataError(path, f"mode must be one of {', '.join(MODES)}, not {short_repr(mode)}")
    camera = data.get("camera")
    if camera is not None:
        camera = dict(mapping(camera, "camera", path))
        _check_camera(camera, path)
    strokes = _strokes(data["strokes"], path, overlap=version == VERSION_CAST)
    drives = _drives(data["drives"], len(strokes), len(cast), path) \
        if version == VERSION_CAST else ()
    return Session(level=level, character=cast[0], mode=mode, strokes=strokes,
                   version=version, camera=camera,
                   characters=cast if version == VERSION_CAST else (), drives=drives)


def _characters(value: Any, path: str, characters_dir: Folders) -> tuple[str, ...]:
    if not isinstance(value, list) or not value:
        raise DataError(path, "characters must be a list of 1 to "
                              f"{MAX_CHARACTERS} character names, not {short_repr(value)}")
    if len(value) > MAX_CHARACTERS:
        raise DataError(path, f"has {len(value)} characters; a scene holds at most "
                              f"{MAX_CHARACTERS}")
    return tuple(character_file(name, path, characters_dir).stem for name in value)


def _drives(value: Any, strokes: int, characters: int, path: str) -> tuple[int, ...]:
    if not isinstance(value, list) or len(value) != strokes:
        raise DataError(path, f"drives must list one character number per stroke "
                              f"({strokes}), not {short_repr(value)}")
    for i, number in enumerate(value):
        if isinstance(number, bool) or not isinstance(number, int) \
                or not 0 <= number < characters:
            raise DataError(path, f"drives[{i}] must be a character number from 0 to "
                                  f"{characters - 1}, not {short_repr(number)}")
    return tuple(value)


def _strokes(value: Any, path: str, overlap: bool = False) -> tuple[Stroke, ...]:
    if not isinstance(value, list):
        raise DataError(path, f"strokes must be a list of strokes, not {type_name(value)}")
    if len(value) > MAX_POINTS:    # empty strokes cost work too; the app's have a point each
        raise DataError(path, f"has more than {MAX_POINTS} strokes")
    for i, stroke in enumerate(value):
        if not isinstance(stroke, list):
            raise DataError(path, f"strokes[{i}] must be a list of [x, y, t] points, "
                                  f"not {type_name(stroke)}")
    if sum(len(stroke) for stroke in value) > MAX_POINTS:
        raise DataError(path, f"has more than {MAX_POINTS} points")
    raw = [_stroke(stroke, f"strokes[{i}]", path) for i, stroke in enumerate(value)]
    # one timeline from 0, rests bounded: the same clock as the live pen's (clock.py)
    params = default_config().sketch
    strokes = cast_timeline(raw, params) if overlap else session_strokes(raw, params)
    drawing_s = sum(stroke[-1][2] - stroke[0][2] for stroke in strokes if stroke)
    if drawing_s > MAX_DRAWING_S:
        raise DataError(path, f"has {drawing_s:.0f} s of drawing even with its rests "
                              f"shortened; a session holds at most {MAX_DRAWING_S:.0f} s")
    return strokes


def cast_timeline(strokes, params) -> tuple[Stroke, ...]:
    """Strokes of several characters on one timeline from 0 (version 2): as session_strokes
    (each stroke's rests shortened, the wait before a stroke that starts after every
    earlier one has ended at most rest_max_s), except that a stroke begun while another was
    still being drawn (two children at once) keeps its start beside the stroke before it
    (no earlier than that one's start, no later than the latest end so far). Strokes that
    never overlap get exactly session_strokes' times; applying it again changes nothing."""
    out: list[Stroke] = []
    busy_end = 0.0                    # the latest end so far, on the new timeline
    raw_busy_end: float | None = None  # ...and in the file's times
    previous: tuple[float, float] | None = None   # the stroke before: (raw start, start)
    scale, origin = session_clock(strokes, params)
    for stroke in strokes:
        raw = in_seconds([p[2] for p in stroke], scale, origin)
        first = next((t for t in raw if math.isfinite(t)), None)
        if not stroke or first is None:
            out.append(tuple(stroke) if not stroke else
                       tuple((float(p[0]), float(p[1]), busy_end) for p in stroke))
            continue
        if raw_busy_end is None:
            start = 0.0
        elif first >= raw_busy_end:
            start = busy_end + min(first - raw_busy_end, params.rest_max_s)
        else:                         # begun while another stroke was being drawn
            assert previous is not None
            start = min(max(previous[1] + (first - previous[0]), previous[1]), busy_end)
        times = stroke_times(raw, params)
        out.append(tuple((float(p[0]), float(p[1]), start + t)
                         for p, t in zip(stroke, times, strict=True)))
        previous = (first, start)
        busy_end = max(busy_end, start + times[-1])
        last = max(t for t in raw if math.isfinite(t))
        raw_busy_end = last if raw_busy_end is None else max(raw_busy_end, last)
    return tuple(out)


def _stroke(points: list, where: str, path: str) -> Stroke:
    out: list[tuple[float, float, float]] = []
    for j, point in enumerate(points):
        if not isinstance(point, list) or len(point) != 3:
            raise DataError(path, f"{where}[{j}] must be a point [x, y, t], "
                                  f"not {short_repr(point)}")
        x, y, t = (finite_number(v, f"{where}[{j}][{k}]", path) for k, v in enumerate(point))
        xyt = (x, y, t)
        for k in (0, 1):    # a drawing, not a number's limits: nothing downstream overflows
            if abs(xyt[k]) > DRAWING_RANGE_PX:
                raise DataError(path, f"{where}[{j}][{k}] is {xyt[k]:g} px, outside the "
                                      f"drawing range ±{DRAWING_RANGE_PX:.0f} px")
        out.append(xyt)
    return tuple(out)


def _read_yaml(path: str) -> Any:
    try:
        return read_yaml(path)
    except DataError as exc:         # name the file as the caller gave it
        raise DataError(path, exc.problem) from None
    except RecursionError:
        raise DataError(path, "is nested too deeply") from None


def _refuse_constant(name: str) -> float:
    raise ValueError(f"{name} is not a finite number")


def _read_json(path: str) -> Any:
    text = read_data_text(path)      # a regular file of a bounded size, UTF-8 (config.py)
    try:
        return json.loads(text, parse_constant=_refuse_constant)
    except json.JSONDecodeError as exc:
        raise DataError(path, f"is not valid JSON at line {exc.lineno}") from None
    except ValueError as exc:        # NaN / Infinity
        raise DataError(path, f"is not valid: {exc} (JSON has no NaN or Infinity)") from None
    except RecursionError:
        raise DataError(path, "is nested too deeply") from None


def session_to_data(session: Session, path: str = "session") -> dict:
    """The mapping a session file holds; checks the session so it will load again."""
    several = len(session.cast) > 1
    who: dict[str, Any] = {"characters": list(session.cast)} if several \
        else {"character": session.character}
    data = {"format": FORMAT, "version": VERSION_CAST if several else VERSION,
            "level": session.level, **who, "mode": session.mode,
            "strokes": [[[_plain_number(v) for v in point] for point in stroke]
                        for stroke in session.strokes]}
    if several:
        data["drives"] = [session.driver_of(i) for i in range(len(session.strokes))]
    if session.camera is not None:
        data["camera"] = dict(session.camera)
    as_lists = json.loads(json.dumps(data))   # tuples → lists, as a loaded file would have
    session_from_data(as_lists, path)         # refuse to write what could not be read back
    return data


def _plain_number(value: float) -> int | float:
    """Whole numbers are written as 620, not 620.0; they load back as the same float."""
    number = float(value)
    if number.is_integer() and abs(number) < 2**53:
        return int(number)
    return number


def save_session(session: Session, path: Path | str) -> None:
    """Write a session atomically: JSON for a .json path, YAML otherwise.

    The file appears complete or not at all; an old file at path is untouched if anything
    fails. Problems are DataErrors naming path.
    """
    name = str(path)
    data = session_to_data(session, name)
    if name.lower().endswith(".json"):
        text = json.dumps(data, allow_nan=False, separators=(",", ":")) + "\n"
    else:
        text = ("# Motion Doodles session: see README.md\n"
                + yaml.dump(data, Dumper=SafeDumper, sort_keys=False,
                            default_flow_style=None, width=100))
    write_atomic(Path(name), text)


def _check_camera(camera: dict, path: str) -> None:
    """A 3D session's camera must make a view: a bad one is a DataError, not a crash later."""
    from doodles.world.camera import Camera

    try:
        Camera.from_json(camera)
    except (TypeError, ValueError) as exc:
        problem = str(exc) or type(exc).__name__
        if not problem.startswith("camera"):
            problem = f"camera: {problem}"
        raise DataError(path, problem) from None
