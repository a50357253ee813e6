"""Several characters in one scene (issue 18): who is who, who a stroke drives, one undo.

Each character of a 2D stage is an Actor: its own scene (the level with the character's
thresholds and its own start), its own Drawing (its strokes, the one being drawn) and its
own Performer (one timeline each). The stage's drawing is a CastDrawing over all of
them: every finished stroke is one undo step, whoever it drove, taken back newest first;
clear is one step for everyone. A stroke goes to the character whose feet are nearest
where it starts (where the character stands now, or where its moves so far will leave
it): at or near the feet it is that character's, and one far from every character drives
the nearest, who then jumps to the stroke's start first (the Performer's rule). A
character already drawing (a second child's finger) is not taken by another stroke.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from doodles.character.model import Character
from doodles.motion.types import Motion
from doodles.render.doodle import CAST_COLOURS, feet_of
from doodles.world.scene import Scene

from . import palette
from .live import Drawing, StrokeRecord, Undoable
from .performer import Performer


def cast_colour(index: int) -> palette.Colour:
    """Who is who: the ring and the tag of character `index` (Okabe-Ito; the tag's number
    says it again for anyone who cannot tell the colours apart)."""
    return CAST_COLOURS[index % len(CAST_COLOURS)]


@dataclass
class Actor:
    """One character of the scene and everything that is its own."""

    name: str
    character: Character
    ghost: Character
    scene: Scene
    drawing: Drawing
    performer: Performer
    colour: palette.Colour

    def feet(self) -> tuple[float, float]:
        """Where its feet are now (scene px, y down)."""
        return feet_of(self.performer.joint_map())

    def places(self) -> list[tuple[float, float]]:
        """Where a stroke for it would start: its feet now, and where its moves end."""
        places = [self.feet()]
        motions = self.drawing.motions()
        if motions:
            x = float(motions[-1].end[0])
            places.append((x, float(self.scene.ground_at(x))))
        return places

    def distance(self, x: float, y: float) -> float:
        return min(math.hypot(x - px, y - py) for px, py in self.places())


def nearest_free(actors: Sequence[Actor], x: float, y: float) -> int | None:
    """The index of the actor nearest (x, y) that is not drawing; None if all are."""
    free = [i for i, actor in enumerate(actors) if actor.drawing.live is None]
    if not free:
        return None
    return min(free, key=lambda i: (actors[i].distance(x, y), i))


class CastDrawing(Undoable):
    """The drawings of all the actors as one: strokes in the order they were begun, and one
    undo history (each entry: the actors whose drawings one step changed)."""

    def __init__(self, drawings: Sequence[Drawing], undo_levels: int) -> None:
        self.drawings = list(drawings)
        self.undo_levels = undo_levels
        self._undo: list[tuple[int, ...]] = []
        self._redo: list[tuple[int, ...]] = []

    # --- what is drawn --------------------------------------------------------------------
    def ordered(self) -> list[tuple[StrokeRecord, int]]:
        """Every finished stroke with the index of the actor it drives, by start time
        (a tie: the actor's own order, then the first actor first)."""
        rows = []
        for who, drawing in enumerate(self.drawings):
            for n, record in enumerate(drawing.strokes):
                start = float(record.points[0][2]) if len(record.points) else math.inf
                rows.append((start, n, who, record))
        rows.sort(key=lambda row: (row[0], row[2], row[1]))
        return [(record, who) for _, _, who, record in rows]

    @property
    def strokes(self) -> tuple[StrokeRecord, ...]:
        if len(self.drawings) == 1:
            return self.drawings[0].strokes
        return tuple(record for record, _ in self.ordered())

    @property
    def drives(self) -> tuple[int, ...]:
        return tuple(who for _, who in self.ordered())

    @property
    def live(self):
        """A stroke in progress (the first actor's first), or None."""
        return next((d.live for d in self.drawings if d.live is not None), None)

    @property
    def lives(self) -> list:
        return [d.live for d in self.drawings if d.live is not None]

    def motions(self) -> list[Motion]:
        return [m for d in self.drawings for m in d.motions()]

    # --- changes --------------------------------------------------------------------------
    def _push(self, who: tuple[int, ...]) -> None:
        self._undo.append(who)
        del self._undo[: -self.undo_levels]
        self._redo.clear()

    def end(self, who: int):
        """Finish actor who's stroke: one undo step."""
        drawing = self.drawings[who]
        if drawing.live is None:
            return None
        found = drawing.end()
        self._push((who,))
        return found

    def end_all(self) -> list[int]:
        """Finish every stroke in progress; the actors whose strokes ended."""
        ended = [i for i, d in enumerate(self.drawings) if d.live is not None]
        for i in ended:
            self.end(i)
        return ended

    def undo(self) -> bool:
        self.end_all()
        if not self._undo:
            return False
        who = self._undo.pop()
        for i in who:
            self.drawings[i].undo()
        self._redo.append(who)
        return True

    def redo(self) -> bool:
        if self.live is not None or not self._redo:
            return False
        who = self._redo.pop()
        for i in who:
            self.drawings[i].redo()
        self._undo.append(who)
        return True

    def clear(self) -> bool:
        self.end_all()
        who = tuple(i for i, d in enumerate(self.drawings) if d.strokes)
        if not who:
            return False
        for i in who:
            self.drawings[i].clear()
        self._push(who)
        return True

    def load(self, records: Sequence[Sequence[StrokeRecord]]) -> None:
        """Replace everything (opening a session); one undo step brings it all back."""
        for drawing, mine in zip(self.drawings, records, strict=True):
            drawing.load(tuple(mine))
        self._push(tuple(range(len(self.drawings))))

    def adopt(self, records: Sequence[Sequence[StrokeRecord]], drives: Sequence[int]) -> None:
        """Take over a page drawn elsewhere: undo takes its strokes back one at a time,
        newest first, whichever character each drove."""
        for drawing, mine in zip(self.drawings, records, strict=True):
            drawing.adopt(tuple(mine))
        self._undo = [(who,) for who in drives]
        del self._undo[: -self.undo_levels]
        self._redo = []
