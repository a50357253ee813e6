# arrive: the end of the way to a far stroke's start, after the last bound's landing
# (doodles/motion/timeline.py, travel): the crouch settles over the feet, the head coming
# up and the arms settling (a drawn jump's follow-through, jump_landing_hold, as brief as
# app.travel_arrive_s), so the stroke's first move starts from a body at rest over its feet.
# Straight out of the landing (the CoM still 10-45 px ahead of the feet, the arms forward)
# a 3D stroke's first move turning on its heel swung the hands 43-46 px a frame. No doodle
# makes it (no trigger).
motion: arrive
params:
  settle_weight: 1         # the CoM goes straight to over the feet (recoveries' rule)
states:
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_hold, backward: jump_back_landing_hold, fraction: 1.0, behaviours: [plant_feet]}
