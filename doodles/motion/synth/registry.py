"""Controllers as data: doodles/controllers/*.yaml read into ControllerSpecs (STYLE habit 3).

One file per motion (thesis Table 4.3, Appendix A): its states in order, the keyframe each
ends on, each state's share of the gesture's drawing time and the event that may end it
(`until: contact` or `until: loops`), and the named behaviours it runs. Keyframes come from
keyframes.yaml in the same folder and from the file's own `keyframes:` mapping. A new motion
that reuses existing behaviours needs only a new YAML file. The file format is documented
in doodles/controllers/README.md.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from doodles.config import read_yaml
from doodles.errors import DataError
from doodles.motion.synth.behaviours import BEHAVIOURS
from doodles.motion.synth.keyframes import parse_keyframes

CONTROLLERS_DIR = Path(__file__).resolve().parent.parent.parent / "controllers"
EVENTS = ("time", "contact", "loops")
SIDES = ("none", "support", "swing")


@dataclass(frozen=True)
class StateSpec:
    name: str
    keyframe: str
    fraction: float                      # share of the motion's time (planned, for events)
    until: str                           # time | contact | loops
    side: str                            # none | support | swing: suffix _LEFT/_RIGHT
    behaviours: tuple[tuple[str, dict], ...]


@dataclass(frozen=True)
class ControllerSpec:
    motion: str
    states: tuple[StateSpec, ...]
    keyframes: dict[str, np.ndarray]
    params: dict[str, Any] = field(default_factory=dict)
    path: str = ""

    def state_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.states)


def _behaviours(raw: Any, where: str, path: str) -> tuple[tuple[str, dict], ...]:
    if not isinstance(raw, list):
        raise DataError(path, f"{where}.behaviours must be a list")
    out = []
    for item in raw:
        name, params = None, None
        if isinstance(item, str):
            name, params = item, {}
        elif isinstance(item, Mapping) and len(item) == 1:
            name, params = next(iter(item.items()))
            params = {} if params is None else params
        if name not in BEHAVIOURS:
            raise DataError(path, f"{where}: unknown behaviour {item!r} "
                                  f"(known: {', '.join(sorted(BEHAVIOURS))})")
        if not isinstance(params, Mapping):
            raise DataError(path, f"{where}.{name}: parameters must be a mapping")
        out.append((name, dict(params)))
    return tuple(out)


def _state(raw: Any, index: int, keyframes: Mapping[str, np.ndarray], path: str) -> StateSpec:
    where = f"states[{index}]"
    if not isinstance(raw, Mapping):
        raise DataError(path, f"{where} must be a mapping")
    for key in ("name", "keyframe", "fraction", "behaviours"):
        if key not in raw:
            raise DataError(path, f"missing key {where}.{key}")
    unknown = sorted(set(raw) - {"name", "keyframe", "fraction", "until", "side", "behaviours"})
    if unknown:
        raise DataError(path, f"unknown key {where}.{unknown[0]}")
    if raw["keyframe"] not in keyframes:
        raise DataError(path, f"{where}: unknown keyframe {raw['keyframe']!r}")
    fraction = raw["fraction"]
    if isinstance(fraction, bool) or not isinstance(fraction, (int, float)) or not fraction > 0:
        raise DataError(path, f"{where}.fraction must be a number > 0")
    until, side = raw.get("until", "time"), raw.get("side", "none")
    if until not in EVENTS:
        raise DataError(path, f"{where}.until must be one of {', '.join(EVENTS)}")
    if side not in SIDES:
        raise DataError(path, f"{where}.side must be one of {', '.join(SIDES)}")
    return StateSpec(str(raw["name"]), str(raw["keyframe"]), float(fraction), until, side,
                     _behaviours(raw["behaviours"], where, path))


def parse_controller(data: Any, path: str, shared: Mapping[str, np.ndarray]) -> ControllerSpec:
    """One controller file, checked; keyframe names resolve against shared + its own."""
    if not isinstance(data, Mapping) or "motion" not in data or "states" not in data:
        raise DataError(path, "a controller needs 'motion' and 'states'")
    own = parse_keyframes(data.get("keyframes"), path)
    keyframes = {**shared, **own}
    states = data["states"]
    if not isinstance(states, list) or not states:
        raise DataError(path, "states must be a non-empty list")
    specs = tuple(_state(s, i, keyframes, path) for i, s in enumerate(states))
    total = sum(s.fraction for s in specs)
    specs = tuple(StateSpec(s.name, s.keyframe, s.fraction / total, s.until, s.side, s.behaviours)
                  for s in specs)
    params = data.get("params", {}) or {}
    if not isinstance(params, Mapping):
        raise DataError(path, "params must be a mapping")
    used = {s.keyframe for s in specs}
    return ControllerSpec(str(data["motion"]), specs, {k: keyframes[k] for k in used | {"stand"}
                                                        if k in keyframes}, dict(params), path)


def load_folder(folder: Path, shared: Mapping[str, np.ndarray] | None = None
                ) -> dict[str, ControllerSpec]:
    """Every *.yaml controller of a folder (keyframes*.yaml are keyframe databases)."""
    folder = Path(folder)
    keyframes = dict(shared or {})
    for path in sorted(folder.glob("keyframes*.yaml")):
        keyframes.update(parse_keyframes(read_yaml(path), str(path)))
    out = {}
    for path in sorted(folder.glob("*.yaml")):
        if path.name.startswith("keyframes"):
            continue
        spec = parse_controller(read_yaml(path), str(path), keyframes)
        out[spec.motion] = spec
    return out


@lru_cache(maxsize=1)
def default_controllers() -> dict[str, ControllerSpec]:
    """The project's controllers, read once per process."""
    return load_folder(CONTROLLERS_DIR)


def load_controllers(extra_folders: Iterable[Path] = ()) -> dict[str, ControllerSpec]:
    """The project's controllers plus those of extra folders (which may reuse its keyframes)."""
    out = dict(default_controllers())
    shared = parse_keyframes(read_yaml(CONTROLLERS_DIR / "keyframes.yaml"),
                             str(CONTROLLERS_DIR / "keyframes.yaml"))
    for folder in extra_folders:
        out.update(load_folder(Path(folder), shared))
    return out


def controller_for(kind: str, controllers: Mapping[str, ControllerSpec]) -> ControllerSpec:
    if kind not in controllers:
        raise KeyError(f"no controller for motion {kind!r} "
                       f"(known: {', '.join(sorted(controllers))})")
    return controllers[kind]
