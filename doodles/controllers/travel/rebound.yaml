# rebound: a bound of the way to a far stroke's start after the one before (bound.yaml):
# from its landing crouch straight into the next push, less crouch between bounds than
# from standing (sixth outside review, F4: the bounds took the travel's time, 0.46 s each
# with a 0.2 s wind-up and a held landing). No doodle makes it (no trigger). The landing
# before went on over the feet (a bounce: doodles/motion/synth/bounce.py), so its wind-up
# is a push and no crouch, 0.08 of it, about 0.04 s, the CoM speeding up from the landing's
# 0.7 of the flight's x speed to the next flight's (seventh outside review, F4: the x speed
# went 20 -> 0 px a frame between bounds and stood 2 frames; given 0.15 of the bound the
# CoM went 91 px past the feet before it left them, the hips dropping to reach, x1.38).
# Its flight tucks deeper (rebound_ascent).
motion: rebound
params:
  apex_margin_px: 8        # as jump.yaml's
  catch_lift_px: 10
  catch_by: 0.6
  landing_lead_leg: 0.55   # the last landing's feet reach this far ahead: it runs out
  bounce_landing: 0.09     # LANDING's share when another bound follows (timeline.BOUNCING)
  bounce_keep: 0.7         # ... and the share of the flight's x speed kept where they meet
  bounce_lead_leg: 0.6     # ... its feet landing up to this share of the leg ahead
  landing_lead_leg: 0.55   # the travel's last landing's feet reach this far ahead: it runs out
states:
  - {name: ANTICIPATE, keyframe: bound_anticipate, backward: jump_back_anticipate, fraction: 0.02, behaviours: [{plant_feet: {feet: both}}]}
  - {name: LAUNCH, keyframe: bound_launch, backward: jump_back_launch, fraction: 0.06, behaviours: [{plant_feet: {feet: both}}]}
  - {name: ASCENT, keyframe: rebound_ascent, backward: bound_back_ascent, fraction: 0.40, behaviours: [flight]}
  - {name: DESCENT, keyframe: bound_descent, backward: bound_back_descent, fraction: 0.40, until: contact,
     behaviours: [{flight: {lands_on: both}}]}
  - {name: LANDING, keyframe: bound_landing, backward: jump_back_landing, fraction: 0.16, behaviours: [{plant_feet: {feet: both}}]}
