# step-together: after the last move of a stroke, with the feet apart (a walk's heel strike,
# a leap's lunge, a slide's arabesque), the character recovers to its standing pose (thesis
# Figure A.6: it starts at rest and ends at rest). The foot behind lifts and comes down
# beside the other (plant_feet's catch, thesis A.5 PREP), then the body settles into `stand`.
# No doodle makes it (no trigger): doodles/motion/synth/recover.py plays it after a stroke.
motion: step-together
params:
  end_still: 1             # the body comes to rest, not to its pose at speed
  settle_weight: 1         # its CoM goes straight to over the support foot, never past and back
  catch_lift_px: 8         # the stepping foot comes down on an arc this high
  catch_by: 0.45           # ... and is down by this share of SETTLE (then it settles): it
                           # was 14 px and 0.8, so the foot hung 40 px up under the hips
                           # for 0.25 s and then dropped straight down, the character
                           # ending every walk on one leg (issue 16's second outside review)
keyframes:
  # the knee lifted high enough that the stepping foot rises clear of the ground at once
  # (lifted less, it was held low and then whipped across: a recovery slowed past 1 s);
  # the shin folded back so the lifted foot hangs under the hips, and the pelvis level:
  # the foot then comes down beside the other, not past it, and the hips stop over the
  # feet (with thigh 45, shin 70 and the pelvis tilted 4 degrees the foot swung 16 px past
  # the other and the hips 9 px past the feet, then came back: issue 16's outside review);
  # a step, not a knee raise (thigh 40, shin 80 lifted the ankle 40 px: the second review;
  # lower than this a foot swung down from a slide skims the ground at 5 cm, tuning 089)
  recover_lift: {base: stand, pelvis: 0, thigh_l: 27, shin_l: 53, heel_l: 15}
  recover_back_lift: {base: stand, pelvis: 0, thigh_l: 25, shin_l: 45, heel_l: 15}
states:
  - {name: GATHER, side: swing, keyframe: recover_lift, backward: recover_back_lift, fraction: 0.35,
     behaviours: [{plant_feet: {feet: support}}]}
  - {name: SETTLE, keyframe: stand, fraction: 0.65, behaviours: [plant_feet]}
