"""tests/synth_helpers.performed: the shared performances (issue 11) are perform's own,
computed once per test run (in a file, and across files and workers through the run's
folder), keyed by what is performed, and no test can change what the next one is given."""

from __future__ import annotations

import dataclasses

from doodles.motion.simulate import perform
from tests import synth_helpers
from tests.synth_helpers import CHARACTER, SCENE, chain, performed

MOVES = chain(("walk", 200, 290, 30, 0.6), ("jump", 290, 450, 120, 0.9))


def _counted(monkeypatch, tmp_path) -> list:
    """perform's calls from performed, with an empty run folder of its own."""
    calls: list = []

    def counted(*args, **kw):
        calls.append(args)
        return perform(*args, **kw)

    monkeypatch.setenv(synth_helpers.SHARED_ENV, str(tmp_path))
    monkeypatch.setattr(synth_helpers, "perform", counted)
    synth_helpers._PERFORMED.clear()
    return calls


def test_performed_is_perform_and_synthesises_once(monkeypatch, tmp_path):
    monkeypatch.setenv(synth_helpers.SHARED_ENV, str(tmp_path))
    calls = []

    def counted(*args, **kw):
        calls.append(args)
        return perform(*args, **kw)

    synth_helpers._PERFORMED.clear()
    monkeypatch.setattr(synth_helpers, "perform", counted)
    first, timings = performed(MOVES, recover=True)
    again, timings_again = performed(MOVES, recover=True)
    other, _ = performed(MOVES)                        # another key: no recovery
    assert len(calls) == 2
    want, want_timings = perform(MOVES, CHARACTER, SCENE, recover=True)
    assert [f.to_json() for f in first] == [f.to_json() for f in want]
    assert [f.to_json() for f in again] == [f.to_json() for f in want]
    assert timings == timings_again == want_timings
    assert len(other) < len(want)                      # (the recovery's frames)
    synth_helpers._PERFORMED.clear()


def test_a_test_changing_its_frames_changes_nobody_elses():
    frames, timings = performed(MOVES)
    before = frames[10].joints["head"]
    frames[10].joints["head"] = (0.0, 0.0)
    frames.clear()
    timings.clear()
    again, timings_again = performed(MOVES)
    assert again[10].joints["head"] == before and timings_again


def test_another_file_reads_the_performance_back_and_a_copied_character_is_the_same(
        monkeypatch, tmp_path):
    """A chain one test file performed is read back by the next (in this worker or the
    other: the run's folder), not synthesised again; the character is keyed by what it is
    (a copy is the same key, other bones another); what comes back is perform's own."""
    calls = _counted(monkeypatch, tmp_path)
    performed(MOVES)
    assert len(list(tmp_path.glob("*.pickle"))) == 1
    synth_helpers._PERFORMED.clear()                   # as the next file starts
    frames, timings = performed(MOVES, dataclasses.replace(CHARACTER))
    assert len(calls) == 1
    want, want_timings = perform(MOVES, CHARACTER, SCENE)
    assert [f.to_json() for f in frames] == [f.to_json() for f in want]
    assert timings == want_timings
    longer = CHARACTER.skeleton.lengths[:8] + tuple(v * 1.1 for v in CHARACTER.skeleton.lengths[8:])
    other = dataclasses.replace(CHARACTER, skeleton=dataclasses.replace(CHARACTER.skeleton,
                                                                        lengths=longer))
    performed(MOVES, other)
    assert len(calls) == 2
    synth_helpers._PERFORMED.clear()


def test_the_helpers_are_one_module_for_every_test_file():
    """Every file imports tests/synth_helpers.py as `tests.synth_helpers`: imported also as
    plain `synth_helpers` (tests/ is on sys.path too) it was a second module, with its own
    CHARACTER read from its file again and its own memory of performances, so a chain one
    file performed came back through the run's folder (a pickle read) instead of memory."""
    import re
    from pathlib import Path

    plain_import = re.compile(r"^\s*(from\s+synth_helpers\s+import|import\s+synth_helpers\b)",
                              re.MULTILINE)
    plain = []
    for path in sorted(Path(__file__).parent.glob("*.py")):
        text = path.read_text(encoding="utf-8")
        plain += [f"{path.name}:{text.count(chr(10), 0, m.start()) + 1}"
                  for m in plain_import.finditer(text)]
    assert not plain, f"import it as tests.synth_helpers: {plain}"


def test_the_runs_bytecode_folder_is_the_checkouts_own_and_outlives_the_run():
    """conftest's bytecode folder for the run's processes (issue 11): one per checkout and
    user, the same from run to run (each run's workers read back what the last compiled
    instead of compiling all of doodles and rewriting every test module again), outside
    the checkout, and writable by this user alone."""
    import os
    import stat
    from pathlib import Path

    import conftest
    folder = conftest._kept_pycache()
    assert folder is not None and folder == conftest._kept_pycache()
    assert not Path(folder).resolve().is_relative_to(conftest.REPO_ROOT)
    mode = Path(folder).stat()
    assert mode.st_uid == os.getuid() and stat.S_IMODE(mode.st_mode) == 0o700
