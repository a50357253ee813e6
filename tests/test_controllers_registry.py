"""Controllers are data: every YAML loads, bad ones are clear errors, new ones need no Python."""

from __future__ import annotations

import pytest

from doodles.errors import DataError
from doodles.motion.synth.registry import default_controllers, load_controllers, load_folder
from tests.synth_helpers import motion, run

STATES = {
    "jump": ["ANTICIPATE", "LAUNCH", "ASCENT", "DESCENT", "LANDING", "FOLLOWTHROUGH"],
    "front-flip": ["CROUCH", "LAUNCH", "ASCENT", "CURL", "SPIN", "UNCURL", "LANDING",
                   "FOLLOWTHROUGH"],
    "walk": ["DOWN", "PASSING", "UP", "CONTACT"],
    "moonwalk": ["LIFT", "DRAG", "LIFT", "DRAG"],
    "slide": ["PREP", "PUSH", "GLIDE"],
}


# SPEC section 5's table: every one of its motions has a controller file
SPEC_MOTIONS = ("walk", "tiptoe", "stomp", "jump", "leap", "moonwalk", "hop", "shuffle",
                "slide", "front-flip", "back-flip", "jump-stomp", "stiff-walk")


def test_one_controller_per_motion_kind():
    controllers = default_controllers()
    assert set(SPEC_MOTIONS) <= set(controllers)
    for kind, names in STATES.items():
        assert list(controllers[kind].state_names()) == names
    for spec in controllers.values():
        assert sum(s.fraction for s in spec.states) == pytest.approx(1.0)


def test_every_controller_runs_a_few_frames():
    for kind in default_controllers():
        frames = run([motion(kind, 300, 380 if kind != "moonwalk" else 220, 40, 0.3, loops=1)])
        assert frames[-1].motion == kind and len(frames) >= 18


def test_event_states():
    controllers = default_controllers()
    jump = {s.name: s.until for s in controllers["jump"].states}
    flip = {s.name: s.until for s in controllers["back-flip"].states}
    assert jump["DESCENT"] == "contact" and jump["ASCENT"] == "time"
    assert flip["SPIN"] == "loops" and flip["UNCURL"] == "contact"


def test_unknown_behaviour_is_a_clear_error(tmp_path):
    (tmp_path / "bad.yaml").write_text(
        "motion: bad\nstates:\n"
        "  - {name: A, keyframe: stand, fraction: 1, behaviours: [fly_away]}\n")
    with pytest.raises(DataError, match="unknown behaviour 'fly_away'.*plant_feet"):
        load_controllers([tmp_path])


def test_new_motion_from_a_folder_of_yaml_needs_no_python(tmp_path):
    """A 'squat-jump': new keyframes, existing behaviours, no new code (STYLE habit 3)."""
    (tmp_path / "squat-jump.yaml").write_text("""
motion: squat-jump
trigger: {pattern: [spike, spike]}
keyframes:
  deep_squat: {pelvis: 45, thigh_l: 110, thigh_r: 110, shin_l: 130, shin_r: 130,
               upper_arm_l: 90, upper_arm_r: 90}
states:
  - {name: SQUAT, keyframe: deep_squat, fraction: 0.3, behaviours: [plant_feet]}
  - {name: LAUNCH, keyframe: jump_launch, fraction: 0.1, behaviours: [plant_feet]}
  - {name: UP, keyframe: jump_ascent, fraction: 0.2, behaviours: [flight]}
  - {name: DOWN, keyframe: jump_descent, fraction: 0.2, until: contact, behaviours: [flight]}
  - {name: SETTLE, keyframe: stand, fraction: 0.2, behaviours: [plant_feet]}
""")
    controllers = load_controllers([tmp_path])
    assert "squat-jump" in controllers and "jump" in controllers
    frames = run([motion("squat-jump", 200, 330, 150, 1.5)], controllers=controllers)
    states = [f.state for f in frames]
    assert states[0] == "SQUAT" and states[-1] == "SETTLE" and "DOWN" in states
    end = frames[-1]
    assert (end.joints["ankle_l"][0] + end.joints["ankle_r"][0]) / 2 == pytest.approx(330, abs=3)
    top = min(frames, key=lambda f: f.com[1])        # its feet clear the drawn apex
    assert max(p[1] for p in top.joints.values()) == pytest.approx(620 - 150, abs=3)


def test_folder_without_keyframes_file_reuses_the_project_ones(tmp_path):
    assert load_folder(tmp_path) == {}
