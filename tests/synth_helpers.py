"""Shared helpers for the synthesis tests: hand-made Motions and the checks they assert."""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import math
import os
import pickle
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from doodles.character.skeleton import END, JOINT_NAMES, START
from doodles.io.character import default_character
from doodles.motion.simulate import Frame, Timing, perform, simulate_motions
from doodles.motion.types import Motion
from doodles.world.scene import flat_scene

GROUND_Y = 620.0
SCENE = flat_scene(ground_y=GROUND_Y)
CHARACTER = default_character()


def motion(kind: str, x0: float, x1: float, apex_h: float, duration: float, loops: int = 0,
           apex_x: float | None = None, t0: float = 0.0) -> Motion:
    """A Motion as the analyser would give it (screen px, y down) on flat ground."""
    ax = (x0 + x1) / 2 if apex_x is None else apex_x
    return Motion(kind, loops, t0, t0 + duration, (x0, GROUND_Y), (x1, GROUND_Y),
                  (ax, GROUND_Y - apex_h), "right" if x1 >= x0 else "left")


def chain(*specs: tuple) -> list[Motion]:
    """Motions back to back in stroke time: each spec is motion()'s arguments sans t0."""
    out, t = [], 0.0
    for spec in specs:
        m = motion(*spec, t0=t) if len(spec) <= 6 else motion(*spec[:6], apex_x=spec[6], t0=t)
        out.append(m)
        t = m.end_time
    return out


def sweep(cases, keep) -> list:
    """A parameter sweep's cases, each one keep(*case) refuses marked slow: the default run
    keeps a case of each property and .ci/run's slow run (`-m "slow or app"`) every one
    (issue 11: the default run under 90 s). Each case a tuple of the test's arguments, in
    the order of its parametrize names (ids as pytest makes them from the values)."""
    return [pytest.param(*case, marks=() if keep(*case) else pytest.mark.slow)
            for case in cases]


def run(motions, fps: float = 60.0, **kw):
    return simulate_motions(motions, CHARACTER, SCENE, fps, **kw)


# Performances already synthesised in this test run, keyed by the exact inputs: many tests
# check different things of the same chain, in one file and across files, and synthesis is
# most of the default run's time (issue 11: under 90 s). Two layers:
# - this process, one test file at a time (pytest-xdist's --dist loadfile runs a file's
#   tests together), so its memory is one file's performances, not the run's;
# - the run's folder (SHARED_DIR: one per run, every pytest-xdist worker's the same, removed
#   when the run ends, tests/conftest.py), a pickle each, so a chain another file performed,
#   in this worker or the other, is read back, not synthesised again.
# The character and the scene are keyed by their contents (Character is not hashable: a
# character read again from its file is the same key); Motions are frozen and hashable.
_PERFORMED: dict[tuple, tuple[list[Frame], list[Timing]]] = {}
_PERFORMED_FOR: list[str] = [""]           # the test file the entries were made for
SHARED_ENV = "DOODLES_TEST_PERFORMED_DIR"  # set by tests/conftest.py for the whole run
# whose code: a run of another checkout (a clean clone, an installed wheel) shares nothing
CODE = str(Path(perform.__code__.co_filename).resolve().parents[1])


def _shared_path(key: tuple) -> Path | None:
    folder = os.environ.get(SHARED_ENV)
    if not folder:
        return None
    return Path(folder) / (hashlib.sha256(repr(key).encode()).hexdigest() + ".pickle")


def _from_shared(key: tuple) -> tuple[list[Frame], list[Timing]] | None:
    path = _shared_path(key)
    if path is None or not path.exists():
        return None
    with path.open("rb") as fh:
        stored_key, value = pickle.load(fh)
    return value if stored_key == key else None        # (a hash collision: not ours)


def _to_shared(key: tuple, value: tuple[list[Frame], list[Timing]]) -> None:
    path = _shared_path(key)
    if path is None:
        return
    # whole or not at all: the other worker may read it at any moment
    part = path.with_name(f"{path.name}.{os.getpid()}.part")
    with part.open("wb") as fh:
        pickle.dump((key, value), fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(part, path)


def performed(motions: Sequence[Motion], character=CHARACTER, scene=SCENE, fps: float = 60.0,
              far_px: float | None = None, governed: bool = True,
              recover: bool = False) -> tuple[list[Frame], list[Timing]]:
    """perform(motions, ...) with the default controllers, computed once per test run.

    Only for tests that change nothing global the synthesis reads (no monkeypatch of a
    config or a module constant): the key is the arguments alone. The frames come back as
    copies (a Frame's joints are a dict a test could change); Timings are frozen."""
    test_file = os.environ.get("PYTEST_CURRENT_TEST", "").split("::")[0]
    if test_file != _PERFORMED_FOR[0]:
        _PERFORMED.clear()
        _PERFORMED_FOR[0] = test_file
    key = (CODE, tuple(motions), repr(character), repr(scene), float(fps), far_px, governed,
           recover)
    hit = _PERFORMED.get(key)
    if hit is None:
        hit = _from_shared(key)
        if hit is None:
            hit = perform(motions, character, scene, fps, far_px=far_px, governed=governed,
                          recover=recover)
            _to_shared(key, hit)
        _PERFORMED[key] = hit
    return [dataclasses.replace(f, joints=dict(f.joints)) for f in hit[0]], list(hit[1])


def run_once(motions, fps: float = 60.0, recover: bool = False) -> list[Frame]:
    """run() computed once per test run (performed(): only where nothing global changes)."""
    return performed(motions, CHARACTER, SCENE, fps, recover=recover)[0]


def joints_array(frames) -> np.ndarray:
    """frames x joints x 2."""
    return np.array([[f.joints[n] for n in JOINT_NAMES] for f in frames])


def rest_lengths() -> np.ndarray:
    return np.array(CHARACTER.skeleton.lengths)


def bone_errors(frames) -> float:
    pts = joints_array(frames)
    lengths = np.hypot(*(pts[:, list(END)] - pts[:, list(START)]).transpose(2, 0, 1))
    return float(np.max(np.abs(lengths / rest_lengths()[None, :] - 1.0)))


def max_sink(frames) -> float:
    """How far any heel or toe ever goes below the ground (px, positive = below)."""
    worst = -math.inf
    for f in frames:
        for name in ("heel_l", "heel_r", "toe_l", "toe_r"):
            x, y = f.joints[name]
            worst = max(worst, y - SCENE.ground_at(x))
    return worst


def max_step(frames) -> float:
    pts = joints_array(frames)
    return float(np.max(np.hypot(*(pts[1:] - pts[:-1]).transpose(2, 0, 1))))


def touchdown_and_rest(frames, index: int, touchdown_state: str) -> tuple[int, int]:
    """Motion `index`'s first frame in its touch-down state, and the last frame of the
    recovery after it (the frames at rest that follow the move; a jump to a far stroke's
    start is not at rest)."""
    own = [k for k, f in enumerate(frames) if f.motion_index == index]
    touch = next(k for k in own if frames[k].state.startswith(touchdown_state))
    end = own[-1]
    while end + 1 < len(frames) and frames[end + 1].motion_index is None \
            and frames[end + 1].at_rest:
        end += 1
    return touch, end


def knee_bend_deg(frame, side: str) -> float:
    """How far the knee is bent: the angle between thigh and shin (0: a straight leg)."""
    h, k, a = (frame.joints[n] for n in ("pelvis", f"knee_{side}", f"ankle_{side}"))
    thigh = math.atan2(k[0] - h[0], k[1] - h[1])
    shin = math.atan2(a[0] - k[0], a[1] - k[1])
    return abs(math.degrees((thigh - shin + math.pi) % (2 * math.pi) - math.pi))


def ankles_mean_x(frame) -> float:
    return (frame.joints["ankle_l"][0] + frame.joints["ankle_r"][0]) / 2


def last_frame_of(frames, index: int):
    return [f for f in frames if f.motion_index == index][-1]


def planted_drift(frames, kinds: tuple[str, ...]) -> float:
    """Largest frame-to-frame move of a planted foot's ground-contact point (px)."""
    worst = 0.0
    for a, b in zip(frames, frames[1:], strict=False):
        if a.motion not in kinds or b.motion not in kinds:
            continue
        for side in set(a.planted) & set(b.planted):
            for name in (f"heel_{side}", f"toe_{side}"):
                pa, pb = a.joints[name], b.joints[name]
                on_ground = abs(pa[1] - GROUND_Y) < 0.5 and abs(pb[1] - GROUND_Y) < 0.5
                if on_ground:
                    worst = max(worst, math.hypot(pb[0] - pa[0], pb[1] - pa[1]))
    return worst





def use_thesis_apex(monkeypatch) -> None:
    """config.yaml motion.jump_apex: com for one test (thesis A.1: the apex is the CoM's
    peak), for checks whose doodles were drawn for that reading."""
    import dataclasses

    from doodles.config import default_config
    from doodles.motion.synth import planning
    base = default_config()
    com = dataclasses.replace(base, motion=dataclasses.replace(base.motion, jump_apex="com"))
    monkeypatch.setattr(planning, "default_config", lambda: com)


@functools.cache
def hop_over_hat(shape: tuple[int, int], speed: float, way: str):
    """A hand-made hat (tests/shapes.py, w x h at x 300) drawn at `speed` px/s, rightwards
    or mirrored leftwards, analysed (one hop) and performed at 60 fps with the recovery:
    (points, motion, frames, timings)."""
    from doodles.pipeline import analyze
    from tests.shapes import hat_path, mirror, stroke
    points = stroke(hat_path(300, *shape), speed_px_s=speed)
    if way == "left":
        points = mirror(points)
    motions = analyze([points], SCENE).motions
    assert [m.kind for m in motions] == ["hop"]
    # the run's shared performance (performed): three files hop the same hats
    frames, timings = performed(motions, CHARACTER, SCENE, 60.0, recover=True)
    return points, motions[0], frames, timings
