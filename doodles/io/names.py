"""Plain names of levels and characters, and where their files live.

A session names its level and character by a plain name ("default"), never a path: a
shared session file must not be able to make the program read any other file.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from doodles.config import ROOT
from doodles.errors import DataError

LEVELS_DIR = ROOT / "levels"
CHARACTERS_DIR = ROOT / "characters"
PLAIN_NAME = re.compile(r"[A-Za-z0-9_-]{1,64}")
DATA_SUFFIX = ".yaml"


def check_plain_name(value: Any, what: str, path: str) -> str:
    """Return value if it is a plain name (letters, digits, '_' and '-', 1 to 64 long).

    what says which name it is ("level", "character"); path is the file being read.
    """
    if not isinstance(value, str):
        raise DataError(path, f"{what} must be a name (text), not {value!r}")
    if PLAIN_NAME.fullmatch(value):
        return value
    if "/" in value or "\\" in value or ".." in value or value.startswith("~") or ":" in value:
        raise DataError(path, f"{what} {value!r} must be a plain name, not a path")
    raise DataError(path, f"{what} {value!r} must be a plain name: 1 to 64 letters, digits, "
                          "'_' or '-'")


def known_names(directory: Path) -> list[str]:
    """The plain names of the data files in directory, sorted."""
    if not directory.is_dir():
        return []
    return sorted(p.stem for p in directory.glob(f"*{DATA_SUFFIX}")
                  if p.is_file() and PLAIN_NAME.fullmatch(p.stem))


def data_file(directory: Path, name: Any, what: str, path: str) -> Path:
    """The file in directory for a plain name; a DataError if the name is bad or unknown."""
    name = check_plain_name(name, what, path)
    candidate = directory / f"{name}{DATA_SUFFIX}"
    if not candidate.is_file():
        known = ", ".join(known_names(directory)) or "none"
        raise DataError(path, f"unknown {what} {name!r} (known: {known})")
    return candidate


def level_file(name: Any, path: str = "level", directory: Path = LEVELS_DIR) -> Path:
    return data_file(directory, name, "level", path)


def character_file(name: Any, path: str = "character",
                   directory: Path = CHARACTERS_DIR) -> Path:
    return data_file(directory, name, "character", path)
