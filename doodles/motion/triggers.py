"""What makes a motion: a controller file's `trigger:` (SPEC section 5, thesis Table 4.2).

A trigger is a gesture pattern (`[arc]`, `[arc, line, arc]`) and conditions from a small
vocabulary (doodles/controllers/README.md lists it):

- about the doodles a condition names, or all the pattern's doodles taken as one when it is
  written alone: `step-sized`, `jump-sized`, `short`, `long`, `apex-early`, `apex-middle`,
  `apex-late`, `rightwards`, `leftwards`, `loops`;
- about the character before the move: `feet-apart`, `feet-together`;
- about two or more of the pattern's doodles: `same-direction`, `opposite-direction`.

`when: [step-sized]` judges the pattern's doodles together (one span, the highest apex);
`when: [{step-sized: [1, 3]}]` judges doodles 1 and 3 each on its own. Doodles count from 1.

The parser tries longer patterns first, then lower `priority:` numbers, then the reading
order of the files (TriggerTable); like the gesture grammar it commits only what is certain,
so a doodle that could still start a longer pattern waits (could_grow), unless the live
analyser says the next doodle can no longer be that pattern's (could_grow's ahead).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from doodles.errors import DataError
from doodles.motion.doodle import Doodle, apex_place, span_of, step_sized
from doodles.sketch.types import GESTURE_KINDS

if TYPE_CHECKING:                     # for the annotations only: parse.py imports this module
    from doodles.motion.parse import ParseState

Judge = Callable[[Sequence[Doodle], "ParseState"], bool]


def _apex(state: ParseState, doodles: Sequence[Doodle]) -> float:
    return apex_place(doodles, state.scene)


DOODLE_CONDITIONS: dict[str, Judge] = {
    "step-sized": lambda ds, st: step_sized(ds, st.scene),
    "jump-sized": lambda ds, st: not step_sized(ds, st.scene),
    "short": lambda ds, st: span_of(ds) < st.scene.max_step_length,
    "long": lambda ds, st: span_of(ds) >= st.scene.max_step_length,
    "apex-early": lambda ds, st: _apex(st, ds) < st.params.tiptoe_apex_max,
    "apex-middle": lambda ds, st: (st.params.tiptoe_apex_max <= _apex(st, ds)
                                   <= st.params.stomp_apex_min),
    "apex-late": lambda ds, st: _apex(st, ds) > st.params.stomp_apex_min,
    "rightwards": lambda ds, st: all(d.gesture.direction == "right" for d in ds),
    "leftwards": lambda ds, st: all(d.gesture.direction == "left" for d in ds),
    "loops": lambda ds, st: sum(d.gesture.loops for d in ds) >= 1,
}
STATE_CONDITIONS: dict[str, Callable[[ParseState], bool]] = {
    "feet-apart": lambda st: st.feet_apart,
    "feet-together": lambda st: not st.feet_apart,
}
PAIR_CONDITIONS: dict[str, Callable[[str, str], bool]] = {
    "same-direction": lambda first, other: other == first,
    "opposite-direction": lambda first, other: other != first,
}
CONDITIONS = (*DOODLE_CONDITIONS, *STATE_CONDITIONS, *PAIR_CONDITIONS)


@dataclass(frozen=True)
class Condition:
    name: str
    on: tuple[int, ...] | None = None     # 0-based doodles; None: the pattern's as one

    def judged_by(self, n: int) -> bool:
        """Can this be judged when only the first n doodles are drawn?"""
        if self.name in STATE_CONDITIONS:
            return True
        if self.on is None:
            return False
        if self.name in PAIR_CONDITIONS:
            return max(self.on) < n
        return any(i < n for i in self.on)      # each listed doodle on its own

    def holds(self, doodles: Sequence[Doodle], state: ParseState) -> bool:
        """True on these doodles (the pattern's, or a prefix of them)."""
        if self.name in STATE_CONDITIONS:
            return STATE_CONDITIONS[self.name](state)
        if self.name in PAIR_CONDITIONS:
            assert self.on is not None
            dirs = [doodles[i].gesture.direction for i in self.on]
            return all(PAIR_CONDITIONS[self.name](dirs[0], d) for d in dirs[1:])
        judge = DOODLE_CONDITIONS[self.name]
        if self.on is None:
            return judge(doodles, state)
        return all(judge([doodles[i]], state) for i in self.on if i < len(doodles))


@dataclass(frozen=True)
class Trigger:
    motion: str
    pattern: tuple[str, ...]
    conditions: tuple[Condition, ...]
    priority: int = 0

    def matches(self, rest: Sequence[Doodle], state: ParseState) -> bool:
        """The doodles begin with this pattern and every condition holds on it."""
        n = len(self.pattern)
        if n > len(rest) or tuple(d.gesture.kind for d in rest[:n]) != self.pattern:
            return False
        return all(c.holds(rest[:n], state) for c in self.conditions)

    def could_grow(self, rest: Sequence[Doodle], state: ParseState,
                   ahead: Collection[tuple[str, str | None]] | None = None) -> bool:
        """All of rest could be the start of this pattern: wait for more before deciding.

        ahead: what the doodle after rest can still be, as (kind, direction or None for
        either way) pairs (None: anything); the pattern grows only with one of them."""
        n = len(rest)
        if n >= len(self.pattern) or tuple(d.gesture.kind for d in rest) != self.pattern[:n]:
            return False
        if not all(c.holds(rest, state) for c in self.conditions if c.judged_by(n)):
            return False
        return ahead is None or any(self._goes_on(rest, kind, way) for kind, way in ahead)

    def _goes_on(self, rest: Sequence[Doodle], kind: str, way: str | None) -> bool:
        """Could a next doodle of this kind, drawn this way (None: either), be the
        pattern's next? Its kind must be the pattern's, and its direction must keep every
        comparison that it completes (the other doodles it names are drawn)."""
        n = len(rest)
        if kind != self.pattern[n]:
            return False
        for c in self.conditions:
            if way is None or c.name not in PAIR_CONDITIONS or c.on is None \
                    or n not in c.on or max(c.on) != n:
                continue
            dirs = [rest[i].gesture.direction if i < n else way for i in c.on]
            if not all(PAIR_CONDITIONS[c.name](dirs[0], d) for d in dirs[1:]):
                return False
        return True

    def describe(self) -> str:
        """The pattern and conditions as the README's table of motions writes them."""
        words = []
        for c in self.conditions:
            if c.on is None:
                words.append(c.name)
            else:
                words.append(f"{c.name} ({', '.join(str(i + 1) for i in c.on)})")
        return f"{'-'.join(self.pattern)}: {', '.join(words) if words else 'always'}"


class TriggerTable:
    """Every trigger, tried in order: longer patterns first, then priority, then reading."""

    def __init__(self, triggers: Iterable[Trigger]) -> None:
        listed = list(triggers)
        order = {id(t): i for i, t in enumerate(listed)}
        self.triggers = tuple(sorted(listed, key=lambda t: (-len(t.pattern), t.priority,
                                                            order[id(t)])))

    def choose(self, rest: Sequence[Doodle], state: ParseState) -> Trigger | None:
        """The first trigger the doodles at the start of rest make, if any."""
        return next((t for t in self.triggers if t.matches(rest, state)), None)

    def waits(self, rest: Sequence[Doodle], state: ParseState,
              ahead: Collection[tuple[str, str | None]] | None = None) -> bool:
        """Some longer pattern could still begin with all of rest (and go on with what
        the next doodle can still be, when the live analyser knows: ahead)."""
        return any(t.could_grow(rest, state, ahead) for t in self.triggers)


def _condition(raw: Any, size: int, where: str, path: str) -> Condition:
    on: tuple[int, ...] | None = None
    if isinstance(raw, Mapping) and len(raw) == 1:
        name, listed = next(iter(raw.items()))
        if (not isinstance(listed, list) or not listed
                or any(isinstance(i, bool) or not isinstance(i, int) for i in listed)):
            raise DataError(path, f"{where}: {name!r} takes a list of doodle numbers, "
                                  f"e.g. {{{name}: [1, 3]}}")
        bad = [i for i in listed if not 1 <= i <= size]
        if bad:
            raise DataError(path, f"{where}: {name!r} names doodle {bad[0]}, but the "
                                  f"pattern has {size} (they count from 1)")
        on = tuple(i - 1 for i in listed)
    elif isinstance(raw, str):
        name = raw
    else:
        raise DataError(path, f"{where}: a condition is a name or {{name: [doodles]}}")
    if name not in CONDITIONS:
        raise DataError(path, f"{where}: unknown condition {name!r} "
                              f"(known: {', '.join(CONDITIONS)})")
    if name in STATE_CONDITIONS and on is not None:
        raise DataError(path, f"{where}: {name!r} is about the character, not doodles")
    if name in PAIR_CONDITIONS and (on is None or len(on) < 2):
        raise DataError(path, f"{where}: {name!r} compares doodles, e.g. {{{name}: [1, 2]}}")
    return Condition(str(name), on)


def parse_triggers(raw: Any, motion: str, priority: int, path: str) -> tuple[Trigger, ...]:
    """A controller file's `trigger:`, one mapping or a list of alternatives; checked."""
    alternatives = raw if isinstance(raw, list) else [raw]
    out = []
    for k, alt in enumerate(alternatives):
        where = "trigger" if not isinstance(raw, list) else f"trigger[{k}]"
        if not isinstance(alt, Mapping) or "pattern" not in alt:
            raise DataError(path, f"{where} needs a 'pattern' (a list of gestures, e.g. [arc])")
        unknown = sorted(set(alt) - {"pattern", "when"})
        if unknown:
            raise DataError(path, f"unknown key {where}.{unknown[0]}")
        pattern = alt["pattern"]
        if not isinstance(pattern, list) or not pattern:
            raise DataError(path, f"{where}.pattern must be a non-empty list of gestures")
        for kind in pattern:
            if kind not in GESTURE_KINDS:
                raise DataError(path, f"{where}.pattern: unknown gesture {kind!r} "
                                      f"(known: {', '.join(GESTURE_KINDS)})")
        when = alt.get("when", []) or []
        if not isinstance(when, list):
            raise DataError(path, f"{where}.when must be a list of conditions")
        conditions = tuple(_condition(c, len(pattern), f"{where}.when", path) for c in when)
        out.append(Trigger(motion, tuple(str(k) for k in pattern), conditions, priority))
    return tuple(out)
