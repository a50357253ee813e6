"""The motion table of SPEC section 5 (thesis Table 4.2) as registered controllers.

Registration order is priority for sequences of equal length. The 2D character always
faces right: drawing leftwards moves it backwards.
"""

from __future__ import annotations

from collections.abc import Sequence

from doodles.motion.parse import Doodle, ParseState, controller


def _moonwalk_prefix(doodles: Sequence[Doodle], state: ParseState) -> bool:
    first = doodles[0]
    if not state.step_sized(doodles[:1]):
        return False
    return len(doodles) < 2 or doodles[1].gesture.direction != first.gesture.direction


@controller("moonwalk", ("arc", "line", "arc"), prefix_ok=_moonwalk_prefix)
def moonwalk(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    """Thesis Table 4.2: both arcs step-sized, the line the other way."""
    a, line, b = doodles
    if a.gesture.direction != b.gesture.direction:
        return None
    if line.gesture.direction == a.gesture.direction:
        return None
    if state.step_sized([a]) and state.step_sized([b]):
        return "moonwalk"
    return None


@controller("arc", ("arc",))
def arc(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    """Step (walk, tiptoe, stomp by the apex's place) or jump (leap if the feet are apart)."""
    d = doodles[0]
    if not state.step_sized(doodles):
        return "leap" if state.feet_apart else "jump"
    span = d.x1 - d.x0
    where = (d.apex_x - d.x0) / span if span else 0.5      # 0 = at the start, in drawing order
    where = min(1.0, max(0.0, where))
    if where < state.params.tiptoe_apex_max:
        return "tiptoe"
    if where > state.params.stomp_apex_min:
        return "stomp"
    return "walk"


@controller("hat", ("hat",))
def hat(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    return "hop"


@controller("line", ("line",))
def line(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    """Shuffle below max_step_length, slide from it on (thesis Table 4.2)."""
    d = doodles[0]
    return "shuffle" if abs(d.x1 - d.x0) < state.scene.max_step_length else "slide"


@controller("up-loop", ("up-loop",))
def up_loop(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    """Left to right: back flip; right to left: front flip (the body turns as the loop)."""
    return "back-flip" if doodles[0].gesture.direction == "right" else "front-flip"


@controller("down-loop", ("down-loop",))
def down_loop(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    """SPEC erratum: left to right front flip, right to left back flip (thesis 6.1.2)."""
    return "front-flip" if doodles[0].gesture.direction == "right" else "back-flip"


@controller("spike", ("spike",))
def spike(doodles: Sequence[Doodle], state: ParseState) -> str | None:
    return "stiff-walk" if state.step_sized(doodles) else "jump-stomp"
