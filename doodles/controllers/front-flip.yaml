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
states:
  - {name: CROUCH, keyframe: flip_crouch, fraction: 0.15, behaviours: [plant_feet]}
  - {name: LAUNCH, keyframe: flip_launch, fraction: 0.10, behaviours: [plant_feet]}
  - {name: ASCENT, keyframe: flip_ascent, fraction: 0.08, behaviours: [flight]}
  - {name: CURL, keyframe: flip_curl, fraction: 0.10, behaviours: [spin, flight]}
  - {name: SPIN, keyframe: flip_spin, fraction: 0.26, until: loops, behaviours: [spin, flight]}
  - {name: UNCURL, keyframe: flip_uncurl, fraction: 0.09, until: contact, behaviours: [spin, flight]}
  - {name: LANDING, keyframe: flip_landing, backward: flip_back_landing, fraction: 0.12, behaviours: [plant_feet]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_rise, backward: jump_back_landing_rise, fraction: 0.10, behaviours: [plant_feet]}
