# tiptoe: as walk, apex early in the step: on the toes, knees soft, hands up.
# One drawn arc is one step (thesis A.3, Table A.3). The walk cycle is
# CONTACT -> DOWN -> PASSING -> UP -> CONTACT (left and right mirrored); a step starts just
# after the support foot's CONTACT and ends on the swing foot's CONTACT, where the arc
# ends. State names carry the side: DOWN/PASSING/UP of the support foot, CONTACT of the
# swing foot, as the thesis names them. Keyframes are authored with the left foot swinging.
motion: tiptoe
priority: 20
trigger: {pattern: [arc], when: [step-sized, apex-early]}
tags: [step, ground]
sound: tap
sample:
  parts:
    - {gesture: arc, from: 200, to: 270, height: 32, apex: 0.2}
    - {gesture: arc, from: 270, to: 340, height: 32, apex: 0.2}
params:
  lift_scale: 1.0            # thesis A.3: the arc's height is how high the foot lifts ...
  lift_cap_leg_ratio: 0.45   # ... up to this share of the leg length
states:
  - {name: DOWN, side: support, keyframe: tiptoe_down, backward: tiptoe_back_down, fraction: 0.22,
     behaviours: [support_leg, swing_planted, hips_over_feet]}
  - {name: PASSING, side: support, keyframe: tiptoe_passing, backward: tiptoe_back_passing, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: UP, side: support, keyframe: tiptoe_up, backward: tiptoe_back_up, fraction: 0.26,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: CONTACT, side: swing, keyframe: tiptoe_contact, backward: tiptoe_back_contact, fraction: 0.26, until: contact,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
