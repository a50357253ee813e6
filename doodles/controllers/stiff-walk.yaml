# stiff-walk: a low, short spike: both legs kept straight (thesis A.3).
# One drawn arc is one step (thesis A.3, Table A.3). The walk cycle is
# CONTACT -> DOWN -> PASSING -> UP -> CONTACT (left and right mirrored); a step starts just
# after the support foot's CONTACT and ends on the swing foot's CONTACT: the arc ends
# there, and the step's last tenth holds that foot down on the ground (a second CONTACT:
# the straight legs land with a stamp, and the foot is down when the step ends however
# fast it was drawn). State names carry the side: DOWN/PASSING/UP of the support foot, CONTACT of the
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
  - {name: CONTACT, side: swing, keyframe: stiff_contact, backward: stiff_back_contact, fraction: 0.16,
     behaviours: [support_leg, swing_arc, hips_over_feet, stiff_legs]}
  # ... and the step ends with the foot down: drawn fast (0.12 s), the foot met the ground
  # at the step's very end, so the last frame shown had it 3-30 px up and it came down at
  # the next move's first frame (issue 16). (No `until: contact`: that event is a flight's
  # touch-down, fsm.py; a stiff walk never flies.)
  - {name: CONTACT, side: swing, keyframe: stiff_stamp, backward: stiff_back_stamp, fraction: 0.10,
     behaviours: [support_leg, swing_planted, hips_over_feet, stiff_legs]}
