# back-flip: the loop gestures (SPEC section 5; thesis Table A.2). The body turns backward, one
# full turn per drawn loop; one turn takes the average time per drawn loop (the CURL and
# SPIN share of the drawing time divided by the loops). SPIN lasts until every loop is
# done; UNCURL ends on ground contact. CURL to UNCURL follow one pair of half-parabolae.
motion: back-flip
priority: 110
trigger:                     # the body turns the way the loop turns (SPEC 5 erratum)
  - {pattern: [up-loop], when: [rightwards]}
  - {pattern: [down-loop], when: [leftwards]}
tags: [airborne, flip]
sound: whoosh
sample:
  parts:
    - {gesture: up-loop, from: 220, width: 200, radius: 80}
params:
  spin: backward               # forward: head over the toes (front flip); backward: back flip
  apex_margin_px: 8
  catch_lift_px: 10
  catch_by: 0.6            # a foot still in the air is down by this share of the state
# a back tuck (issue 16: it used the front flip's diving crouch): it sits back with the
# chest up and the arms swung down behind, swings the arms up over the head as it
# stands up onto its toes, leaning back, and drives the knees up into the tucked ball.
# The arms start from just behind the hips and are past the shoulders at take-off, and
# reach overhead in ASCENT (issue 16, speed review: swung 235 degrees in LAUNCH alone, a
# hand 44-53 px a frame whatever the drawn time, a 1 s back flip played x1.42, 2 s x1.18)
keyframes:
  backflip_crouch: {pelvis: 12, belly: 0, chest: -4, head: -10, upper_arm_l: -35, upper_arm_r: -35,
                    lower_arm_l: 10, lower_arm_r: 10, thigh_l: 75, thigh_r: 75, shin_l: 100, shin_r: 100}
  backflip_launch: {pelvis: -10, belly: -6, chest: -6, head: -18, upper_arm_l: 125, upper_arm_r: 125,
                    lower_arm_l: 5, lower_arm_r: 5, thigh_l: -8, thigh_r: -8, shin_l: 2, shin_r: 2,
                    heel_l: 50, heel_r: 50}
  backflip_ascent: {pelvis: -12, head: -15, upper_arm_l: 180, upper_arm_r: 180, lower_arm_l: 10,
                    lower_arm_r: 10, thigh_l: 100, thigh_r: 100, shin_l: 115, shin_r: 115,
                    heel_l: 20, heel_r: 20}
  # opening out of the ball (thesis A.2 UNCURL) the arms reach forward to the landing's
  # (60, as jump_back_landing's 45) and the back stays a little round, the landing
  # straightens it: in a back flip the arms swinging up and the spine unrolling turn the
  # way the body spins, so flip_uncurl's arms flung overhead (120) and its straight back
  # added to the last of the spin, the hands and head 73-103 px a frame. UNCURL has 0.15
  # of the move, not 0.09 (SPIN 0.20, not 0.26: the same ball, spinning a little faster,
  # tuning 215's tips 37.5 px a frame at most), so the legs have time to reach down for
  # the landing (sixth outside review F8: back flips in chains played x2.0-3.0)
  backflip_uncurl: {base: flip_uncurl, belly: 6, chest: 6, head: 10, upper_arm_l: 60, upper_arm_r: 60,
                    lower_arm_l: 30, lower_arm_r: 30}
states:
  - {name: CROUCH, keyframe: backflip_crouch, fraction: 0.15, behaviours: [plant_feet]}
  - {name: LAUNCH, keyframe: backflip_launch, fraction: 0.10, behaviours: [plant_feet]}
  - {name: ASCENT, keyframe: backflip_ascent, fraction: 0.08, behaviours: [flight]}
  - {name: CURL, keyframe: flip_curl, fraction: 0.10, behaviours: [spin, flight]}
  - {name: SPIN, keyframe: flip_spin, fraction: 0.20, until: loops, behaviours: [spin, flight]}
  - {name: UNCURL, keyframe: backflip_uncurl, fraction: 0.15, until: contact, behaviours: [spin, flight]}
  - {name: LANDING, keyframe: flip_landing, backward: flip_back_landing, fraction: 0.12, behaviours: [plant_feet]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_rise, backward: jump_back_landing_rise, fraction: 0.10, behaviours: [plant_feet]}
