"""Imports go one way (issue 15, Deliver 4): read with ast, every import checked.

From the bottom: core types and settings; sketch and character; motion; 3D (world); io;
services (analyse, simulate, frames of a session); render; app; the command line and
main.py. A module may import its own layer and the ones below it, never one above, and
the runtime imports between modules have no cycle. Imports inside functions count (they
run too); imports under `if TYPE_CHECKING:` do not (they never run).

An exception would be listed in KNOWN with its reason (there are none left); the test
also fails when a listed one is gone, so the list only shrinks.
"""

from __future__ import annotations

import ast
from functools import cache, lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "doodles"
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("core", ("doodles", "doodles.errors", "doodles.config", "doodles.places")),
    ("sketch and character", ("doodles.sketch", "doodles.character")),
    ("motion", ("doodles.motion",)),
    ("3D", ("doodles.world",)),
    ("io", ("doodles.io",)),
    ("services", ("doodles.pipeline", "doodles.services")),
    ("render", ("doodles.render",)),
    ("app", ("doodles.app",)),
    ("command line", ("doodles.cli", "main")),
)
NO_PYGAME = ("doodles.sketch", "doodles.character", "doodles.motion")

# (importing module, imported module): why it is still so. Empty since issue 15: an
# entry is a debt with its reason, never a way to let a new upward import in.
KNOWN: dict[tuple[str, str], str] = {}


def layer_of(module: str) -> int | None:
    """The layer index of a module of ours (None: not ours)."""
    best: tuple[int, int] | None = None
    for rank, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if module == prefix or (prefix != "doodles" and module.startswith(prefix + ".")):
                if best is None or len(prefix) > best[1]:
                    best = (rank, len(prefix))
    return None if best is None else best[0]


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_type_checking(node: ast.If) -> bool:
    return "TYPE_CHECKING" in ast.unparse(node.test)


@cache        # every test reads the same files: each is parsed once
def imports_of(path: Path) -> list[tuple[str, int, bool]]:
    """(imported module, line, inside a function) for every import that can run."""
    module = module_name(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out: list[tuple[str, int, bool]] = []

    def target(base: str, name: str) -> str:
        full = f"{base}.{name}" if base else name
        as_file = ROOT / (full.replace(".", "/") + ".py")
        return full if as_file.exists() or (ROOT / full.replace(".", "/")).is_dir() else base

    def walk(node: ast.AST, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                for rest in child.orelse:
                    walk(rest, in_function)
                continue
            if isinstance(child, ast.Import):
                out.extend((a.name, child.lineno, in_function) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                base = child.module or ""
                if child.level:
                    up = package.split(".")[:len(package.split(".")) - child.level + 1]
                    base = ".".join(up + ([child.module] if child.module else []))
                out.extend((target(base, a.name), child.lineno, in_function)
                           for a in child.names)
            else:
                walk(child, in_function or isinstance(child, (ast.FunctionDef,
                                                              ast.AsyncFunctionDef)))
    walk(ast.parse(path.read_text(encoding="utf-8")), False)
    return out


def sources() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py")) + [ROOT / "main.py"]


@lru_cache(maxsize=1)
def against_the_layers() -> dict[tuple[str, str], str]:
    """(importer, imported) -> 'file:line' of every import that runs upwards."""
    found: dict[tuple[str, str], str] = {}
    for path in sources():
        me = layer_of(module_name(path))
        for imported, line, _ in imports_of(path):
            them = layer_of(imported)
            if me is not None and them is not None and them > me:
                found.setdefault((module_name(path), imported),
                                 f"{path.relative_to(ROOT)}:{line}")
    return found


def test_no_import_runs_against_the_layers():
    found = against_the_layers()
    new = {pair: where for pair, where in found.items() if pair not in KNOWN}
    assert not new, "imports against the layers (" + " < ".join(n for n, _ in LAYERS) + "): " \
        + "; ".join(f"{where}: {a} imports {b}" for (a, b), where in sorted(new.items()))


def test_every_known_exception_still_exists():
    """A fixed one leaves KNOWN, so the list cannot hide a new import of the same pair."""
    gone = sorted(set(KNOWN) - set(against_the_layers()))
    assert not gone, f"fixed, take them out of KNOWN: {gone}"


def test_no_import_cycle_between_modules():
    """Module-level imports (what runs at import time) form no cycle."""
    modules = {module_name(p): p for p in sources()}

    def ours(name: str) -> str | None:
        while name and name not in modules:
            name = name.rpartition(".")[0]
        return name or None

    graph = {m: {t for t in (ours(i) for i, _, inside in imports_of(p) if not inside)
                 if t is not None and t != m and t != "doodles"}
             for m, p in modules.items()}
    state: dict[str, int] = {}          # 1: on the path, 2: done
    path: list[str] = []

    def visit(m: str) -> None:
        state[m] = 1
        path.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                cycle = path[path.index(t):] + [t]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if t not in state:
                visit(t)
        path.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)


def test_sketch_character_and_motion_never_import_pygame():
    bad = [f"{p.relative_to(ROOT)}:{line}" for p in sources()
           if module_name(p).startswith(NO_PYGAME)
           for imported, line, _ in imports_of(p) if imported.split(".")[0] == "pygame"]
    assert not bad, f"pygame imported below the renderer: {bad}"


def test_the_reader_sees_what_it_must():
    """The checker itself: a relative import, one in a function, one under TYPE_CHECKING."""
    found = {(i, inside) for i, _, inside in imports_of(PACKAGE / "motion" / "simulate.py")}
    assert ("doodles.motion.types", False) in found
    assert not any(i.startswith("doodles.world") for i, _ in found)  # TYPE_CHECKING only
    cheat = {i for i, _, _ in imports_of(PACKAGE / "app" / "cheat.py")}
    assert "doodles.app.samples" in cheat and "doodles.app.draw_screen" not in cheat
    sketch = [(i, inside) for i, _, inside in imports_of(PACKAGE / "character" / "sketch.py")]
    assert ("doodles.character.sketch_links", True) in sketch
    assert layer_of("doodles.world.goals") == 3 and layer_of("doodles") == 0
    assert layer_of("doodles.app.cheat") == 7 and layer_of("numpy") is None
