"""A controller file's `sample:`: the clean doodle the cheat sheet draws for the motion.

Data only, checked when the controllers load: the parts of the doodle (one gesture each,
drawn in order at a steady pen by doodles/app/samples.py) and the moves they make. Local
scene pixels, y down, the ground at y = 620. The shapes each gesture takes:

- arc: `from`, `to`, `height`, optional `apex` (0-1 along the span, 0.5) and `points`
- line: `from`, `to`, optional `points`
- hat, spike: `corners` ([[x, y], ...]), optional `points` per side
- up-loop, down-loop: `from`, `width`, `radius`, optional `points`

and every part may have a `pause` (seconds before the pen starts it). `moves:` lists
`[motion, first part, last part]` (parts count from 1; the last may be left out); without
it each part is one move of the file's own motion.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from doodles.errors import DataError

SHAPES: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {  # gesture: (needed, optional)
    "arc": (("from", "to", "height"), ("apex", "points")),
    "line": (("from", "to"), ("points",)),
    "hat": (("corners",), ("points",)),
    "spike": (("corners",), ("points",)),
    "up-loop": (("from", "width", "radius"), ("points",)),
    "down-loop": (("from", "width", "radius"), ("points",)),
}
LIMIT_PX = 2000.0          # a card shows a few hundred pixels; this keeps numbers sane
MAX_POINTS = 400


@dataclass(frozen=True)
class SamplePart:
    gesture: str
    shape: dict[str, Any]          # the SHAPES keys of its gesture, checked numbers
    pause_s: float = 0.0


@dataclass(frozen=True)
class SampleMove:
    motion: str
    first: int                     # 0-based parts, inclusive
    last: int


@dataclass(frozen=True)
class SampleSpec:
    parts: tuple[SamplePart, ...]
    moves: tuple[SampleMove, ...]


def _number(value: Any, where: str, path: str, lo: float = -LIMIT_PX,
            hi: float = LIMIT_PX) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value) or not lo <= value <= hi:
        raise DataError(path, f"{where} must be a number from {lo:g} to {hi:g}")
    return float(value)


def _part(raw: Any, where: str, path: str) -> SamplePart:
    if not isinstance(raw, Mapping) or raw.get("gesture") not in SHAPES:
        raise DataError(path, f"{where} needs a gesture: one of {', '.join(SHAPES)}")
    gesture = str(raw["gesture"])
    needed, optional = SHAPES[gesture]
    for key in needed:
        if key not in raw:
            raise DataError(path, f"missing key {where}.{key} (a {gesture} needs "
                                  f"{', '.join(needed)})")
    unknown = sorted(set(raw) - {"gesture", "pause", *needed, *optional})
    if unknown:
        raise DataError(path, f"unknown key {where}.{unknown[0]}")
    shape: dict[str, Any] = {}
    for key in (*needed, *optional):
        if key not in raw:
            continue
        value, at = raw[key], f"{where}.{key}"
        if key == "corners":
            if not isinstance(value, list) or len(value) < 2 or not all(
                    isinstance(c, list) and len(c) == 2 for c in value):
                raise DataError(path, f"{at} must be a list of [x, y] corners (two or more)")
            shape[key] = tuple((_number(x, at, path), _number(y, at, path)) for x, y in value)
        elif key == "points":
            shape[key] = int(_number(value, at, path, 2, MAX_POINTS))
        elif key == "apex":
            shape[key] = _number(value, at, path, 0.01, 0.99)
        else:
            shape[key] = _number(value, at, path)
    pause = _number(raw.get("pause", 0.0), f"{where}.pause", path, 0.0, 5.0)
    return SamplePart(gesture, shape, pause)


def _move(raw: Any, count: int, where: str, path: str) -> SampleMove:
    if (not isinstance(raw, list) or not 2 <= len(raw) <= 3 or not isinstance(raw[0], str)
            or any(isinstance(i, bool) or not isinstance(i, int) for i in raw[1:])):
        raise DataError(path, f"{where} must be [motion, first part, last part]")
    first, last = raw[1], raw[-1]
    if not 1 <= first <= last <= count:
        raise DataError(path, f"{where}: parts {first} to {last} of {count} "
                              f"(they count from 1)")
    return SampleMove(raw[0], first - 1, last - 1)


def parse_sample(raw: Any, motion: str, path: str) -> SampleSpec:
    """A `sample:` mapping with `parts` and optional `moves`, checked."""
    if not isinstance(raw, Mapping) or not isinstance(raw.get("parts"), list) \
            or not raw["parts"]:
        raise DataError(path, "sample needs 'parts': a list of gestures to draw")
    unknown = sorted(set(raw) - {"parts", "moves"})
    if unknown:
        raise DataError(path, f"unknown key sample.{unknown[0]}")
    parts = tuple(_part(p, f"sample.parts[{i}]", path) for i, p in enumerate(raw["parts"]))
    if "moves" in raw:
        if not isinstance(raw["moves"], list) or not raw["moves"]:
            raise DataError(path, "sample.moves must be a non-empty list")
        moves = tuple(_move(m, len(parts), f"sample.moves[{i}]", path)
                      for i, m in enumerate(raw["moves"]))
    else:
        moves = tuple(SampleMove(motion, i, i) for i in range(len(parts)))
    return SampleSpec(parts, moves)
