"""Small checks shared by the session, level and character readers.

Each raises a DataError naming the file and where in it the value is ("strokes[0][3][1]",
"ground[2]"), so one line tells a child's parent or a developer what to fix.
"""

from __future__ import annotations

import math
from typing import Any

from doodles.errors import DataError


def is_number(value: Any) -> bool:
    """int or float, but not bool (YAML's `yes` is not a coordinate)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def finite_number(value: Any, where: str, path: str) -> float:
    """value as a float; a DataError unless it is a finite int or float."""
    if not is_number(value):
        raise DataError(path, f"{where} must be a number, not {short_repr(value)}")
    try:
        number = float(value)
    except OverflowError:        # a JSON integer with hundreds of digits
        raise DataError(path, f"{where} must be a finite number (it is too large)") from None
    if not math.isfinite(number):
        raise DataError(path, f"{where} must be a finite number, not {value!r}")
    return number


def positive_number(value: Any, where: str, path: str) -> float:
    number = finite_number(value, where, path)
    if number <= 0:
        raise DataError(path, f"{where} must be greater than 0, not {value!r}")
    return number


def positive_int(value: Any, where: str, path: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise DataError(path, f"{where} must be a whole number, not {short_repr(value)}")
    if value <= 0:
        raise DataError(path, f"{where} must be greater than 0, not {value!r}")
    return value


def mapping(value: Any, where: str, path: str) -> dict:
    if not isinstance(value, dict):
        raise DataError(path, f"{where} must be a mapping of keys to values, "
                              f"not {type_name(value)}")
    return value


def require_keys(data: dict, keys: tuple[str, ...], path: str) -> None:
    for key in keys:
        if key not in data:
            raise DataError(path, f"missing key '{key}'")


def type_name(value: Any) -> str:
    names = {list: "a list", dict: "a mapping", str: "text", bool: "true/false",
             type(None): "empty", int: "a number", float: "a number"}
    return names.get(type(value), type(value).__name__)


def short_repr(value: Any, limit: int = 40) -> str:
    """repr cut short, so a 50,000-point list in the wrong place stays one short line."""
    if isinstance(value, (list, dict)):
        return type_name(value)
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
