# front-flip: the loop gestures (SPEC section 5; thesis Table A.2). The body turns forward, one
# full turn per drawn loop; one turn takes the average time per drawn loop (the CURL and
# SPIN share of the drawing time divided by the loops). SPIN lasts until every loop is
# done; UNCURL ends on ground contact. CURL to UNCURL follow one pair of half-parabolae.
motion: front-flip
priority: 100
trigger:                     # the body turns the way the loop turns (SPEC 5 erratum)
  - {pattern: [down-loop], when: [rightwards]}
  - {pattern: [up-loop], when: [leftwards]}
tags: [airborne, flip]
sound: whoosh
sample:
  parts:
    - {gesture: down-loop, from: 200, width: 200, radius: 75}
params:
  spin: forward               # forward: head over the toes (front flip); backward: back flip
  apex_margin_px: 8
  catch_lift_px: 10
  catch_by: 0.6            # a foot still in the air is down by this share of the state
# rising (ASCENT) the back already rounds forward and the arms come down from overhead to
# the front (120): in a front flip the back, neck and arms curling into the ball all turn
# the way the body spins, and curled wholly in CURL's 0.10 of the move, as the spin winds
# up, the head went 48 px a frame in a flip drawn in 0.56 s (with the uncurl below it played
# x1.28; the back flip of the same loop, whose curl turns against its spin, x1.06)
# opening out of the ball (thesis A.2 UNCURL) the arms reach forward to the landing's (60,
# flip_landing has 45), not flung up overhead (flip_uncurl's 120): in a front flip the arms
# rising forward turn against the spin and the legs unfolding from the tuck turn with it, all
# in UNCURL's 0.09 of the move, and the hands went 133 px a frame, the ankles 157 (stress 208,
# drawn in 0.25 s, played x3.74). UNCURL has 0.15 of the move, SPIN 0.20 (not 0.26: the same
# ball, spinning a little faster), as the back flip's (back-flip.yaml), so the legs have time
# to reach down for the landing
keyframes:
  frontflip_ascent: {base: flip_ascent, belly: 20, chest: 20, head: 25, upper_arm_l: 120,
                     upper_arm_r: 120}
  frontflip_uncurl: {base: flip_uncurl, upper_arm_l: 60, upper_arm_r: 60, lower_arm_l: 30, lower_arm_r: 30}
states:
  - {name: CROUCH, keyframe: flip_crouch, fraction: 0.15, behaviours: [plant_feet]}
  - {name: LAUNCH, keyframe: flip_launch, fraction: 0.10, behaviours: [plant_feet]}
  - {name: ASCENT, keyframe: frontflip_ascent, fraction: 0.08, behaviours: [flight]}
  - {name: CURL, keyframe: flip_curl, fraction: 0.10, behaviours: [spin, flight]}
  - {name: SPIN, keyframe: flip_spin, fraction: 0.20, until: loops, behaviours: [spin, flight]}
  - {name: UNCURL, keyframe: frontflip_uncurl, fraction: 0.15, until: contact, behaviours: [spin, flight]}
  - {name: LANDING, keyframe: flip_landing, backward: flip_back_landing, fraction: 0.12, behaviours: [plant_feet]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_rise, backward: jump_back_landing_rise, fraction: 0.10, behaviours: [plant_feet]}
