"""Plain names of levels and characters, and where their files live.

A session names its level and character by a plain name ("default"), never a path: a
shared session file must not be able to make the program read any other file. A name is
looked up in the shipped folder first, then in the child's own (doodles/places.py); a
drawn character can never take a shipped one's name, so a name means one file.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from doodles.errors import DataError
from doodles.places import BUNDLED_CHARACTERS, BUNDLED_LEVELS, user_characters_dir, user_dir

LEVELS_DIR = BUNDLED_LEVELS             # the shipped ones; see level_dirs() for all
CHARACTERS_DIR = BUNDLED_CHARACTERS     # the shipped ones; see character_dirs() for all
Folders = Path | tuple[Path, ...] | None   # None: the shipped folder, then the user's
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


def level_dirs() -> tuple[Path, ...]:
    """Where levels are looked for: the shipped ones, then the child's own."""
    return (BUNDLED_LEVELS, user_dir() / "levels")


def character_dirs() -> tuple[Path, ...]:
    """Where characters are looked for: the shipped ones, then the drawn ones."""
    return (BUNDLED_CHARACTERS, user_characters_dir())


def _folders(directory: Folders, default: tuple[Path, ...]) -> tuple[Path, ...]:
    if directory is None:
        return default
    return (directory,) if isinstance(directory, Path) else tuple(directory)


def known_names(directory: Path | tuple[Path, ...]) -> list[str]:
    """The plain names of the data files in the folder (or folders), sorted, once each."""
    names: set[str] = set()
    for folder in _folders(directory, ()):
        if folder.is_dir():
            names.update(p.stem for p in folder.glob(f"*{DATA_SUFFIX}")
                         if p.is_file() and PLAIN_NAME.fullmatch(p.stem))
    return sorted(names)


def data_file(directory: Path | tuple[Path, ...], name: Any, what: str, path: str) -> Path:
    """The file for a plain name, from the first folder that has it; a DataError if the
    name is bad or unknown."""
    name = check_plain_name(name, what, path)
    folders = _folders(directory, ())
    for folder in folders:
        candidate = folder / f"{name}{DATA_SUFFIX}"
        if candidate.is_file():
            return candidate
    known = ", ".join(known_names(folders)) or "none"
    raise DataError(path, f"unknown {what} {name!r} (known: {known})")


def level_file(name: Any, path: str = "level", directory: Folders = None) -> Path:
    return data_file(_folders(directory, level_dirs()), name, "level", path)


def character_file(name: Any, path: str = "character", directory: Folders = None) -> Path:
    return data_file(_folders(directory, character_dirs()), name, "character", path)
