"""Characters: characters/NAME.yaml read into a dict (keys in characters/README.md).

Every key is checked for its kind and range when the file is read: the name and the link
lengths here, the synthesis's keys (masses, rest pose, drawing; issue 3) by
doodles.character.model.synthesis_keys. They are returned as read, for doodles.character
to build from; other top-level keys are passed through untouched.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from doodles.character.model import CHARACTER_LIMITS, synthesis_keys
from doodles.config import check_number, check_text, read_yaml
from doodles.errors import DataError
from doodles.io.checks import mapping, require_keys
from doodles.io.names import BUNDLED_CHARACTERS, Folders, character_file, known_names
from doodles.places import user_characters_dir

# thesis 3.2: three torso links, head, arm, leg and foot (mirrored left and right)
REQUIRED_LINKS = ("pelvis", "belly", "chest", "head", "upper_arm", "lower_arm",
                  "thigh", "shin", "heel", "toe")


def load_character(name: str = "default", directory: Folders = None) -> dict:
    """Read and validate characters/<name>.yaml; problems are DataErrors naming the key."""
    path = character_file(name, "character", directory)
    return character_from_data(read_yaml(path), str(path))


def character_from_data(data: Any, path: str) -> dict:
    """A validated copy: 'links' as floats; every other key exactly as it was read."""
    data = mapping(data, "the character", path)
    require_keys(data, ("name", "links"), path)
    check_text(data["name"], "name", path)
    links = mapping(data["links"], "links", path)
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

    from doodles.character.model import character_from_dict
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
