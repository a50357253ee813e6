"""Where things live: the data that ships with the program, and the child's own files.

Shipped data (settings, levels, characters, controllers, the demo sessions) is package
data inside `doodles/`, read-only, found beside this file whether the program runs from
a checkout or from an installed wheel. The child's work (saved sessions, the autosave,
drawn characters) lives in a per-user folder outside the program, so a reinstall or a
`git clean` never deletes it (issue 13):

- `$MOTION_DOODLES_HOME` when set (the tests set it to a temporary folder);
- Linux and other POSIX: `$XDG_DATA_HOME/motion-doodles`, else `~/.local/share/motion-doodles`;
- macOS: `~/Library/Application Support/Motion Doodles`;
- Windows: `%APPDATA%\\Motion Doodles`.

In it: `sessions/`, `characters/` and `controllers/` (the child's own motions).

The folders are made when first written to, never at import.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
DATA_DIR = PACKAGE_DIR / "data"
CONFIG_PATH = DATA_DIR / "config.yaml"
BUNDLED_LEVELS = DATA_DIR / "levels"
BUNDLED_CHARACTERS = DATA_DIR / "characters"
BUNDLED_SESSIONS = DATA_DIR / "sessions"
CONTROLLERS_DIR = PACKAGE_DIR / "controllers"
HOME_VARIABLE = "MOTION_DOODLES_HOME"


def user_dir() -> Path:
    """The folder of the child's own files (read at each call: the tests move it)."""
    explicit = os.environ.get(HOME_VARIABLE)
    if explicit:
        return Path(explicit).expanduser()
    if sys.platform == "win32":
        base = os.environ.get("APPDATA")
        return Path(base) / "Motion Doodles" if base else Path.home() / "Motion Doodles"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Application Support" / "Motion Doodles"
    base = os.environ.get("XDG_DATA_HOME")
    if not base or not Path(base).is_absolute():     # the XDG spec: ignore a relative one
        base = str(Path.home() / ".local" / "share")
    return Path(base) / "motion-doodles"


def user_sessions_dir() -> Path:
    """Saved sessions and the autosaves."""
    return user_dir() / "sessions"


def user_characters_dir() -> Path:
    """Characters the child drew."""
    return user_dir() / "characters"


def user_controllers_dir() -> Path:
    """The user's own motions (controller YAML files), read after the built-in ones."""
    return user_dir() / "controllers"
