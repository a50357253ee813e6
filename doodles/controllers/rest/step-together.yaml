# step-together: after the last move of a stroke, with the feet apart (a walk's heel strike,
# a leap's lunge, a slide's arabesque, a skip's step), the character recovers to its
# standing pose (thesis Figure A.6: it starts at rest and ends at rest). The weight goes
# onto the foot that stays while the other steps up beside it (a step: the swing arc from
# that foot to the other, recover.py makes it), then the body settles into `stand`. No
# doodle makes it (no trigger): doodles/motion/synth/recover.py plays it after a stroke.
#
# issue 16: it was a knee raise (the foot lifted under the hips by plant_feet's lift, then
# dropped beside the other, plant_feet's catch): the lifted knee carried the CoM 3-5 px
# past the feet and back (11 px after a stress shuffle), and after a backward move the
# knee swung 37 px in front of the hips while the foot went back. As a step, a backward
# one is a step backwards (planning.BackArcPlan: low, toes down, the knee not thrown
# forwards) and a forward one lands heel first.
motion: step-together
params:
  end_still: 1             # the body comes to rest, not to its pose at speed
  settle_weight: 1         # the CoM goes straight to over the support foot by STEP's end
                           # (the balance rule) and stays there: never past it and back
keyframes:
  # the step's ends: the stepping foot lands a little heel first going forwards (pointed
  # 15 degrees down it came down on its toes and its ankle went 3-4 px past the other's,
  # then back as it flattened), toes first going backwards; the legs are the IK's
  recover_step: {base: stand, pelvis: 0, heel_l: -5}
  recover_back_step: {base: stand, pelvis: 0, heel_l: 15}
states:
  - {name: STEP, side: swing, keyframe: recover_step, backward: recover_back_step, fraction: 0.45,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: SETTLE, keyframe: stand, fraction: 0.55, behaviours: [plant_feet]}
