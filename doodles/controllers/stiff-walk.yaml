# stiff-walk: a low, short spike: both legs kept straight (thesis A.3).
# One drawn arc is one step (thesis A.3, Table A.3). The walk cycle is
# CONTACT -> DOWN -> PASSING -> UP -> CONTACT (left and right mirrored); a step starts just
# after the support foot's CONTACT and ends on the swing foot's CONTACT, where the arc
# ends. State names carry the side: DOWN/PASSING/UP of the support foot, CONTACT of the
# swing foot, as the thesis names them. Keyframes are authored with the left foot swinging.
motion: stiff-walk
priority: 130
trigger: {pattern: [spike], when: [step-sized]}
tags: [step, ground]
sound: tap
sample:
  parts:
    - {gesture: spike, corners: [[200, 620], [240, 590], [280, 620]]}
    - {gesture: spike, corners: [[280, 620], [320, 590], [360, 620]]}
params:
  lift_scale: 1.0            # thesis A.3: the arc's height is how high the foot lifts ...
  lift_cap_leg_ratio: 0.45   # ... up to this share of the leg length
states:
  - {name: DOWN, side: support, keyframe: stiff_down, backward: stiff_back_down, fraction: 0.22,
     behaviours: [support_leg, swing_planted, hips_over_feet, stiff_legs]}
  - {name: PASSING, side: support, keyframe: stiff_passing, backward: stiff_back_passing, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet, stiff_legs]}
  - {name: UP, side: support, keyframe: stiff_up, backward: stiff_back_up, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet, stiff_legs]}
  - {name: CONTACT, side: swing, keyframe: stiff_contact, backward: stiff_back_contact, fraction: 0.26, until: contact,
     behaviours: [support_leg, swing_arc, hips_over_feet, stiff_legs]}
