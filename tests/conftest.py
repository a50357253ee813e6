"""Test set-up: no window and no sound device, and the repository importable.

SDL reads these variables when pygame initialises, so they are set here, before any test
module imports pygame (STYLE: tests run headless).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

REPO_ROOT = Path(__file__).resolve().parent.parent
if str(REPO_ROOT) not in sys.path:
    sys.path.insert(0, str(REPO_ROOT))


def good_session_data(**changes: object) -> dict:
    """A small valid session (one step-sized arc), with some keys changed or removed.

    A change to None removes the key.
    """
    data = {"format": "motion-doodles-session", "version": 1, "level": "default",
            "character": "default", "mode": "2d",
            "strokes": [[[200, 620, 0.0], [230, 590, 0.1], [260, 580, 0.2], [290, 590, 0.3],
                         [320, 620, 0.4]]]}
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    return data
