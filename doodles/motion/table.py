"""The README's table of motions, written from the controller files (never by hand).

`python tools/motion_table.py` prints it; `--write` puts it into README.md between the
markers; tests/test_motion_table.py fails when the README and the files differ.
"""

from __future__ import annotations

from doodles.motion.synth.registry import Registry

BEGIN = "<!-- motions: written by tools/motion_table.py from doodles/controllers/ -->"
END = "<!-- end of motions -->"


def motion_table(registry: Registry) -> str:
    """One row per motion in the registry's order: its doodles, tags and sound."""
    rows = ["| motion | doodles (gestures: conditions) | tags | sound |", "|---|---|---|---|"]
    for spec in registry.specs:
        doodles = "; or ".join(t.describe() for t in spec.triggers)
        tags = ", ".join(sorted(spec.tags)) or "-"
        rows.append(f"| `{spec.motion}` | {doodles} | {tags} | {spec.sound} |")
    return "\n".join(rows)


def with_table(text: str, registry: Registry) -> str:
    """text (the README) with the part between BEGIN and END replaced by the table."""
    head, sep, rest = text.partition(BEGIN)
    _, sep2, tail = rest.partition(END)
    if not sep or not sep2:
        raise ValueError(f"the markers {BEGIN!r} and {END!r} are not both there")
    return f"{head}{BEGIN}\n{motion_table(registry)}\n{END}{tail}"
