"""A character as the synthesis uses it: skeleton, rest pose and drawing (thesis 3.2).

Built from a character mapping (doodles.io.character reads one from characters/NAME.yaml
and builds it; doodles.character.sketch_links makes one from a drawing). Keys beyond
`name` and `links` are optional and documented in characters/README.md ("Keys of the motion
synthesis"): masses, rest_pose, drawing.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from doodles.character.skeleton import DEFAULT_MASSES, LINK_NAMES, Skeleton
from doodles.config import Limits, check_colour, check_number, check_text
from doodles.errors import DataError

# thesis 3.2: three torso links, head, arm, leg and foot (mirrored left and right)
REQUIRED_LINKS = ("pelvis", "belly", "chest", "head", "upper_arm", "lower_arm",
                  "thigh", "shin", "heel", "toe")
DEFAULT_DRAWING = {"colour": [40, 40, 60], "far_colour": [120, 120, 150],
                   "width_px": 5, "head_radius_ratio": 0.42}
MAX_DRAWN_RATIO = 100.0     # a drawn point this many link lengths from its bone is a broken file
# Each number's kind and range (characters/README.md).
CHARACTER_LIMITS = {
    "links": Limits(0.5, 500, "px"),          # a drawn figure stands 140-380 px (thesis 3.2)
    "links.extra": Limits(0, 500, "px"),      # the 3D character's offsets may be 0
    "masses": Limits(0, 1000, above_low=True),  # relative masses (thesis 4.3.2)
    "rest_pose": Limits(-360, 360, "degrees"),
    "drawing.width_px": Limits(1, 40, "px"),
    "drawing.head_radius_ratio": Limits(0.05, 2),   # of the head link
    "drawing.strokes": Limits(-MAX_DRAWN_RATIO, MAX_DRAWN_RATIO),  # link lengths
}
MAX_DRAWN_LINES = 100        # lines per link kind (a drawing has one or two)
MAX_DRAWN_POINTS = 20_000    # points in all the drawing's lines (a drawing has ~1,500)


@dataclass(frozen=True)
class Character:
    """name, skeleton, rest pose (keyframe angles by link name) and drawing options."""

    name: str
    skeleton: Skeleton
    rest_pose: dict[str, float] = field(default_factory=dict)
    drawing: dict[str, Any] = field(default_factory=lambda: dict(DEFAULT_DRAWING))


def _number_map(data: Any, where: str, path: str, allowed: set[str]) -> dict[str, float]:
    if not isinstance(data, Mapping):
        raise DataError(path, f"{where} must be a mapping")
    out = {}
    for key, value in data.items():
        if key not in allowed:
            raise DataError(path, f"unknown key {where}.{key} "
                                  f"(known: {', '.join(sorted(allowed))})")
        out[key] = check_number(value, CHARACTER_LIMITS[where], f"{where}.{key}", path)
    return out


def drawn_strokes(data: Any, path: str) -> dict[str, tuple[tuple[tuple[float, float], ...], ...]]:
    """drawing.strokes (issue 5, doodles/character/sketch_links.py): link kind -> polylines
    of [along, across] points in the link's frame, in units of the link's length."""
    if not isinstance(data, Mapping):
        raise DataError(path, "drawing.strokes must be a mapping of link kinds to lines")
    out, count = {}, 0
    for kind, lines in data.items():
        where = f"drawing.strokes.{kind}"
        if kind not in DEFAULT_MASSES:
            known = ", ".join(sorted(DEFAULT_MASSES))
            raise DataError(path, f"unknown key {where} (known: {known})")
        if not isinstance(lines, list) or not all(
                isinstance(line, list) and len(line) >= 2 for line in lines):
            raise DataError(path, f"{where} must be a list of lines of at least two points")
        count += sum(len(line) for line in lines)
        if len(lines) > MAX_DRAWN_LINES or count > MAX_DRAWN_POINTS:
            raise DataError(path, f"drawing.strokes must have at most {MAX_DRAWN_LINES} lines "
                                  f"a link and {MAX_DRAWN_POINTS} points in all")
        out[kind] = tuple(tuple(_point(p, f"{where}[{i}]", path) for p in line)
                          for i, line in enumerate(lines))
    return out


def _point(value: Any, where: str, path: str) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise DataError(path, f"{where} points must be [along, across] pairs")
    limits = CHARACTER_LIMITS["drawing.strokes"]
    along, across = (check_number(v, limits, f"{where} link lengths", path) for v in value)
    return along, across


def synthesis_keys(data: Mapping[str, Any], path: str) -> tuple[dict, dict, dict]:
    """masses, rest pose and drawing of a character mapping, each checked (README)."""
    masses = _number_map(data.get("masses", {}), "masses", path, set(DEFAULT_MASSES))
    rest = _number_map(data.get("rest_pose", {}), "rest_pose", path, set(LINK_NAMES))
    raw_drawing = data.get("drawing", {})
    if not isinstance(raw_drawing, Mapping):
        raise DataError(path, "drawing must be a mapping")
    unknown = sorted(set(raw_drawing) - set(DEFAULT_DRAWING) - {"strokes"}, key=str)
    if unknown:
        raise DataError(path, f"unknown key drawing.{unknown[0]}")
    drawing = {**DEFAULT_DRAWING, **raw_drawing}
    for key in ("colour", "far_colour"):
        drawing[key] = check_colour(drawing[key], f"drawing.{key}", path)
    for key in ("width_px", "head_radius_ratio"):
        drawing[key] = check_number(drawing[key], CHARACTER_LIMITS[f"drawing.{key}"],
                                    f"drawing.{key}", path)
    if "strokes" in drawing:
        drawing["strokes"] = drawn_strokes(drawing["strokes"], path)
    return masses, rest, drawing


def checked_character(data: Mapping[str, Any], path: str) -> dict:
    """A character mapping checked by the character's rules: 'links' as floats, every other
    key exactly as it was given. Its shape (a mapping with a name and a links mapping) is
    the reader's to check first (doodles.io.character.character_from_data)."""
    check_text(data["name"], "name", path)
    links = data["links"]
    for link in REQUIRED_LINKS:
        if link not in links:
            raise DataError(path, f"missing key 'links.{link}'")
    checked = {}
    for link, length in links.items():
        # the required links have a length; others are e.g. the 3D character's offsets
        limits = CHARACTER_LIMITS["links" if link in REQUIRED_LINKS else "links.extra"]
        checked[link] = check_number(length, limits, f"links.{link}", path)
    synthesis_keys(data, path)
    return {**data, "links": checked}


def character_from_dict(data: Mapping[str, Any], path: str = "<character>") -> Character:
    """Check the synthesis's keys and build the Character (links already validated)."""
    masses, rest, drawing = synthesis_keys(data, path)
    skeleton = Skeleton.from_links(data["links"], masses)
    return Character(str(data.get("name", "character")), skeleton, rest, drawing)
