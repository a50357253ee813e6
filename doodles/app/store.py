"""Saving and opening sessions from the app: a folder of files, atomic writes, autosave.

Writes happen on one background thread so the frame never waits for the disk; each
write is atomic (doodles.io.session: a temporary file, fsync, os.replace), so killing the
program mid-save leaves the previous file whole. The autosave after every change is JSON
built from text cached per stroke: its cost does not grow with the session's length.

The autosave is the page as it is on screen, after every change (a stroke, undo, redo,
clear, open, another character, level or mode, a camera turn), so it is never behind.
The last few different pages are kept (issue 13): when a new autosave is not the old one
with strokes added (a clear, an undo, another level, a restart), the old ones move down
autosave.json -> autosave-1.json -> ... -> autosave-{AUTOSAVE_KEEP - 1}.json first, so a
mistaken clear or a damaged file never costs the work; they show in the Open sheet.
"""

from __future__ import annotations

import json
import os
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from doodles.errors import DataError
from doodles.io.atomic import WriteProblem, write_atomic
from doodles.io.session import FORMAT, VERSION, VERSION_CAST, Session, load_session, save_session

from .live import StrokeRecord

AUTOSAVE_NAME = "autosave.json"
AUTOSAVE_KEEP = 5  # autosave.json and autosave-1 ... autosave-4.json: the last pages that differ
SESSION_SUFFIXES = (".yaml", ".yml", ".json")


@dataclass(frozen=True)
class Entry:
    path: Path
    modified: float


def list_sessions(folder: Path, limit: int | None = 24) -> list[Entry]:
    """Session files in folder, newest first (autosave included); all of them when limit
    is None."""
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
    return entries if limit is None else entries[:limit]


def open_session(path: Path) -> Session:
    """load_session; a DataError says what is wrong in one line."""
    return load_session(path)


def autosave_paths(folder: Path) -> list[Path]:
    """The autosave and its older copies, newest first."""
    stem, suffix = AUTOSAVE_NAME.rsplit(".", 1)
    return [folder / AUTOSAVE_NAME] + [
        folder / f"{stem}-{n}.{suffix}" for n in range(1, AUTOSAVE_KEEP)
    ]


def rotate_autosaves(folder: Path) -> None:
    """Move each autosave one place down (the oldest goes): renames, each atomic, so a
    kill between two leaves every page in one file or another."""
    paths = autosave_paths(folder)
    for newer, older in zip(reversed(paths[:-1]), reversed(paths[1:]), strict=True):
        if newer.is_file():
            os.replace(newer, older)


def friendly(exc: BaseException) -> str:
    """What went wrong, in words for a parent: the problem without the path and the
    program's insides."""
    if isinstance(exc, DataError):
        text = exc.problem       # doodles.io.atomic: "cannot be saved (the disk is full)"
        for lead in ("cannot be saved over: ", "cannot be saved: "):
            text = text.removeprefix(lead)
        if text.startswith("cannot be saved (") and text.endswith(")"):
            text = text[len("cannot be saved ("):-1]
        return text
    if isinstance(exc, OSError):
        return exc.strerror or "the file could not be written"
    return "something went wrong while writing"


class AutosaveText:
    """The autosave file's JSON, with each stroke's text made once and reused."""

    def __init__(self) -> None:
        self._cache: dict[int, tuple[StrokeRecord, str]] = {}

    def text(self, level: str, character: str, strokes: tuple[StrokeRecord, ...],
             mode: str = "2d", camera: dict | None = None, cast: tuple[str, ...] = (),
             drives: tuple[int, ...] = ()) -> str:
        return joined(*self.page(level, character, strokes, mode, camera, cast, drives))

    def page(self, level: str, character: str, strokes: tuple[StrokeRecord, ...],
             mode: str = "2d", camera: dict | None = None, cast: tuple[str, ...] = (),
             drives: tuple[int, ...] = ()) -> tuple[str, tuple]:
        """The file's head (everything but the strokes) and each stroke's text; with a cast
        of several characters (version 2), each stroke's (text, character it drives)."""
        parts, keep = [], {}
        for record in strokes:
            cached = self._cache.get(id(record))
            if cached is None or cached[0] is not record:
                points = [[round(float(v), 6) for v in p] for p in record.points]
                cached = (record, json.dumps(points, allow_nan=False, separators=(",", ":")))
            keep[id(record)] = cached
            parts.append(cached[1])
        self._cache = keep
        who = {"version": VERSION_CAST, "level": level, "characters": list(cast)} \
            if len(cast) > 1 else {"version": VERSION, "level": level, "character": character}
        head = json.dumps(
            {
                "format": FORMAT,
                **who,
                "mode": mode,
                **({"camera": camera} if camera is not None else {}),
            }
        )
        if len(cast) > 1:
            return head, tuple(zip(parts, drives, strict=True))
        return head, tuple(parts)


def joined(head: str, parts: tuple) -> str:
    if parts and isinstance(parts[0], tuple):      # several characters: who drives each
        texts = ",".join(text for text, _ in parts)
        drives = ",".join(str(int(who)) for _, who in parts)
        return head[:-1] + ', "strokes": [' + texts + '], "drives": [' + drives + "]}\n"
    if head.find('"characters"') >= 0:
        return head[:-1] + ', "strokes": [], "drives": []}\n'
    return head[:-1] + ', "strokes": [' + ",".join(parts) + "]}\n"


def extends(old: tuple[str, tuple[str, ...]] | None, new: tuple[str, tuple[str, ...]]) -> bool:
    """Whether the new page is the old one with strokes added (or the old one was empty):
    then overwriting loses nothing; otherwise the old page is kept by a rotation."""
    if old is None:
        return False
    (old_head, old_parts), (head, parts) = old, new
    return not old_parts or (old_head == head and parts[: len(old_parts)] == old_parts)


class Saver:
    """One background writer; report(ok, path, problem) is called from that thread."""

    def __init__(self, report: Callable[[bool, Path, str], None]) -> None:
        self.report = report
        self.jobs: queue.Queue = queue.Queue()
        self.texts = AutosaveText()  # used on the saver's thread only
        self.written: tuple[str, tuple[str, ...]] | None = None  # the last autosave written
        self.autosave_problem = ""  # the last autosave failure reported (said once)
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
        cast: tuple[str, ...] = (),
        drives: tuple[int, ...] = (),
    ) -> None:
        """Quietly write the strokes (the text is made on the saver's thread; anything with
        `.points` rows of x, y, t will do, each stroke's text made once). cast and drives:
        a scene of several characters (session version 2)."""
        self.jobs.put(("autosave", (level, character, strokes, mode, camera, cast, drives),
                       path, True))

    def flush(self) -> None:
        """Wait until every save asked for so far is done (tests; the app never waits)."""
        self.jobs.join()

    def close(self, timeout_s: float = 5.0) -> None:
        """Finish the saves already asked for, then stop."""
        self.jobs.put(None)
        self.thread.join(timeout_s)

    def _work(self) -> None:
        while True:
            job = self.jobs.get()
            if job is None:
                self.jobs.task_done()
                return
            try:
                self._do(*job)
            finally:
                self.jobs.task_done()

    def _do(self, kind: str, payload, path: Path, quiet: bool) -> None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            if kind == "session":
                save_session(payload, path)
            else:
                self._autosave(payload, path)
            ok, problem = True, ""
        except Exception as exc:  # noqa: BLE001 - any failure is a message; the thread lives on
            ok, problem = False, friendly(exc)
        if kind == "autosave":
            if ok or problem == self.autosave_problem:
                self.autosave_problem = "" if ok else problem
                return  # an autosave's success is silent, and its failure said once
            self.autosave_problem = problem
        if not (ok and quiet):
            self.report(ok, path, problem)

    def _autosave(self, payload: tuple, path: Path) -> None:
        """Write the page; first keep the old one when this one is not it plus strokes
        (the first autosave of a run does not know the old file: it is kept too)."""
        page = self.texts.page(*payload)
        if page == self.written:
            return
        if not extends(self.written, page) and path.is_file():
            if self.written is not None or not _is_empty_page(path):
                try:
                    rotate_autosaves(path.parent)
                except OSError as exc:
                    raise WriteProblem(str(path), f"cannot be saved ({friendly(exc)})") from None
        write_atomic(path, joined(*page))
        self.written = page


def _is_empty_page(path: Path) -> bool:
    """An autosave of an empty page (nothing worth a place in the rotation)."""
    try:
        return path.stat().st_size < 4096 and not json.loads(path.read_text("utf-8"))["strokes"]
    except Exception:  # noqa: BLE001 - unreadable or odd: not known to be empty, keep it
        return False


def new_save_path(folder: Path) -> Path:
    """sessions/doodle-YYYYMMDD-HHMMSS.yaml, never overwriting another save."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    path = folder / f"doodle-{stamp}.yaml"
    n = 2
    while path.exists():
        path = folder / f"doodle-{stamp}-{n}.yaml"
        n += 1
    return path
