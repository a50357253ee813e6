"""Issue 16: the moves look as drawn (each fix measured on hand-made Motions)."""

from __future__ import annotations

import dataclasses

import pytest

from doodles.config import default_config
from doodles.motion.synth import planning
from tests.synth_helpers import GROUND_Y, motion, run


def _top(frames, index: int = 0):
    """The frame where the CoM peaks during motion `index` (screen y: smallest)."""
    rows = [f for f in frames if f.motion_index == index]
    return min(rows, key=lambda f: f.com[1])


def _lowest(frame) -> float:
    return max(p[1] for p in frame.joints.values())


@pytest.mark.parametrize("kind,x0,x1,height", [
    ("jump", 300, 460, 100), ("jump", 460, 300, 100), ("jump", 300, 500, 160),
    ("jump", 300, 420, 240), ("leap", 300, 520, 150), ("hop", 300, 360, 60),
    ("jump-stomp", 300, 420, 200)])
def test_the_feet_clear_the_drawn_apex(kind, x0, x1, height):
    """At the top of the jump the body's lowest point is at the drawn apex (within 3 px)."""
    m = motion(kind, x0, x1, height, 0.9)
    top = _top(run([m]))
    assert abs(_lowest(top) - (GROUND_Y - height)) <= 3.0


def test_a_higher_arc_is_a_higher_jump():
    """Every apex between the jump threshold and the standing CoM height no longer
    gives the same small hop: 100 px and 140 px arcs lift the feet 100 and 140 px."""
    lows = [_lowest(_top(run([motion("jump", 300, 460, h, 0.9)]))) for h in (100, 140)]
    assert lows[0] - lows[1] == pytest.approx(40.0, abs=4.0)


def test_thesis_mode_puts_the_com_at_the_apex(monkeypatch):
    """config.yaml motion.jump_apex: com is the thesis's reading (A.1): the CoM peaks there."""
    base = default_config()
    com_mode = dataclasses.replace(base, motion=dataclasses.replace(base.motion, jump_apex="com"))
    monkeypatch.setattr(planning, "default_config", lambda: com_mode)
    m = motion("jump", 300, 500, 300, 0.9)
    top = _top(run([m]))
    assert abs(top.com[1] - m.apex[1]) <= 3.0
    assert _lowest(top) > m.apex[1] + 60          # the feet far below the drawn apex


def _moonwalk(a0, a1, l1, a2, duration=1.4):
    """A moonwalk as parsed: arc a0 -> a1, line a1 -> l1, arc l1 -> a2 (screen x)."""
    m = motion("moonwalk", a0, a2, 20, duration)
    return dataclasses.replace(m, parts=(("arc", a0, a1), ("line", a1, l1), ("arc", l1, a2)))


@pytest.mark.parametrize("a0,a1,l1,a2", [
    (200, 290, 259, 328),          # the corpus's: arcs outweigh the line, net forward
    (1094, 1004, 1040, 950),       # the same drawn leftwards
    (400, 440, 330, 360),          # net backward, a long drag
])
def test_the_moonwalk_travels_back_by_its_line(a0, a1, l1, a2):
    """Thesis A.4: each arc a heel lift in place, the line a drag back by its length."""
    m = _moonwalk(a0, a1, l1, a2)
    frames = run([m])
    start = (frames[0].joints["toe_l"][0] + frames[0].joints["toe_r"][0]) / 2
    end = (frames[-1].joints["toe_l"][0] + frames[-1].joints["toe_r"][0]) / 2
    assert end - start == pytest.approx(l1 - a1, abs=3.0)
    # never forward of the start (against the drag)
    back = 1.0 if l1 > a1 else -1.0
    for f in frames:
        for side in ("l", "r"):
            assert (f.joints[f"toe_{side}"][0] - start) * back >= -3.0
