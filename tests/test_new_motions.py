"""A new motion needs no Python (issue 15): a skip and a cartwheel are two YAML files.

The two files are copied from the project into a folder of their own, the project's others
into another; without the first folder their doodles make two of today's moves, with it
the new one, drawn by the analyser from a stroke and performed by the synthesis.
"""

from __future__ import annotations

import shutil

import pytest
from shapes import GROUND, loop_path, mirror, polyline_path, stroke

from doodles.config import default_config
from doodles.errors import DataError
from doodles.motion.doodle import stroke_arrays
from doodles.motion.parse import ParseState, parse_motions
from doodles.motion.simulate import simulate_motions
from doodles.motion.synth.registry import default_registry, load_registry
from doodles.motion.synth.runner import Run
from doodles.motion.timeline import rest_body
from doodles.pipeline import analyze
from doodles.places import CONTROLLERS_DIR
from doodles.sketch.analyzer import analyze_stroke
from tests.synth_helpers import CHARACTER, SCENE, ankles_mean_x, bone_errors, max_sink, max_step

CONFIG = default_config()
NEW = ("skip", "cartwheel")


def hat(x: float, width: float, height: float) -> list[tuple[float, float]]:
    return polyline_path([(x, GROUND), (x + 6, GROUND - height),
                          (x + width - 6, GROUND - height), (x + width, GROUND)])


def spike(x: float, width: float, height: float) -> list[tuple[float, float]]:
    return polyline_path([(x, GROUND), (x + width / 2, GROUND - height), (x + width, GROUND)])


def drawn(name: str) -> list[list[float]]:
    if name == "skip":            # a little hat, then a little spike
        return stroke(hat(200, 70, 50), spike(270, 80, 45))
    loop = loop_path(200, 1, 25, 40, down=False)      # a little loop, then a tall hat
    return stroke(loop, hat(loop[-1][0], 120, 120))


# what the same doodles make without the new files: two of today's moves each
TODAY = {("skip", False): ["hop", "stiff-walk"], ("skip", True): ["hop", "stiff-walk"],
         ("cartwheel", False): ["back-flip", "hop"], ("cartwheel", True): ["front-flip", "hop"]}


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    project, mine = tmp_path_factory.mktemp("project"), tmp_path_factory.mktemp("mine")
    for path in CONTROLLERS_DIR.glob("*.yaml"):
        shutil.copy(path, (mine if path.stem in NEW else project) / path.name)
    return project, mine


def motions_of(points, registry):
    """Analyse one stroke and parse it with these controllers."""
    gestures = analyze_stroke(points, CONFIG.sketch).gestures
    xs, ys, ts = stroke_arrays(points)
    state = ParseState(SCENE, CONFIG.motion, clock=CONFIG.sketch, motions=registry)
    return parse_motions(gestures, xs, ys, ts, state, done=True)[0]


@pytest.mark.parametrize("leftwards", [False, True], ids=["rightwards", "leftwards"])
@pytest.mark.parametrize("name", NEW)
def test_a_new_motion_from_a_folder_of_yaml_is_read_and_drawn(folders, name, leftwards):
    project, mine = folders
    points = mirror(drawn(name)) if leftwards else drawn(name)
    without = load_registry([], builtin=project)
    assert name not in without.kinds()
    assert [m.kind for m in motions_of(points, without)] == TODAY[(name, leftwards)]

    registry = load_registry([mine], builtin=project)
    (m,) = motions_of(points, registry)
    assert m.kind == name and m.loops == (1 if name == "cartwheel" else 0)
    assert (m.start[0], m.end[0]) == (points[0][0], points[-1][0])

    frames = simulate_motions([m], CHARACTER, SCENE, 60.0, controllers=registry.controllers)
    spec = registry.controllers[name]
    seen = list(dict.fromkeys(f.state for f in frames))
    assert seen == list(dict.fromkeys(spec.state_names()))      # every state, in order
    if name == "cartwheel":           # lands at the end (a skip: its step onto it)
        assert ankles_mean_x(frames[-1]) == pytest.approx(m.end[0], abs=3)
    else:
        assert min(abs(frames[-1].joints[f"ankle_{s}"][0] - m.end[0]) for s in "lr") <= 3
    assert max_sink(frames) <= 1.0 and bone_errors(frames) <= 0.01 and max_step(frames) <= 40
    if name == "cartwheel":       # over like a wheel: upside down at some moment
        assert any(f.joints["head"][1] > f.joints["pelvis"][1] + 20 for f in frames)
    else:                         # a hop on one foot, then a step onto the other
        landing = [f for f in frames if f.state == "LAND"]
        assert landing and all(len(f.planted) == 1 for f in landing)
        # ... and both feet planted at the end (the stepping foot comes down at the step's
        # very end, between the last two 60 fps frames: the body the move leaves)
        ground = lambda x: -SCENE.ground_at(x)  # noqa: E731
        body = rest_body(CHARACTER, ground, m.start[0], spec.keyframes["stand"])
        run = Run(m, spec, CHARACTER, ground, 0.0, body)
        assert all(foot.planted for foot in run.body_after().feet.values())


def test_the_shipped_new_motions_are_the_same_files(folders):
    """The app's skip and cartwheel are those files: the built-in registry draws them."""
    for name in NEW:
        (m,) = analyze([drawn(name)], SCENE).motions
        assert m.kind == name


def test_a_user_controllers_folder_is_read_after_the_project_one(tmp_path, monkeypatch):
    monkeypatch.setenv("MOTION_DOODLES_HOME", str(tmp_path))
    (tmp_path / "controllers").mkdir()
    (tmp_path / "controllers" / "double-hop.yaml").write_text("""
motion: double-hop
trigger: {pattern: [hat, hat], when: [{step-sized: [1, 2]}]}
tags: [airborne]
sound: spring
states:
  - {name: UP, keyframe: hop_launch, fraction: 0.3, behaviours: [{plant_feet: {feet: support}}]}
  - {name: FLY, keyframe: hop_ascent, fraction: 0.4, until: contact, behaviours: [flight]}
  - {name: DOWN, keyframe: stand, fraction: 0.3, behaviours: [plant_feet]}
""")
    registry = default_registry()
    assert registry.kinds()[-1] == "double-hop" and set(NEW) < set(registry.kinds())
    kinds = [m.kind for m in analyze([stroke(hat(200, 60, 50), hat(260, 60, 50))], SCENE).motions]
    assert kinds == ["double-hop"]


def test_a_user_file_for_a_builtin_name_is_a_one_line_error(tmp_path, monkeypatch):
    monkeypatch.setenv("MOTION_DOODLES_HOME", str(tmp_path))
    (tmp_path / "controllers").mkdir()
    mine = tmp_path / "controllers" / "my-skip.yaml"
    shutil.copy(CONTROLLERS_DIR / "skip.yaml", mine)
    with pytest.raises(DataError) as err:
        default_registry()
    assert str(err.value) == (f"{mine}: motion 'skip' is already defined by "
                              f"{CONTROLLERS_DIR / 'skip.yaml'} (give this one another name)")


BAD_TRIGGERS = [
    ("{pattern: [hat], when: [wobbly]}", "trigger.when: unknown condition 'wobbly' (known: "),
    ("{pattern: [hat, zigzag]}", "trigger.pattern: unknown gesture 'zigzag'"),
    ("{pattern: [hat], when: [{step-sized: [2]}]}", "names doodle 2, but the pattern has 1"),
    ("{pattern: [hat, hat], when: [same-direction]}", "'same-direction' compares doodles"),
    ("{pattern: [hat], when: [{feet-apart: [1]}]}", "'feet-apart' is about the character"),
    ("{when: [short]}", "trigger needs a 'pattern'"),
    ("[{pattern: [hat]}, {pattern: [line], if: [short]}]", "unknown key trigger[1].if"),
]


@pytest.mark.parametrize("trigger,expected", BAD_TRIGGERS)
def test_a_bad_trigger_is_a_one_line_error_naming_the_file(tmp_path, trigger, expected):
    path = tmp_path / "bad.yaml"
    path.write_text(f"motion: bad\ntrigger: {trigger}\nstates:\n"
                    "  - {name: A, keyframe: stand, fraction: 1, behaviours: [plant_feet]}\n")
    with pytest.raises(DataError) as err:
        load_registry([tmp_path])
    assert str(err.value).startswith(f"{path}: ") and expected in str(err.value)
    assert "\n" not in str(err.value)


def test_a_controller_without_a_trigger_is_refused(tmp_path):
    """A motion nothing can make would load and never be drawn: refused, by name."""
    (tmp_path / "lost.yaml").write_text(
        "motion: lost\nstates:\n"
        "  - {name: A, keyframe: stand, fraction: 1, behaviours: [plant_feet]}\n")
    with pytest.raises(DataError, match=r"lost\.yaml: a controller needs a 'trigger'"):
        load_registry([tmp_path])
