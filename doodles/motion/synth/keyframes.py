"""The keyframe database (thesis 4.3.2): one pose per controller state, read from YAML.

A keyframe is a mapping from link name to degrees, in the conventions of
doodles.character.skeleton, with two exceptions that keep the feet well behaved:
`heel_l`/`heel_r` give the foot's PITCH against the ground (0 flat, + heel raised, - toes
raised; thesis 4.3.2: "we allow the character's feet to follow the keyframes") and
`toe_l`/`toe_r` bend the toes from flat. Missing links are 0. Two extra keys:
`base: NAME` starts from another keyframe, `mirror: NAME` swaps left and right of one.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from doodles.character.skeleton import LINK, LINK_NAMES
from doodles.errors import DataError

CHANNELS = len(LINK_NAMES)


def mirrored(vector: np.ndarray) -> np.ndarray:
    """Left and right swapped (thesis A.3: each leg's keyframes mirror the other's)."""
    out = vector.copy()
    for name in LINK_NAMES:
        if name.endswith("_l"):
            out[LINK[name]], out[LINK[name[:-2] + "_r"]] = (vector[LINK[name[:-2] + "_r"]],
                                                            vector[LINK[name]])
    return out


def _resolve(name: str, raw: Mapping[str, Any], done: dict[str, np.ndarray],
             path: str, trail: tuple[str, ...] = ()) -> np.ndarray:
    if name in done:
        return done[name]
    if name in trail:
        raise DataError(path, f"keyframe {name} refers to itself through {' -> '.join(trail)}")
    if name not in raw:
        raise DataError(path, f"unknown keyframe {name!r} (known: {', '.join(sorted(raw))})")
    entry = raw[name]
    if not isinstance(entry, Mapping):
        raise DataError(path, f"keyframe {name} must be a mapping of link: degrees")
    vector = np.zeros(CHANNELS)
    if "base" in entry:
        vector = _resolve(str(entry["base"]), raw, done, path, trail + (name,)).copy()
    if "mirror" in entry:
        vector = mirrored(_resolve(str(entry["mirror"]), raw, done, path, trail + (name,)))
    for key, value in entry.items():
        if key in ("base", "mirror"):
            continue
        if key not in LINK:
            raise DataError(path, f"keyframe {name}: unknown link {key!r}")
        if (isinstance(value, bool) or not isinstance(value, (int, float))
                or not math.isfinite(value)):
            raise DataError(path, f"keyframe {name}.{key} must be a finite number of degrees")
        vector[LINK[key]] = float(value)
    done[name] = vector
    return vector


def parse_keyframes(raw: Any, path: str,
                    shared: Mapping[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
    """Every keyframe of a YAML mapping, resolved to a vector in LINK_NAMES order; `base:`
    and `mirror:` may also name the shared ones (keyframes.yaml's), which are not returned."""
    if raw is None:
        return {}
    if not isinstance(raw, Mapping):
        raise DataError(path, "keyframes must be a mapping of name: pose")
    known = {k: v for k, v in (shared or {}).items() if k not in raw}
    done: dict[str, np.ndarray] = dict(known)
    for name in raw:
        _resolve(str(name), raw, done, path)
    return {k: v for k, v in done.items() if k not in known}
