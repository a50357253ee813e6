"""The optional parts of a level file: colours, props and the goal (levels/README.md).

Each reader raises a DataError naming the file and the key ("props[2].width",
"goal.kind"), so one line says what to fix.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from doodles.errors import DataError
from doodles.io.checks import finite_number, mapping, positive_number, short_repr, type_name

Colour = tuple[int, int, int]
SKY = (236, 244, 252)
GROUND_COLOUR = (120, 170, 90)

# what each prop kind may have; the first tuple is required, the second optional
PROP_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "tree": (("x",), ("size",)),
    "cloud": (("x", "y"), ("size",)),
    "flag": (("x",), ("size",)),
    "puddle": (("x", "width"), ()),
    "box": (("x", "width", "height"), ()),
}
GOAL_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "reach": (("x",), ()),
    "jump_over": (("from_x", "to_x"), ()),
    "flip_onto": (("from_x", "to_x"), ("loops",)),
}


@dataclass(frozen=True)
class Prop:
    """A thing drawn in the scene. x is its middle; a box is also solid ground."""

    kind: str
    x: float
    y: float = 0.0          # clouds only: the middle's height (screen px)
    size: float = 1.0       # tree, cloud, flag: 1 is the usual size
    width: float = 0.0      # puddle, box (px)
    height: float = 0.0     # box (px)

    @property
    def span(self) -> tuple[float, float]:
        return self.x - self.width / 2, self.x + self.width / 2


@dataclass(frozen=True)
class Goal:
    """What to do in the level: reach x, jump over from_x..to_x, flip onto from_x..to_x."""

    kind: str
    x: float = 0.0
    from_x: float = 0.0
    to_x: float = 0.0
    loops: int = 1


def colour(value: Any, key: str, path: str) -> Colour:
    """[r, g, b], each a whole number 0-255."""
    if not isinstance(value, list) or len(value) != 3:
        raise DataError(path, f"{key} must be a colour [red, green, blue], not "
                              f"{short_repr(value)}")
    for i, c in enumerate(value):
        if isinstance(c, bool) or not isinstance(c, int) or not 0 <= c <= 255:
            raise DataError(path, f"{key}[{i}] must be a whole number 0 to 255, not "
                                  f"{short_repr(c)}")
    return int(value[0]), int(value[1]), int(value[2])


def _fields(data: Any, where: str, table: dict, path: str) -> tuple[str, dict[str, float]]:
    """The kind and the numbers of a prop or goal mapping, checked against table."""
    data = mapping(data, where, path)
    kind = data.get("kind")
    if kind not in table:
        raise DataError(path, f"{where}.kind must be one of {', '.join(table)}, not "
                              f"{short_repr(kind)}")
    required, optional = table[kind]
    for key in data:
        if key != "kind" and key not in required + optional:
            known = ", ".join(("kind", *required, *optional))
            raise DataError(path, f"{where} ({kind}) has an unknown key '{key}' "
                                  f"(known: {known})")
    for key in required:
        if key not in data:
            raise DataError(path, f"{where} ({kind}) is missing key '{where}.{key}'")
    return kind, {k: finite_number(v, f"{where}.{k}", path)
                  for k, v in data.items() if k != "kind"}


def props(value: Any, width: int, path: str) -> tuple[Prop, ...]:
    if not isinstance(value, list):
        raise DataError(path, f"props must be a list, not {type_name(value)}")
    out = []
    for i, item in enumerate(value):
        where = f"props[{i}]"
        kind, numbers = _fields(item, where, PROP_KEYS, path)
        for key in ("size", "width", "height"):
            if key in numbers:
                positive_number(numbers[key], f"{where}.{key}", path)
        if not 0 <= numbers["x"] <= width:
            raise DataError(path, f"{where}.x must be between 0 and width ({width}), "
                                  f"not {numbers['x']:g}")
        out.append(Prop(kind, **numbers))
    _boxes_apart([p for p in out if p.kind == "box"], path)
    return tuple(out)


def _boxes_apart(boxes: list[Prop], path: str) -> None:
    spans = sorted(b.span for b in boxes)
    for (_, a1), (b0, _) in zip(spans, spans[1:]):
        if b0 < a1:
            raise DataError(path, f"props: two boxes overlap (at x={b0:g}); boxes must "
                                  "stand apart")


def goal(value: Any, width: int, path: str) -> Goal | None:
    if value is None:
        return None
    kind, numbers = _fields(value, "goal", GOAL_KEYS, path)
    for key in ("x", "from_x", "to_x"):
        if key in numbers and not 0 <= numbers[key] <= width:
            raise DataError(path, f"goal.{key} must be between 0 and width ({width}), "
                                  f"not {numbers[key]:g}")
    if "from_x" in numbers and numbers["from_x"] >= numbers["to_x"]:
        raise DataError(path, "goal.from_x must be less than goal.to_x")
    loops = numbers.pop("loops", 1.0)
    if loops != int(loops) or loops < 1:
        raise DataError(path, f"goal.loops must be a whole number of at least 1, not {loops:g}")
    return Goal(kind, loops=int(loops), **numbers)
