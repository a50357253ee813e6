"""Controllers as data: doodles/controllers/*.yaml read into ControllerSpecs (STYLE habit 3).

One file per motion (thesis Table 4.3, Appendix A): what doodles make it (`trigger:`,
doodles/motion/triggers.py), its tags, sound and cheat-sheet sample, its states in order,
the keyframe each ends on, each state's share of the gesture's drawing time and the event
that may end it (`until: contact` or `until: loops`), and the named behaviours it runs.
Keyframes come from keyframes.yaml in the same folder and from the file's own `keyframes:`
mapping. A new motion that reuses existing behaviours needs only a new YAML file, in this
folder or in the user's (places.user_controllers_dir(), read after it). The file format is
documented in doodles/controllers/README.md.

Nothing is read at import: load_registry() reads folders, default_registry() the project's
and the user's (once per process and user folder).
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
from doodles.motion.cards import SampleSpec, parse_sample
from doodles.motion.synth.behaviours import BEHAVIOURS
from doodles.motion.synth.keyframes import parse_keyframes
from doodles.motion.triggers import Trigger, TriggerTable, parse_triggers
from doodles.places import CONTROLLERS_DIR, user_controllers_dir

EVENTS = ("time", "contact", "loops")
SIDES = ("none", "support", "swing")
# airborne: both feet leave the ground (a level's jump_over goal); flip: spins once per
# drawn loop (Motion.loops; a level's flip_onto goal); step: ends with the feet apart, so an
# arc after it is a leap; ground: a foot stays on the ground throughout
TAGS = ("airborne", "flip", "step", "ground")
SOUNDS = ("spring", "whoosh", "tap", "swish")       # doodles/app/sound.py makes each
TOP_KEYS = ("motion", "trigger", "priority", "tags", "sound", "sample", "params",
            "keyframes", "states")
DEFAULT_PRIORITY = 1000          # a file without one comes after every built-in motion


@dataclass(frozen=True)
class StateSpec:
    name: str
    keyframe: str
    fraction: float                      # share of the motion's time (planned, for events)
    until: str                           # time | contact | loops
    side: str                            # none | support | swing: suffix _LEFT/_RIGHT
    behaviours: tuple[tuple[str, dict], ...]
    backward: str = ""                   # the keyframe travelling leftwards, if another:
                                         # the character faces right, so it goes backwards


@dataclass(frozen=True)
class ControllerSpec:
    motion: str
    states: tuple[StateSpec, ...]
    keyframes: dict[str, np.ndarray]
    params: dict[str, Any] = field(default_factory=dict)
    path: str = ""
    triggers: tuple[Trigger, ...] = ()
    tags: frozenset[str] = frozenset()
    sound: str = "tap"
    sample: SampleSpec | None = None
    priority: int = DEFAULT_PRIORITY

    def state_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.states)


def _behaviours(raw: Any, where: str, path: str) -> tuple[tuple[str, dict], ...]:
    if not isinstance(raw, list):
        raise DataError(path, f"{where}.behaviours must be a list")
    out = []
    for item in raw:
        name: Any = None
        params: Any = None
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
    unknown = sorted(set(raw) - {"name", "keyframe", "fraction", "until", "side", "behaviours",
                                 "backward"})
    if unknown:
        raise DataError(path, f"unknown key {where}.{unknown[0]}")
    if raw["keyframe"] not in keyframes:
        raise DataError(path, f"{where}: unknown keyframe {raw['keyframe']!r}")
    backward = raw.get("backward", "")
    if backward and backward not in keyframes:
        raise DataError(path, f"{where}: unknown backward keyframe {backward!r}")
    fraction = raw["fraction"]
    if isinstance(fraction, bool) or not isinstance(fraction, (int, float)) or not fraction > 0:
        raise DataError(path, f"{where}.fraction must be a number > 0")
    until, side = raw.get("until", "time"), raw.get("side", "none")
    if until not in EVENTS:
        raise DataError(path, f"{where}.until must be one of {', '.join(EVENTS)}")
    if side not in SIDES:
        raise DataError(path, f"{where}.side must be one of {', '.join(SIDES)}")
    return StateSpec(str(raw["name"]), str(raw["keyframe"]), float(fraction), until, side,
                     _behaviours(raw["behaviours"], where, path), str(backward))


def parse_controller(data: Any, path: str, shared: Mapping[str, np.ndarray],
                     triggered: bool = True) -> ControllerSpec:
    """One controller file, checked; keyframe names resolve against shared + its own.
    triggered=False: a move no doodle makes (doodles/controllers/rest/: the recovery to
    standing after a stroke), which has no trigger."""
    if not isinstance(data, Mapping) or "motion" not in data or "states" not in data:
        raise DataError(path, "a controller needs 'motion' and 'states'")
    unknown = sorted(set(data) - set(TOP_KEYS))
    if unknown:
        raise DataError(path, f"unknown key {unknown[0]!r} (known: {', '.join(TOP_KEYS)})")
    motion = data["motion"]
    if not isinstance(motion, str) or not motion.strip():
        raise DataError(path, "motion must be a name")
    own = parse_keyframes(data.get("keyframes"), path, shared)
    keyframes = {**shared, **own}
    states = data["states"]
    if not isinstance(states, list) or not states:
        raise DataError(path, "states must be a non-empty list")
    specs = tuple(_state(s, i, keyframes, path) for i, s in enumerate(states))
    total = sum(s.fraction for s in specs)
    specs = tuple(StateSpec(s.name, s.keyframe, s.fraction / total, s.until, s.side, s.behaviours,
                            s.backward) for s in specs)
    params = data.get("params", {}) or {}
    if not isinstance(params, Mapping):
        raise DataError(path, "params must be a mapping")
    priority = data.get("priority", DEFAULT_PRIORITY)
    if isinstance(priority, bool) or not isinstance(priority, int) or not 0 <= priority <= 10**6:
        raise DataError(path, "priority must be a whole number from 0 to 1000000")
    if "trigger" not in data and triggered:
        raise DataError(path, "a controller needs a 'trigger' (the doodles that make it, "
                              "e.g. {pattern: [arc], when: [step-sized]})")
    triggers = parse_triggers(data["trigger"], motion, priority, path) if triggered else ()
    tags = data.get("tags", []) or []
    if not isinstance(tags, list) or any(t not in TAGS for t in tags):
        raise DataError(path, f"tags must be a list of {', '.join(TAGS)}")
    sound = data.get("sound", "tap")
    if sound not in SOUNDS:
        raise DataError(path, f"sound must be one of {', '.join(SOUNDS)}")
    sample = parse_sample(data["sample"], motion, path) if "sample" in data else None
    used = {s.keyframe for s in specs} | {s.backward for s in specs if s.backward}
    return ControllerSpec(motion, specs, {k: keyframes[k] for k in used | {"stand"}
                                          if k in keyframes}, dict(params), path,
                          triggers, frozenset(tags), str(sound), sample, priority)


def load_folder(folder: Path, shared: Mapping[str, np.ndarray] | None = None
                ) -> dict[str, ControllerSpec]:
    """Every *.yaml controller of a folder (keyframes*.yaml are keyframe databases)."""
    folder = Path(folder)
    keyframes = dict(shared or {})
    for path in sorted(folder.glob("keyframes*.yaml")):
        keyframes.update(parse_keyframes(read_yaml(path), str(path)))
    out: dict[str, ControllerSpec] = {}
    for path in sorted(folder.glob("*.yaml")):
        if path.name.startswith("keyframes"):
            continue
        spec = parse_controller(read_yaml(path), str(path), keyframes)
        _refuse_twice(spec, out)
        out[spec.motion] = spec
    return out


def _refuse_twice(spec: ControllerSpec, known: Mapping[str, ControllerSpec]) -> None:
    if spec.motion in known:
        raise DataError(spec.path, f"motion {spec.motion!r} is already defined by "
                                   f"{known[spec.motion].path} (give this one another name)")


class Registry:
    """The motions: controllers by name, their triggers, tags and sounds.

    specs are in the cheat sheet's and the README table's order (priority, then reading
    order); the trigger table tries longer patterns first (doodles/motion/triggers.py).
    """

    def __init__(self, specs: Iterable[ControllerSpec]) -> None:
        listed = list(specs)
        self.specs = tuple(sorted(listed, key=lambda s: s.priority))    # stable: reading order
        self.controllers = {s.motion: s for s in self.specs}
        self.table = TriggerTable(t for s in listed for t in s.triggers)

    def kinds(self) -> tuple[str, ...]:
        return tuple(s.motion for s in self.specs)

    def tagged(self, tag: str) -> frozenset[str]:
        return frozenset(s.motion for s in self.specs if tag in s.tags)

    def sound_of(self, kind: str) -> str:
        spec = self.controllers.get(kind)
        return spec.sound if spec else "tap"


def load_registry(folders: Iterable[Path] = (), builtin: Path = CONTROLLERS_DIR) -> Registry:
    """The project's controllers (those of `builtin`), then each folder's (which may reuse
    the project's keyframes); a motion name defined twice or a sample naming an unknown
    motion is a DataError naming the file."""
    builtin = Path(builtin)
    shared = parse_keyframes(read_yaml(builtin / "keyframes.yaml"),
                             str(builtin / "keyframes.yaml"))
    out = dict(load_folder(builtin))
    for folder in folders:
        for spec in load_folder(Path(folder), shared).values():
            _refuse_twice(spec, out)
            out[spec.motion] = spec
    for spec in out.values():
        for move in spec.sample.moves if spec.sample else ():
            if move.motion not in out:
                raise DataError(spec.path, f"sample.moves: unknown motion {move.motion!r}")
    return Registry(out.values())


@lru_cache(maxsize=4)
def _registry_with(user_folder: str) -> Registry:
    folder = Path(user_folder)
    return load_registry([folder] if folder.is_dir() else [])


def default_registry() -> Registry:
    """The project's motions and the user's own (read once per process and user folder)."""
    return _registry_with(str(user_controllers_dir()))


def default_controllers() -> dict[str, ControllerSpec]:
    """The project's and the user's controllers by motion name."""
    return default_registry().controllers


def load_controllers(extra_folders: Iterable[Path] = ()) -> dict[str, ControllerSpec]:
    """The project's controllers plus those of extra folders (which may reuse its keyframes)."""
    return load_registry(extra_folders).controllers


def controller_for(kind: str, controllers: Mapping[str, ControllerSpec]) -> ControllerSpec:
    if kind not in controllers:
        raise KeyError(f"no controller for motion {kind!r} "
                       f"(known: {', '.join(sorted(controllers))})")
    return controllers[kind]
