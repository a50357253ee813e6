"""What the sketch analyser produces: tokens (thesis Table 4.1) and gestures (4.2.5).

Geometry inside the analyser is as the viewer sees it, y up; indices refer to the points
of the stroke exactly as they were given (raw indices), so callers can find them again.
"""

from __future__ import annotations

from dataclasses import dataclass

TOKEN_KINDS = "abefgh"
GESTURE_KINDS = ("arc", "up-loop", "down-loop", "spike", "hat", "line")


@dataclass(frozen=True)
class Token:
    """One segment of the stroke, labelled (thesis 4.2.4, Table 4.1).

    kind: a = curved clockwise, b = curved counter-clockwise, and straight tokens by
    undirected slope: h horizontal, e "/", g "|", f "\\".
    angle_deg: net turning of the tangent along the segment, counter-clockwise positive
    (straight tokens: 0, as in the thesis).
    vdir: "up" or "down", the net vertical direction.
    start, end: raw point indices of the segment's first and last points.
    """

    kind: str
    angle_deg: float
    vdir: str
    start: int
    end: int
    # geometry the grammar needs (viewer coordinates, y up)
    x0: float = 0.0
    y0: float = 0.0
    x1: float = 0.0
    y1: float = 0.0
    length_px: float = 0.0  # pen path, measured over tremor (as the ratio is)
    entry_dx: float = 0.0   # horizontal pen motion just after the start (sign matters)
    ratio: float = 1.0      # arclength / chord (thesis 4.2.3): 1 is perfectly straight
    offset_px: float = 0.0  # farthest distance of the segment from its chord
    bow: float = 0.0        # fitted bow from the chord, as a fraction of the chord
    bow_left: float = 0.0   # the same, signed: > 0 bulging to the left of the chord's way
    rs_start: int = 0       # the same ends as indices into the resampled track
    rs_end: int = 0

    @property
    def straight(self) -> bool:
        return self.kind in "efgh"

    @property
    def curved(self) -> bool:
        return self.kind in "ab"


@dataclass(frozen=True)
class Gesture:
    """A doodle: arc, up-loop, down-loop, spike, hat or line (thesis 4.2.5, Figure 4.6).

    direction: "right" or "left", the way it was drawn. loops: number of loops (loop
    gestures), else 0. start, end: raw point indices. stroke: which stroke of a session.
    """

    kind: str
    direction: str
    loops: int
    start: int
    end: int
    tokens: tuple[Token, ...] = ()
    stroke: int = 0

    def to_json(self) -> dict:
        return {"kind": self.kind, "direction": self.direction, "loops": self.loops,
                "start": self.start, "end": self.end}
