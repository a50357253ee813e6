"""The ground against the body: feet and hands kept out of the floor, and touch-down.

thesis A.1: a flight ends when the feet touch the ground where the doodle ends; nothing
ever goes through the floor (issue 3: no toe or heel more than 1 px below the ground).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from doodles.character.skeleton import LINK, centre_of_mass, joint_positions, relative_angles
from doodles.motion.synth.body import SIDES, clearance
from doodles.motion.synth.ik import site_of, two_link_ik
from doodles.motion.synth.pose import Draft, Pose, solve

if TYPE_CHECKING:
    from doodles.motion.synth.fsm import ControllerRun

CONTACT_TOL_PX = 0.5
LANDING_TOL_PX = 2.0         # a landing foot this close to its planned site has landed
ARM_CLEAR_PX = 0.5           # a hand stays this far above the ground


def clear_floor(run: ControllerRun, draft: Draft, pose: Pose, free: tuple[str, ...]) -> Pose:
    """A foot in the air that would scrape the floor (a hill, a step's edge) bends its
    leg out of the way (the CoM stays on its parabola); if the leg cannot and no foot
    is planted, the whole body is lifted."""
    given = dict(draft.targets)
    for side in free:
        sink = -clearance(pose, run.ground, (side,))
        if sink > 0:
            ankle = pose.joint(f"ankle_{side}")
            draft.targets[side] = (float(ankle[0]), float(ankle[1]) + sink + 0.25)
    if draft.targets != given:
        pose = solve(draft)
        sink = -clearance(pose, run.ground, free)
        if sink > 0 and not draft.sites:
            assert draft.root is not None          # solve() placed the hips
            draft.root = (draft.root[0], draft.root[1] + sink)
            pose = solve(draft)
        draft.targets = given
    return pose


def clear_arms(run: ControllerRun, pose: Pose) -> Pose:
    """Long arms never reach through the floor (a landing crouch, a flip's take-off): a
    hand that would rests on the floor under where the keyframe puts it, the arm bent
    at the elbow (two-link IK, elbow back), so it slides along the ground as the arm
    swings; arms that clear the ground are left exactly as keyed (the default's always)."""
    skel, ground = run.skeleton, run.ground
    absolute = list(pose.absolute)
    shoulder = pose.joint("neck")
    for side in SIDES:
        upper, lower = LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]
        hand = pose.joint(f"hand_{side}")
        floor = ground(float(hand[0])) + ARM_CLEAR_PX
        if hand[1] >= floor:
            continue
        # the hand slides along the floor under the keyed hand, elbow bent back
        bent_up, bent_low = two_link_ik((-shoulder[0], shoulder[1]), (-hand[0], floor),
                                        skel.lengths[upper], skel.lengths[lower])
        absolute[upper], absolute[lower] = -bent_up, -bent_low
    if absolute == list(pose.absolute):
        return pose
    joints = joint_positions(skel, pose.root, absolute)
    key, rel = pose.key.copy(), relative_angles(absolute)
    for side in SIDES:
        for link in (LINK[f"upper_arm_{side}"], LINK[f"lower_arm_{side}"]):
            key[link] += (rel[link] - key[link] + 180.0) % 360.0 - 180.0
    return Pose(pose.root, tuple(absolute), joints, key, centre_of_mass(skel, joints),
                pose.spin)


def touched_down(run: ControllerRun, pose: Pose) -> bool:
    """The landing feet are on the ground where the doodle ends (thesis A.1); a foot
    touching down short of that only scrapes (its leg bends: clear_floor)."""
    landing = tuple(run.landing_sites) or SIDES
    if clearance(pose, run.ground, landing) >= CONTACT_TOL_PX:
        return False
    for side, site in run.landing_sites.items():
        pitch = float(pose.key[LINK[f"heel_{side}"]])
        got = site_of(run.skeleton, side, tuple(pose.joint(f"heel_{side}")),
                      tuple(pose.joint(f"toe_{side}")), pitch)
        if abs(got - site) > LANDING_TOL_PX:
            return False
    return True
