"""Export progress: a callback `progress(fraction)` and a text bar for a terminal.

Every exporter takes `progress: Callable[[float], None] | None` and calls it with a
fraction from 0 to 1 as frames are written (the app draws its own bar from the same
callback). `terminal_bar()` gives such a callback that draws `[#####.....]  42%` on
stderr, but only when stderr is a terminal: a pipe or a log file gets nothing; `end()`
finishes its line, so a message printed after it (an error) stands on a line of its own.
No pygame here.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Iterator
from typing import TextIO, TypeVar

Progress = Callable[[float], None]
T = TypeVar("T")
BAR_WIDTH = 30          # characters between the brackets


class TerminalBar:
    """A one-line text bar redrawn in place with a carriage return."""

    def __init__(self, stream: TextIO, label: str = "exporting") -> None:
        self.stream, self.label = stream, label
        self.shown = -1          # the last percentage drawn: redraw only when it changes
        self.closed = False

    def __call__(self, fraction: float) -> None:
        fraction = min(max(float(fraction), 0.0), 1.0)
        percent = int(fraction * 100)
        if percent == self.shown or self.closed:
            return
        self.shown = percent
        filled = int(round(fraction * BAR_WIDTH))
        bar = "#" * filled + "." * (BAR_WIDTH - filled)
        self.stream.write(f"\r{self.label} [{bar}] {percent:3d}%")
        if percent >= 100:
            self.stream.write("\n")
            self.closed = True
        self.stream.flush()

    def end(self) -> None:
        """Close the bar's line if it is still open (the job stopped before 100 %)."""
        if self.shown >= 0 and not self.closed:
            self.stream.write("\n")
            self.stream.flush()
        self.closed = True


def terminal_bar(label: str = "exporting", stream: TextIO | None = None) -> Progress | None:
    """A text bar on stderr when it is a terminal, else None (no output at all)."""
    stream = stream if stream is not None else sys.stderr
    isatty = getattr(stream, "isatty", None)
    return TerminalBar(stream, label) if isatty is not None and isatty() else None


def tracked(items: Iterable[T], count: int, progress: Progress | None,
            start: float = 0.0, end: float = 1.0) -> Iterator[T]:
    """Yield the items, reporting start..end of the way as each one is done."""
    span = end - start
    for done, item in enumerate(items, 1):
        yield item
        if progress is not None:
            progress(start + span * min(done / max(count, 1), 1.0))


def scaled(progress: Progress, start: float, end: float) -> Progress:
    """A callback reporting 0..1 of a part of the job as start..end of the whole."""
    def report(fraction: float) -> None:
        progress(start + (end - start) * fraction)
    return report
