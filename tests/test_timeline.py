"""One timeline (issue 15, Deliver 3): `simulate`, the app and 3D play motions through
doodles/motion/timeline.py, and what it shows does not depend on how its preparation was
spread over frames (the app's budget) or on anything but the motions."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
from shapes import arc_chain

from doodles.io.character import read_character as load
from doodles.motion.simulate import frame_of, perform, timeline_2d
from doodles.motion.synth.recover import rest_controllers
from doodles.motion.synth.registry import controller_for, default_controllers
from doodles.services.scene import scene_for
from doodles.world.camera import Camera
from doodles.world.perform3d import foot_site, simulate_3d
from tests.synth_helpers import CHARACTER, SCENE, chain, performed

ROOT = Path(__file__).resolve().parent.parent
# two strokes: a walk into a slowed front flip and a leap, then a step far away
MOVES = chain(("walk", 200, 290, 30, 0.6), ("front-flip", 290, 520, 200, 0.3, 1),
              ("leap", 520, 700, 90, 0.5))
FAR = chain(("walk", 1000, 1090, 30, 0.6))[0]
STROKES = MOVES + [type(FAR)(FAR.kind, FAR.loops, 1.6, 2.2, FAR.start, FAR.end, FAR.apex,
                            FAR.direction, stroke=1)]


def test_the_poses_do_not_depend_on_the_preparation_budget():
    """Three poses of preparation a frame, the clock waiting for what is not ready: the
    same frames as `simulate` (all of it at once), only later on the wall clock."""
    want, timings = perform(STROKES, CHARACTER, SCENE, recover=True)
    assert any(t.stretch > 1.5 for t in timings) and timings[-1].travelled
    timeline = timeline_2d(CHARACTER, SCENE, STROKES[0].start[0])
    timeline.add(STROKES)
    waited = 0
    while timeline.start(3) is None:
        waited += 1
    got, k = [], 0
    while timeline.busy:
        reached, _ = timeline.play(k / 60, budget=3)
        if reached < k / 60:
            waited += 1                        # the next run is not ready: the clock waits
            continue
        if timeline.busy:
            got.append(frame_of(timeline.shown(k / 60)))
        k += 1
    assert waited > 10
    assert [f.to_json() for f in got] == [f.to_json() for f in want]
    assert timeline.timings == timings


def _of(states, names) -> bool:
    return all(any(s == n or s.startswith(n + "_") for n in names) for s in states)


def test_each_stroke_ends_in_a_recovery_to_standing():
    frames, timings = performed(STROKES, CHARACTER, SCENE, recover=True)
    names = {state.name for spec in rest_controllers().values() for state in spec.states}
    between = [f for f in frames if timings[2].t_end < f.t < timings[3].t_begin]
    assert between and all(f.motion is None for f in between)
    # the recovery's half second, then (the next stroke is far) the jump to its start
    recovering = {f.state for f in between if f.t < timings[2].t_end + 0.45}
    assert recovering and _of(recovering, names)
    jumping = {f.state for f in between if f.t > timings[2].t_end + 0.55}
    jump = {state.name for state in controller_for("jump", default_controllers()).states}
    assert jumping and _of(jumping, jump) and not _of(jumping, names)
    assert timings[3].travelled and timings[3].t_begin > timings[2].t_end + 0.9
    after = {f.state for f in frames if f.t > timings[3].t_end and f.motion is None}
    assert after and _of(after, names)                      # the last stroke's recovery


def test_3d_gets_the_recovery_to_standing_too():
    """A zig-zag of steps lands with its feet apart; in 3D as in 2D the character then
    steps its feet together and stands (issue 16's recovery, from the same timeline)."""
    character = load("default")
    zigzag = arc_chain([(300, 665), (420, 620), (540, 665), (660, 620), (780, 665)], 45, 0.45)
    result = simulate_3d([zigzag], character, scene_for(), Camera())
    end = result.ends[-1]
    after = [f for f in result.frames if f.t > end.t]
    assert after and all(f.motion is None and f.state is not None for f in after)
    assert after[-1].t > end.t + 0.4

    def apart(frame) -> float:
        return float(np.linalg.norm(foot_site(frame, "l", character)
                                    - foot_site(frame, "r", character)))
    assert apart(end) > 0.2 and apart(after[-1]) < 0.02
    assert after[-1].heading_deg == end.heading_deg       # facing the way it ended
    assert simulate_3d([zigzag], character, scene_for(), Camera(),
                       recover=False).frames[-1].t == end.t


def test_only_the_timeline_chains_controller_runs():
    """The old three timelines are gone: no module of doodles/ but the timeline makes a
    Run (a motion played from a body), so chaining, placing and preparing exist once."""
    makers = set()
    for path in (ROOT / "doodles").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "Run":
                makers.add(path.relative_to(ROOT).as_posix())
    assert makers == {"doodles/motion/timeline.py"}
