# stomp: as walk, apex late in the step: knee high, the foot slapped down flat.
# One drawn arc is one step (thesis A.3, Table A.3). The walk cycle is
# CONTACT -> DOWN -> PASSING -> UP -> CONTACT (left and right mirrored); a step starts just
# after the support foot's CONTACT and ends on the swing foot's CONTACT, where the arc
# ends. State names carry the side: DOWN/PASSING/UP of the support foot, CONTACT of the
# swing foot, as the thesis names them. Keyframes are authored with the left foot swinging.
motion: stomp
priority: 30
trigger: {pattern: [arc], when: [step-sized, apex-late]}
tags: [step, ground]
sound: tap
sample:
  parts:
    - {gesture: arc, from: 200, to: 280, height: 40, apex: 0.8}
    - {gesture: arc, from: 280, to: 360, height: 40, apex: 0.8}
params:
  lift_scale: 1.0            # thesis A.3: the arc's height is how high the foot lifts ...
  lift_cap_leg_ratio: 0.45   # ... up to this share of the leg length
  back_lift_front_u: 0.4     # stomping backwards the knee is hauled up in front too: the
                             # foot at its top this far through the swing, still in front,
                             # then driven down and back (planning.plan_arc; review 5 F6: a
                             # walk's step back, low under the body, hardly lifted the knee)
# heavy (issue 16: it read as a brisk march, then squatted before its first lift): the
# body rises as the knee is hauled up high (DOWN, PASSING, UP), the foot is slammed down
# (CONTACT, where the arc ends) and the body drops into the footfall (IMPACT: the knees
# give, the trunk and head sag, the arms hang) and holds there a moment (HOLD); the next
# step rises out of it. The last step's drop is in the stroke too, before the recovery
states:
  - {name: DOWN, side: support, keyframe: stomp_down, backward: stomp_back_down, fraction: 0.12,
     behaviours: [support_leg, swing_planted, hips_over_feet]}
  - {name: PASSING, side: support, keyframe: stomp_passing, backward: stomp_back_passing, fraction: 0.20,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: UP, side: support, keyframe: stomp_up, backward: stomp_back_up, fraction: 0.20,
     behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: CONTACT, side: swing, keyframe: stomp_contact, backward: stomp_back_contact, fraction: 0.22,
     until: contact, behaviours: [support_leg, swing_arc, hips_over_feet]}
  - {name: IMPACT, side: swing, keyframe: stomp_impact, backward: stomp_back_impact, fraction: 0.12,
     behaviours: [support_leg, swing_planted, hips_over_feet]}
  - {name: HOLD, side: swing, keyframe: stomp_hold, backward: stomp_back_hold, fraction: 0.14,
     behaviours: [support_leg, swing_planted, hips_over_feet]}
