# walk: an arc below jumpThreshold and shorter than maxStepLength, apex near the middle.
# One drawn arc is one step (thesis A.3, Table A.3). The walk cycle is
# CONTACT -> DOWN -> PASSING -> UP -> CONTACT (left and right mirrored); a step starts just
# after the support foot's CONTACT and ends on the swing foot's CONTACT, where the arc
# ends. State names carry the side: DOWN/PASSING/UP of the support foot, CONTACT of the
# swing foot, as the thesis names them. Keyframes are authored with the left foot swinging.
motion: walk
priority: 10                 # the cheat sheet's and the README table's order (README.md here)
trigger: {pattern: [arc], when: [step-sized, apex-middle]}
tags: [step, ground]
sound: tap
sample:
  parts:
    - {gesture: arc, from: 200, to: 290, height: 30}
    - {gesture: arc, from: 290, to: 380, height: 30}
params:
  lift_scale: 1.0            # thesis A.3: the arc's height is how high the foot lifts ...
  lift_cap_leg_ratio: 0.45   # ... up to this share of the leg length
states:
  - {name: DOWN, side: support, keyframe: walk_down, backward: walk_back_down, fraction: 0.22,
     behaviours: [support_leg, swing_planted, hips_over_feet]}
  - {name: PASSING, side: support, keyframe: walk_passing, backward: walk_back_passing, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: UP, side: support, keyframe: walk_up, backward: walk_back_up, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: CONTACT, side: swing, keyframe: walk_contact, backward: walk_back_contact, fraction: 0.26, until: contact,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
