"""tests/synth_helpers.performed: the shared performances (issue 11) are perform's own,
computed once per test file, and no test can change what the next one is given."""

from __future__ import annotations

import synth_helpers
from synth_helpers import CHARACTER, SCENE, chain, performed

from doodles.motion.simulate import perform

MOVES = chain(("walk", 200, 290, 30, 0.6), ("jump", 290, 450, 120, 0.9))


def test_performed_is_perform_and_synthesises_once(monkeypatch):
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
