"""Faults during saves (issue 13, "must show"): kill -9, a full disk, a read-only folder.

    python bench/faults.py [--kills 100] [--seed 1] [--kinds session,autosave,gif]

(a) kill -9: a child process writes one file over and over (a session with
    doodles.io.session.save_session; the app's autosave text, doodles.app.store.AutosaveText
    through doodles.io.atomic.write_atomic; a GIF with `python main.py export`), and is
    killed with SIGKILL at a random moment. After each kill the file must load and be, byte
    for byte, one whole version the child was writing (the old or the new one), never torn.
    Temporary files a kill leaves are counted, and doodles.io.atomic.clean_stale_temps must
    remove every one of them.
(b) a full disk: a 64 KiB tmpfs (`mount -t tmpfs -o size=64k`; needs root), an old file in
    it, then a version too big to fit: the message must be one friendly line (it says the
    disk is full), the old file must be unchanged, and no temporary file may be left.
(c) a read-only folder: the same tmpfs remounted read-only (root ignores permissions, so a
    chmod would prove nothing): the same three promises, the line says it is read-only.
(b) and (c) are skipped, with a line saying so, when mount is not permitted.

Prints one row per check and exits 1 if any promise was broken (a bench, not a test; the
fast version of (a) is tests/test_save_faults.py).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

from doodles.errors import DataError  # noqa: E402
from doodles.io.atomic import TEMP_SUFFIX, clean_stale_temps, write_atomic  # noqa: E402
from doodles.io.session import Session, load_session, save_session  # noqa: E402

KINDS = ("session", "autosave", "gif")
TEMP_MARKS = (TEMP_SUFFIX, ".part", ".tmp")     # ours, and the names of older writers


# --- the versions a writer writes: each one whole, each one different -------------------

def version_session(i: int) -> Session:
    """Version i: a stroke whose length and numbers depend on i (a few KB to ~300 KB; within
    the session guards: under MAX_POINTS points and MAX_DRAWING_S of drawing)."""
    n = 200 + (i * 7919) % 10_000
    points = tuple((200.0 + k * 0.05, 620.0 - (k * i) % 97, k / 200.0) for k in range(n))
    return Session(strokes=(points, ((float(i), 600.0, 0.0),)))


@dataclass(frozen=True)
class Record:
    """What AutosaveText reads of a stroke (the app's StrokeRecord has more)."""

    points: tuple


def version_autosave(i: int) -> str:
    from doodles.app.store import AutosaveText
    session = version_session(i)
    return AutosaveText().text(session.level, session.character,
                               tuple(Record(s) for s in session.strokes))


def version_of(path: Path) -> int:
    """The i of the version in a session or autosave file (the last stroke's x)."""
    return int(load_session(path).strokes[-1][0][0])


# --- (a) kill -9 ------------------------------------------------------------------------

def child(kind: str, target: Path, first: int) -> None:
    """Write versions first, first + 1, ... to target until killed; say "ready" first."""
    version_autosave(0)                       # its imports done before the clock starts
    print("ready", flush=True)
    i = first
    while True:
        if kind == "session":
            save_session(version_session(i), target)
        else:
            write_atomic(target, version_autosave(i))
        i += 1


def child_inside(target: Path) -> None:
    """Stop inside atomic_writer, half the new bytes written, and wait to be killed."""
    from doodles.io.atomic import atomic_writer
    with atomic_writer(target) as out:
        out.write("half of a new version")
        out.flush()
        print("inside", flush=True)
        time.sleep(60)


def kill_inside_write(target: Path) -> list[str]:
    """kill -9 a writer in the middle of its write: the temporary files it left."""
    proc = subprocess.Popen([sys.executable, __file__, "--child", "inside", str(target), "0"],
                            stdout=subprocess.PIPE, cwd=ROOT)
    try:
        assert proc.stdout.readline().strip() == b"inside"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.stdout.close()
    return temps_in(target.parent)


@dataclass
class KillStats:
    kind: str
    kills: int = 0
    whole: int = 0                 # the file was one whole version each time
    torn: list = field(default_factory=list)
    versions_seen: set = field(default_factory=set)
    temps_left: int = 0            # temporary files a kill left behind
    temps_cleaned: int = 0         # ... that clean_stale_temps removed
    temps_kept: int = 0            # ... that it did not (must be 0)

    def row(self) -> str:
        ok = not self.torn and self.whole == self.kills and self.temps_kept == 0
        return (f"kill -9 {self.kind:<9} kills {self.kills:>4}  whole {self.whole:>4}  "
                f"torn {len(self.torn):>2}  versions {len(self.versions_seen):>4}  "
                f"temps left {self.temps_left:>3} cleaned {self.temps_cleaned:>3} "
                f"kept {self.temps_kept:>2}  {'ok' if ok else 'BROKEN'}")

    @property
    def ok(self) -> bool:
        return not self.torn and self.whole == self.kills and self.temps_kept == 0


def temps_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if any(m in p.name for m in TEMP_MARKS))


def count_and_clean(folder: Path, stats: KillStats) -> None:
    left = temps_in(folder)
    stats.temps_left += len(left)
    clean_stale_temps(folder)
    kept = temps_in(folder)
    stats.temps_cleaned += len(left) - len(kept)
    stats.temps_kept += len(kept)
    for name in kept:           # so the next round counts only its own
        (folder / name).unlink()


def kill_writer(kind: str, folder: Path, kills: int, rng: random.Random,
                max_delay_s: float = 0.4) -> KillStats:
    """Kill a child writing sessions (or autosaves) `kills` times; check the file each time."""
    target = folder / ("a.yaml" if kind == "session" else "autosave.json")
    save_session(version_session(0), target)
    stats, first = KillStats(kind), 1
    for _ in range(kills):
        proc = subprocess.Popen([sys.executable, __file__, "--child", kind, str(target),
                                 str(first)], stdout=subprocess.PIPE, cwd=ROOT)
        proc.stdout.readline()                 # imports done: the writing starts now
        time.sleep(rng.uniform(0, max_delay_s))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.stdout.close()
        stats.kills += 1
        try:
            i = version_of(target)
            expected = (expected_bytes(kind, i, folder) if i else None)
            if i and target.read_bytes() != expected:
                raise ValueError(f"version {i} differs from what was written")
            stats.whole += 1
            stats.versions_seen.add(i)
            first = max(first, i) + 1          # the next child writes newer versions
        except (DataError, ValueError, OSError) as exc:
            stats.torn.append(f"{target.name}: {exc}")
            save_session(version_session(0), target)
        count_and_clean(folder, stats)
    return stats


def expected_bytes(kind: str, i: int, folder: Path) -> bytes:
    if kind == "autosave":
        return version_autosave(i).encode("utf-8")
    scratch = folder / "scratch" / "a.yaml"
    scratch.parent.mkdir(exist_ok=True)
    save_session(version_session(i), scratch)
    return scratch.read_bytes()


def export_gif(session: Path, out: Path, size: str = "320x180") -> subprocess.Popen:
    return subprocess.Popen([sys.executable, str(ROOT / "main.py"), "export", str(session),
                             "--out", str(out), "--size", size], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def kill_gif_export(folder: Path, kills: int, rng: random.Random) -> KillStats:
    """Kill `main.py export x.gif` at random moments; the GIF is always the old or the new."""
    sources, versions = [], []
    for name in ("walk", "demo"):
        sources.append(ROOT / "doodles" / "data" / "sessions" / f"{name}.yaml")
        out = folder / "version" / f"{name}.gif"
        out.parent.mkdir(exist_ok=True)
        began = time.monotonic()
        proc = export_gif(sources[-1], out)
        _, err = proc.communicate()
        if proc.returncode:
            raise SystemExit(f"export of {name} failed: {err.decode(errors='replace')}")
        versions.append((out.read_bytes(), time.monotonic() - began))
    target = folder / "a.gif"
    target.write_bytes(versions[0][0])
    stats, current = KillStats("gif"), 0
    for _ in range(kills):
        new = 1 - current
        proc = export_gif(sources[new], target)
        time.sleep(rng.uniform(0, versions[new][1] * 1.2))   # now and then after it is done
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
        stats.kills += 1
        data = target.read_bytes()
        if data in (versions[current][0], versions[new][0]):
            stats.whole += 1
            current = 0 if data == versions[0][0] else 1
            stats.versions_seen.add(current)
        else:
            stats.torn.append(f"a.gif: {len(data)} bytes, neither version")
            target.write_bytes(versions[current][0])
        count_and_clean(folder, stats)
    return stats


# --- (b) a full disk and (c) a read-only folder -----------------------------------------

@dataclass
class FaultResult:
    fault: str
    kind: str
    ok: bool
    message: str

    def row(self) -> str:
        return f"{self.fault:<10} {self.kind:<9} {'ok' if self.ok else 'BROKEN':<7} {self.message}"


def mount_tmpfs(folder: Path) -> str:
    """'' when mounted, else why not."""
    if os.name != "posix" or not hasattr(os, "geteuid") or os.geteuid() != 0:
        return "not root"
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(folder)],
                          capture_output=True, text=True)
    return "" if done.returncode == 0 else (done.stderr.strip() or "mount failed")


def try_write(kind: str, target: Path) -> str:
    """Write a version too big for 64 KiB; the one-line problem, or '' if it was written."""
    big = version_session(29)          # 29 -> ~9,900 points, ~250 KB: far more than 64 KiB
    if kind == "gif":
        proc = export_gif(ROOT / "doodles" / "data" / "sessions" / "demo.yaml", target,
                          "960x540")
        _, err = proc.communicate()
        text = err.decode("utf-8", "replace").strip()
        return text if proc.returncode else ""
    try:
        if kind == "session":
            save_session(big, target)
        else:
            write_atomic(target, version_autosave(29))
    except DataError as exc:
        return str(exc)
    return ""


def check_fault(fault: str, folder: Path, kinds: tuple[str, ...],
                old: dict[str, bytes]) -> list[FaultResult]:
    word = {"full disk": "full", "read-only": "read-only"}[fault]
    results = []
    for kind in kinds:
        target = folder / {"session": "a.yaml", "autosave": "autosave.json",
                           "gif": "a.gif"}[kind]
        message = try_write(kind, target)
        problems = []
        if not message:
            problems.append("no error")
        elif len(message.splitlines()) != 1 or "Traceback" in message:
            problems.append(f"{len(message.splitlines())} lines")
        elif word not in message or str(target.name) not in message:
            problems.append(f"does not name {target.name} and say '{word}'")
        if target.read_bytes() != old[kind]:
            problems.append("the old file changed")
        left = temps_in(folder)
        if left:
            problems.append(f"temporary files left: {left}")
        first = message.splitlines()[0] if message else ""
        results.append(FaultResult(fault, kind, not problems,
                                   "; ".join(problems + [repr(first[:160])])))
    return results


def disk_faults(kinds: tuple[str, ...]) -> list[FaultResult] | str:
    """(b) then (c) on one tmpfs; a string saying why they were skipped."""
    folder = Path(tempfile.mkdtemp(prefix="doodles-faults-tmpfs-"))
    why = mount_tmpfs(folder)
    if why:
        folder.rmdir()
        return f"full disk and read-only folder: skipped (cannot mount a tmpfs: {why})"
    try:
        old = {}
        for kind, name in (("session", "a.yaml"), ("autosave", "autosave.json"),
                           ("gif", "a.gif")):
            if kind == "gif":
                (folder / name).write_bytes(b"GIF89a an old picture")
            else:
                save_session(version_session(0), folder / name)
            old[kind] = (folder / name).read_bytes()
        results = check_fault("full disk", folder, kinds, old)
        done = subprocess.run(["mount", "-o", "remount,ro", str(folder)], capture_output=True,
                              text=True)
        if done.returncode:
            return results + [FaultResult("read-only", "-", False,
                                          f"skipped: remount failed: {done.stderr.strip()}")]
        return results + check_fault("read-only", folder, kinds, old)
    finally:
        subprocess.run(["umount", str(folder)], capture_output=True)
        folder.rmdir()


# --- main -------------------------------------------------------------------------------

def run_kills(kinds: tuple[str, ...], kills: int, seed: int,
              report: Callable[[str], None] = print) -> list[KillStats]:
    rng = random.Random(seed)
    out = []
    for kind in kinds:
        with tempfile.TemporaryDirectory(prefix=f"doodles-faults-{kind}-") as tmp:
            began = time.monotonic()
            if kind == "gif":
                stats = kill_gif_export(Path(tmp), kills, rng)
            else:
                stats = kill_writer(kind, Path(tmp), kills, rng)
            report(f"{stats.row()}  ({time.monotonic() - began:.0f} s)")
            for problem in stats.torn[:5]:
                report(f"    torn: {problem}")
            out.append(stats)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kills", type=int, default=100, help="kills per kind of writer")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--kinds", default=",".join(KINDS),
                        help="comma-separated: " + ", ".join(KINDS))
    parser.add_argument("--child", nargs=3, metavar=("KIND", "TARGET", "FIRST"),
                        help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child and args.child[0] == "inside":
        child_inside(Path(args.child[1]))
        return 0
    if args.child:
        child(args.child[0], Path(args.child[1]), int(args.child[2]))
        return 0
    kinds = tuple(k for k in args.kinds.split(",") if k)
    unknown = set(kinds) - set(KINDS)
    if unknown:
        parser.error(f"unknown kinds: {', '.join(sorted(unknown))}")
    stats = run_kills(kinds, args.kills, args.seed)
    disk = disk_faults(kinds)
    if isinstance(disk, str):
        print(disk)
        disk = []
    for result in disk:
        print(result.row())
    broken = [s.kind for s in stats if not s.ok] + [f"{r.fault} {r.kind}" for r in disk
                                                    if not r.ok]
    print(json.dumps({"kills": {s.kind: s.kills for s in stats}, "broken": broken}))
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
