"""Session files: format motion-doodles-session, version 1 (SPEC; issue 2).

CONTRACT (shared by every module): the Session dataclass below. Loading, validation and
atomic saving are filled in by the io work.
"""

from __future__ import annotations

from dataclasses import dataclass

Stroke = tuple[tuple[float, float, float], ...]   # (x, y, t): screen px, y down; seconds


@dataclass(frozen=True)
class Session:
    level: str = "default"
    character: str = "default"
    mode: str = "2d"
    strokes: tuple[Stroke, ...] = ()
    version: int = 1
    camera: dict | None = None     # 3D mode only (issue 6)
