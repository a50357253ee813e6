"""The live drawing model: strokes as they are drawn, their doodles and moves, undo/redo.

Points go straight into the incremental Analyzer as they arrive; gestures come out as
soon as they are certain and are parsed into motions at once, with the same hold-back
rules as the batch pipeline (doodles.pipeline.analyze), so a session drawn live and the
same session analysed from its file give the same motions (tested). While the certain
reading waits, the likely move is handed over too (doodles.pipeline.StrokeReader): what
one call hands over is a pipeline.Handed, which also says how many moves handed before
it takes back (the Performer switches); a stroke's record keeps the certain motions.
Points are kept in scene pixels (y down) and session seconds, exactly as a session file
stores them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from doodles.config import Config
from doodles.motion.parse import ParseState
from doodles.motion.types import Motion
from doodles.pipeline import StrokeReader
from doodles.sketch.types import Gesture
from doodles.world.scene import Scene


@dataclass(frozen=True)
class StrokeRecord:
    """A finished stroke: its points (n x 3: x, y, t), doodles and moves."""

    points: np.ndarray
    gestures: tuple[Gesture, ...]
    motions: tuple[Motion, ...]

    def point_list(self) -> tuple[tuple[float, float, float], ...]:
        return tuple((float(x), float(y), float(t)) for x, y, t in self.points)


@dataclass
class Found:
    """What one call added: newly certain gestures, and the motions handed to the
    character (a pipeline.Handed: certain or likely, after taking back `withdrawn`)."""

    gestures: list[Gesture] = field(default_factory=list)
    motions: list[Motion] = field(default_factory=list)


class LiveStroke(StrokeReader):
    """One stroke in progress: the pipeline's live reading (doodles.pipeline.StrokeReader,
    the same one `analyze --json` times its motions with), answering in Found."""

    def add(self, x: float, y: float, t: float) -> Found:  # type: ignore[override]
        return Found(*super().add(x, y, t))

    def wait(self, t: float) -> Found:  # type: ignore[override]
        """The pen still down at session time t with no new point (asked every frame)."""
        return Found([], super().wait(t))

    def finish(self) -> tuple[StrokeRecord, Found]:  # type: ignore[override]
        found = Found(*super().finish())
        points = np.asarray(self.points, dtype=float).reshape(-1, 3)
        record = StrokeRecord(points, tuple(self.gestures), tuple(self.motions))
        return record, found


class Undoable:
    """What undo and redo may do, for a history kept as `_undo` and `_redo` stacks beside a
    stroke in progress (`live`): undo takes back the live stroke or the newest change;
    redo waits until no stroke is being drawn."""

    _undo: list
    _redo: list
    live: LiveStroke | None

    @property
    def can_undo(self) -> bool:
        return bool(self._undo) or self.live is not None

    @property
    def can_redo(self) -> bool:
        return bool(self._redo) and self.live is None


class Drawing(Undoable):
    """All strokes of a session, the one being drawn, and undo/redo as snapshots."""

    def __init__(self, scene: Scene, config: Config) -> None:
        self.scene = scene
        self.config = config
        self.strokes: tuple[StrokeRecord, ...] = ()
        self.live: LiveStroke | None = None
        self._undo: list[tuple[StrokeRecord, ...]] = []
        self._redo: list[tuple[StrokeRecord, ...]] = []

    def motions(self) -> list[Motion]:
        return [m for s in self.strokes for m in s.motions]

    def begin(self, x: float, y: float, t: float) -> Found:
        if self.live is not None:
            self.end()
        state = ParseState(self.scene, self.config.motion)
        self.live = LiveStroke(len(self.strokes), state, self.config)
        return self.live.add(x, y, t)

    def add(self, x: float, y: float, t: float) -> Found:
        return self.live.add(x, y, t) if self.live is not None else Found()

    def wait(self, t: float) -> Found:
        """The pen still down at t, no new point: a likely move its rest ends, if any."""
        return self.live.wait(t) if self.live is not None else Found()

    def end(self) -> Found:
        """Finish the stroke; it becomes one undo step."""
        if self.live is None:
            return Found()
        record, found = self.live.finish()
        self.live = None
        self._change(self.strokes + (record,))
        return found

    def clear(self) -> bool:
        if self.live is not None:
            self.end()
        if not self.strokes:
            return False
        self._change(())
        return True

    def load(self, records: tuple[StrokeRecord, ...]) -> None:
        """Replace everything (opening a session); undo brings the old drawing back."""
        self.live = None
        self._change(tuple(records))

    def adopt(self, records: tuple[StrokeRecord, ...]) -> None:
        """Take over a page drawn elsewhere (another character, level or mode; the page
        restored at start): undo takes its strokes back one at a time, newest first, as
        if they had just been drawn here."""
        self.live = None
        self.strokes = tuple(records)
        self._undo = [self.strokes[:n] for n in range(len(self.strokes))]
        del self._undo[: -self.config.app.undo_levels]
        self._redo = []

    def undo(self) -> bool:
        if self.live is not None:
            self.end()
        if not self._undo:
            return False
        self._redo.append(self.strokes)
        self.strokes = self._undo.pop()
        return True

    def redo(self) -> bool:
        if self.live is not None or not self._redo:
            return False
        self._undo.append(self.strokes)
        self.strokes = self._redo.pop()
        return True

    def _change(self, strokes: tuple[StrokeRecord, ...]) -> None:
        self._undo.append(self.strokes)
        del self._undo[: -self.config.app.undo_levels]
        self._redo.clear()
        self.strokes = strokes


def record_of(points, index: int, scene: Scene, config: Config) -> StrokeRecord:
    """Analyse a stroke from a file point by point, exactly as if it were drawn live."""
    live = LiveStroke(index, ParseState(scene, config.motion), config)
    for x, y, t in points:
        live.add(float(x), float(y), float(t))
    return live.finish()[0]
