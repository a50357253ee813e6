"""The optional parts of a level file: colours, props and the goal (levels/README.md),
read into the types of doodles/world/parts.py.

Each reader raises a DataError naming the file and the key ("props[2].width",
"goal.kind"), so one line says what to fix. Every number has a kind and a range
(PROP_LIMITS, GOAL_LIMITS; levels/README.md): a box 1e9 px tall would freeze the app.
"""

from __future__ import annotations

from typing import Any

from doodles.config import Limits, check_colour, check_number
from doodles.errors import DataError
from doodles.io.checks import mapping, short_repr, type_name
from doodles.world.parts import Colour, Goal, Prop

# what each prop kind may have; the first tuple is required, the second optional
PROP_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "tree": (("x",), ("size",)),
    "cloud": (("x", "y"), ("size",)),
    "flag": (("x",), ("size",)),
    "puddle": (("x", "width"), ()),
    "box": (("x", "width", "height"), ()),
}
# each key's kind and range; "width" and "height" are the level's own
PROP_LIMITS = {
    "x": Limits(0, "width", "px"),            # a prop's middle is in the scene
    "y": Limits(0, "height", "px"),           # a cloud's middle
    "size": Limits(0.1, 5),                   # 1 is the usual size (a tree ~180 px tall)
    "width": Limits(1, "width", "px"),        # puddle, box
    "height": Limits(1, 2000, "px"),          # box: a 2000 px crate is already absurd
}
GOAL_LIMITS = {
    "x": Limits(0, "width", "px"),
    "from_x": Limits(0, "width", "px"),
    "to_x": Limits(0, "width", "px"),
    "loops": Limits(1, 10, whole=True),       # spins a flip_onto asks for
}
MAX_PROPS = 200                               # the shipped levels have under ten
GOAL_KEYS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "reach": (("x",), ()),
    "jump_over": (("from_x", "to_x"), ()),
    "flip_onto": (("from_x", "to_x"), ("loops",)),
}


def colour(value: Any, key: str, path: str) -> Colour:
    """[r, g, b], each a whole number 0-255."""
    return check_colour(value, key, path)


def _fields(data: Any, where: str, table: dict, limits: dict[str, Limits],
            size: dict[str, int], path: str) -> tuple[str, dict[str, Any]]:
    """The kind and the numbers of a prop or goal mapping, checked against table."""
    data = mapping(data, where, path)
    kind = data.get("kind")
    if not isinstance(kind, str) or kind not in table:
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
    return kind, {k: check_number(v, limits[k], f"{where}.{k}", path, size)
                  for k, v in data.items() if k != "kind"}


def props(value: Any, size: dict[str, int], path: str) -> tuple[Prop, ...]:
    """The props list; size holds the level's width and height (the ranges follow them)."""
    if not isinstance(value, list):
        raise DataError(path, f"props must be a list, not {type_name(value)}")
    if len(value) > MAX_PROPS:
        raise DataError(path, f"props must be at most {MAX_PROPS}, not {len(value)}")
    out = []
    for i, item in enumerate(value):
        kind, numbers = _fields(item, f"props[{i}]", PROP_KEYS, PROP_LIMITS, size, path)
        out.append(Prop(kind, **numbers))
    _boxes_apart([p for p in out if p.kind == "box"], path)
    return tuple(out)


def _boxes_apart(boxes: list[Prop], path: str) -> None:
    spans = sorted(b.span for b in boxes)
    for (_, a1), (b0, _) in zip(spans, spans[1:]):
        if b0 < a1:
            raise DataError(path, f"props: two boxes overlap (at x={b0:g}); boxes must "
                                  "stand apart")


def goal(value: Any, size: dict[str, int], path: str) -> Goal | None:
    if value is None:
        return None
    kind, numbers = _fields(value, "goal", GOAL_KEYS, GOAL_LIMITS, size, path)
    if "from_x" in numbers and numbers["from_x"] >= numbers["to_x"]:
        raise DataError(path, "goal.from_x must be less than goal.to_x")
    return Goal(kind, **numbers)
