"""The 3D turn is paced from the governor's trial samples, not by posing the motion again.

The turn paced by the body (doodles/world/place3d.py, Turn.paced) needs the motion's joints
over the first half of it. It used to pose them again, every 1/120 s, in the frame the turn
was first shown: 10-85 ms of one frame in the live 3D app (bench/frame.py --3d: the busy
scene's slowest frame 47 -> 100 ms CPU). The trial (governor.trial) has posed the same
motion at two samples a 60 fps frame already; run.sampled keeps them. The turn reads those
and must land where the paced turn landed (bench/landing3d.py: the same figures).
"""

from __future__ import annotations

import numpy as np
import pytest

from doodles.io.session import load_session
from doodles.motion.synth.fsm import ControllerRun
from doodles.services.simulate import simulate_session
from doodles.world import perform3d
from doodles.world.place3d import PACE_STEP_S, Turn

SESSIONS = "doodles/data/sessions/"


def test_a_3d_turn_poses_nothing_when_it_starts(monkeypatch):
    evaluated = {"all": 0, "in_turns": 0}
    turns = {"n": 0}
    in_turn = {"now": False}
    evaluate, turn_of = ControllerRun.evaluate, perform3d.Where3D._turn_of

    def counted(self, *args, **kwargs):
        evaluated["all"] += 1
        evaluated["in_turns"] += in_turn["now"]
        return evaluate(self, *args, **kwargs)

    def watched(self, act):
        turns["n"] += 1
        in_turn["now"] = True
        try:
            return turn_of(self, act)
        finally:
            in_turn["now"] = False

    monkeypatch.setattr(ControllerRun, "evaluate", counted)
    monkeypatch.setattr(perform3d.Where3D, "_turn_of", watched)
    simulate_session(load_session(SESSIONS + "demo3d.yaml"), fps=60)
    assert turns["n"] >= 5                   # the session turns, and each turn was paced
    assert evaluated["all"] > 1000           # (the synthesis itself posed them)
    assert evaluated["in_turns"] == 0        # ... from the samples it already had


@pytest.mark.parametrize("turn_deg", [30.0, 120.0, 175.0])
def test_a_turn_paced_on_given_times_is_the_turn_on_the_even_grid(turn_deg):
    """Turn.paced's times (the trial's samples) on the even 1/120 s grid give exactly the
    turn of the grid it assumed before: the pacing is the same rule, its step's length
    read off the samples."""
    rng = np.random.default_rng(7)
    n = 70
    joints = np.cumsum(rng.normal(0.0, 2.0, size=(n, 19, 2)), axis=0) + 400.0
    sides = rng.uniform(-12.0, 12.0, size=19)
    args = (1.0, 1.0 + n * PACE_STEP_S * 1.6, 0.0, np.radians(turn_deg), joints, sides,
            400.0, 112.0)
    plain = Turn.paced(*args)
    timed = Turn.paced(*args, times=1.0 + PACE_STEP_S * np.arange(n))
    assert plain.times == pytest.approx(timed.times, abs=1e-12)
    assert plain.shares == pytest.approx(timed.shares, abs=1e-12)
    assert timed.at(timed.times[-1]) == pytest.approx(np.radians(turn_deg))


def test_a_turn_on_uneven_samples_keeps_the_bar():
    """A sliver of a first step (the trial's first sample is at 0, its next on the 60 fps
    grid) gets the bar's share of its own length, not a whole step's."""
    n = 60
    at = np.concatenate(([0.0], 0.001 + PACE_STEP_S * np.arange(n - 1)))
    joints = np.zeros((n, 1, 2))
    joints[:, 0, 0] = 400.0 + 50.0              # one joint 50 px off the pivot, at rest
    turn = Turn.paced(0.0, 2.0, 0.0, 3.0, joints, np.zeros(1), 400.0, 112.0, times=at)
    heading = np.array([turn.at(t) for t in at])
    swept = np.abs(np.diff(heading)) * 50.0                      # px each step
    bar = (40.0 / 112.0) * 112.0 * 60.0 * np.diff(at)            # px each step at the bar
    assert np.all(swept <= bar + 1e-9)
    assert heading[-1] == pytest.approx(3.0)
