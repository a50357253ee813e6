"""Saving and opening sessions from the app: a folder of files, atomic writes, autosave.

Writes happen on one background thread so the frame never waits for the disk; each
write is atomic (doodles.io.session: a temporary file, fsync, os.replace), so killing the
program mid-save leaves the previous file whole. The autosave after every stroke is JSON
built from text cached per stroke: its cost does not grow with the session's length.
"""

from __future__ import annotations

import json
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from doodles.errors import DataError
from doodles.io.atomic import write_atomic
from doodles.io.session import FORMAT, VERSION, Session, load_session, save_session

from .live import StrokeRecord

AUTOSAVE_NAME = "autosave.json"
SESSION_SUFFIXES = (".yaml", ".yml", ".json")


@dataclass(frozen=True)
class Entry:
    path: Path
    modified: float


def list_sessions(folder: Path, limit: int = 24) -> list[Entry]:
    """Session files in folder, newest first (autosave included)."""
    if not folder.is_dir():
        return []
    entries = []
    for path in folder.iterdir():
        if (
            path.suffix.lower() in SESSION_SUFFIXES
            and path.is_file()
            and not path.name.startswith(".")
        ):
            try:
                entries.append(Entry(path, path.stat().st_mtime))
            except OSError:
                continue
    entries.sort(key=lambda e: (-e.modified, e.path.name))
    return entries[:limit]


def open_session(path: Path) -> Session:
    """load_session; a DataError says what is wrong in one line."""
    return load_session(path)


class AutosaveText:
    """The autosave file's JSON, with each stroke's text made once and reused."""

    def __init__(self) -> None:
        self._cache: dict[int, tuple[StrokeRecord, str]] = {}

    def text(self, level: str, character: str, strokes: tuple[StrokeRecord, ...],
             mode: str = "2d", camera: dict | None = None) -> str:
        parts, keep = [], {}
        for record in strokes:
            cached = self._cache.get(id(record))
            if cached is None or cached[0] is not record:
                points = [[round(float(v), 6) for v in p] for p in record.points]
                cached = (record, json.dumps(points, allow_nan=False, separators=(",", ":")))
            keep[id(record)] = cached
            parts.append(cached[1])
        self._cache = keep
        head = json.dumps(
            {
                "format": FORMAT,
                "version": VERSION,
                "level": level,
                "character": character,
                "mode": mode,
                **({"camera": camera} if camera is not None else {}),
            }
        )
        return head[:-1] + ', "strokes": [' + ",".join(parts) + "]}\n"


class Saver:
    """One background writer; report(ok, path, problem) is called from that thread."""

    def __init__(self, report: Callable[[bool, Path, str], None]) -> None:
        self.report = report
        self.jobs: queue.Queue = queue.Queue()
        self.texts = AutosaveText()  # used on the saver's thread only
        self.thread = threading.Thread(target=self._work, name="saver", daemon=True)
        self.thread.start()

    def save_session(self, session: Session, path: Path, quiet: bool = False) -> None:
        self.jobs.put(("session", session, path, quiet))

    def autosave(
        self,
        level: str,
        character: str,
        strokes: tuple[StrokeRecord, ...],
        path: Path,
        mode: str = "2d",
        camera: dict | None = None,
    ) -> None:
        """Quietly write the strokes (the text is made on the saver's thread; anything with
        `.points` rows of x, y, t will do, each stroke's text made once)."""
        self.jobs.put(("autosave", (level, character, strokes, mode, camera), path, True))

    def close(self, timeout_s: float = 5.0) -> None:
        """Finish the saves already asked for, then stop."""
        self.jobs.put(None)
        self.thread.join(timeout_s)

    def _work(self) -> None:
        while True:
            job = self.jobs.get()
            if job is None:
                return
            kind, payload, path, quiet = job
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                if kind == "session":
                    save_session(payload, path)
                else:
                    write_atomic(path, self.texts.text(*payload))
                ok, problem = True, ""
            except (DataError, OSError) as exc:
                ok, problem = False, str(exc)
            if not (ok and quiet):
                self.report(ok, path, problem)


def new_save_path(folder: Path) -> Path:
    """sessions/doodle-YYYYMMDD-HHMMSS.yaml, never overwriting another save."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    path = folder / f"doodle-{stamp}.yaml"
    n = 2
    while path.exists():
        path = folder / f"doodle-{stamp}-{n}.yaml"
        n += 1
    return path
