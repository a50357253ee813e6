"""Characters: characters/NAME.yaml read into a dict (keys in characters/README.md).

The file's shape is checked here; every key's kind and range by the character's own rules
(doodles.character.model.checked_character: the name, the link lengths and the synthesis's
keys: masses, rest pose, drawing; issue 3). They are returned as read, for
doodles.character to build from; other top-level keys are passed through untouched.
read_character and default_character give the built Character.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from doodles.character.model import Character, character_from_dict, checked_character
from doodles.config import read_yaml
from doodles.errors import DataError
from doodles.io.checks import mapping, require_keys
from doodles.io.names import BUNDLED_CHARACTERS, Folders, character_file, known_names
from doodles.places import user_characters_dir


def load_character(name: str = "default", directory: Folders = None) -> dict:
    """Read and validate characters/<name>.yaml; problems are DataErrors naming the key."""
    path = character_file(name, "character", directory)
    return character_from_data(read_yaml(path), str(path))


def character_from_data(data: Any, path: str) -> dict:
    """A validated copy: 'links' as floats; every other key exactly as it was read."""
    data = mapping(data, "the character", path)
    require_keys(data, ("name", "links"), path)
    mapping(data["links"], "links", path)
    return checked_character(data, path)


def read_character(name: str) -> Character:
    """characters/<name>.yaml as a Character (DataError when it cannot be used)."""
    return character_from_dict(load_character(name), f"characters/{name}.yaml")


def default_character() -> Character:
    """characters/default.yaml as a Character."""
    return read_character("default")


# --- drawn characters (issue 5, doodles/character/sketch.py) ----------------------------

def new_character_path(name: Any, directory: Path | None = None, *,
                       replace: bool = False) -> Path:
    """Where a drawn character called name is saved (the user's characters folder).

    A DataError for a path, for a shipped character's name (a drawing never replaces
    one), and for the name of a drawn character already there unless replace is True.
    """
    from doodles.io.names import check_plain_name
    name = check_plain_name(name, "character name", "--name")
    if name in known_names(BUNDLED_CHARACTERS):
        raise DataError("--name", f"{name!r} is a character that comes with the program: "
                                  "choose another name")
    target = (directory or user_characters_dir()) / f"{name}.yaml"
    if target.exists() and not replace:
        raise DataError("--name", f"a character called {name!r} is already there "
                                  f"({target}); choose another name, or add --replace")
    return target


def save_character(mapping: dict, path: Path | str) -> None:
    """Validate a character mapping (as the loaders do) and write it as YAML, atomically."""
    import json

    import yaml

    from doodles.io.atomic import write_atomic
    target = Path(path)
    character_from_dict(character_from_data(mapping, str(target)), str(target))
    head = {k: v for k, v in mapping.items() if k != "drawing"}
    drawing = dict(mapping.get("drawing", {}))
    strokes = drawing.pop("strokes", {})
    text = ("# A drawn character (doodles/character/sketch.py); keys: characters/README.md\n"
            + yaml.safe_dump(head, sort_keys=False, default_flow_style=None, width=100)
            + yaml.safe_dump({"drawing": drawing}, sort_keys=False, default_flow_style=None))
    if strokes:
        text += "  strokes:   # link kind -> lines of [along, across] in the link's frame\n"
        for kind, lines in strokes.items():
            text += f"    {kind}:\n" + "".join(
                f"    - {json.dumps([[float(a), float(c)] for a, c in line])}\n" for line in lines)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise DataError(str(target), f"cannot be saved ({exc.strerror or exc})") from None
    write_atomic(target, text)
