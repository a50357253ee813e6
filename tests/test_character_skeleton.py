"""The 16-link character: hierarchy, forward kinematics, CoM, IK (thesis 3.2, 4.3.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from doodles.character import proportions
from doodles.character.model import character_from_dict
from doodles.character.skeleton import (
    JOINT,
    LINK_NAMES,
    Skeleton,
    absolute_angles,
    bone_lengths,
    centre_of_mass,
    joint_positions,
    relative_angles,
)
from doodles.errors import DataError
from doodles.io.character import default_character, load_character
from doodles.motion.synth.ik import planted_ankle, two_link_ik


def test_sixteen_links_one_dof_each():
    assert len(LINK_NAMES) == 16
    assert {"pelvis", "belly", "chest", "head", "heel_l", "toe_r"} <= set(LINK_NAMES)


def test_forward_kinematics_keeps_lengths_and_round_trips():
    skel = default_character().skeleton
    rng = np.random.default_rng(3)
    rel = rng.uniform(-170, 170, 16)
    absolute = absolute_angles(rel)
    assert np.allclose(relative_angles(absolute), rel)
    joints = joint_positions(skel, (10.0, 20.0), absolute)
    assert np.allclose(bone_lengths(joints), skel.lengths)


def test_upright_pose_geometry():
    skel = default_character().skeleton
    joints = joint_positions(skel, (0.0, 0.0), absolute_angles([0.0] * 16))
    assert joints[JOINT["head"]][1] == pytest.approx(28 + 28 + 30 + 34)      # torso + head up
    assert joints[JOINT["ankle_l"]][1] == pytest.approx(-112)                # legs straight down


def test_centre_of_mass_is_mass_weighted():
    heavy_head = Skeleton.from_links(load_character()["links"], {"head": 1000.0})
    joints = joint_positions(heavy_head, (0.0, 0.0), absolute_angles([0.0] * 16))
    com = centre_of_mass(heavy_head, joints)
    plain = default_character().skeleton
    usual = centre_of_mass(plain, joint_positions(plain, (0.0, 0.0), absolute_angles([0.0] * 16)))
    assert 86 < com[1] < 86 + 17 and usual[1] < 40          # a heavy head pulls the CoM up to it
    assert com[0] == pytest.approx(0.0) and usual[0] == pytest.approx(0.0)


def test_two_link_ik_reaches_by_cosine_law():
    for target in ((20.0, -90.0), (-30.0, -70.0), (0.0, -111.0)):
        thigh, shin = two_link_ik((0.0, 0.0), target, 56.0, 56.0)
        knee = (56 * math.sin(math.radians(thigh)), 56 * math.cos(math.radians(thigh)))
        ankle = (knee[0] + 56 * math.sin(math.radians(shin)),
                 knee[1] + 56 * math.cos(math.radians(shin)))
        assert ankle == pytest.approx(target, abs=1e-6)
        assert knee[0] >= min(0.0, target[0]) - 1e-9        # the knee bends forward (faces right)


def test_planted_foot_on_the_ground():
    skel = default_character().skeleton
    flat = planted_ankle(skel, "l", 100.0, 0.0, lambda x: 0.0)
    tiptoe = planted_ankle(skel, "l", 100.0, 40.0, lambda x: 0.0)
    assert flat[0] == pytest.approx(100.0) and flat[1] > 0
    assert tiptoe[1] > flat[1] + 3                           # heel raised lifts the ankle


def test_max_step_length_from_the_legs_at_70_degrees():
    links = load_character()["links"]
    assert proportions.max_step_length(links) == pytest.approx(2 * 112 * math.sin(math.radians(35)))


def test_character_keys_checked():
    data = load_character()
    assert character_from_dict(data).skeleton.length("thigh_r") == 56
    with pytest.raises(DataError, match="masses.wings"):
        character_from_dict({**data, "masses": {"wings": 3}})
    with pytest.raises(DataError, match="rest_pose.pelvis"):
        character_from_dict({**data, "rest_pose": {"pelvis": "straight"}})
