# bound: the first bound of the way to a far stroke's start, from standing
# (doodles/motion/timeline.py, Flat.travel; 3D: doodles/world/perform3d.py, Ground3D.travel).
# No doodle makes it (no trigger): the travel is not a move of its own (owners' decision on
# the sixth outside review, F4), only the way to where the next stroke begins, so it is
# brief: about a second for 900 px, 1.3 s for 1200 (README, "the way to a far stroke").
# A jump's look, crouch, push, tuck, reach and land (keyframes.yaml bound_*; backwards the
# jump's backward keys), its time mostly the flight's: the bound is drawn in its flight's
# time over the flight's share here, the flight as long as the CoM needs at
# app.travel_flight_share of the joint-speed limit, so the speed governor never has to
# slow it. From standing a seventh of it is the crouch and a twentieth the push, a snap:
# given 0.08-0.12 of the bound the hips left the ground slower than the flight begins, the
# knees jerked 52-72 px a frame for an instant at lift-off and the governor slowed forward
# bounds of 500-640 px by 6-27 % (a fifth for the crouch until the seventh outside review:
# 0.14 pays for the higher bounds, still a crouch of 24-49 px in the 0.2 s before the push).
# The travel's last landing runs out (LANDING 0.16, the feet landing up to 0.55 of the leg
# ahead: 80 % of the x speed lost over 5-7 frames, it was 3-4, a dead stop; seventh review
# F4); the arrive's settle follows. A bound another follows is a bounce (timeline.BOUNCING,
# doodles/motion/synth/bounce.py): its landing is bounce_landing of it, the feet landing
# ahead as far as the CoM goes on over them, and the CoM keeps bounce_keep of the flight's
# x speed into the next one's push (rebound.yaml): it went 20 -> 0 px a frame and stood 2
# frames, two jumps with a dead stop between.
motion: bound
params:
  apex_margin_px: 8        # as jump.yaml's
  catch_lift_px: 10
  catch_by: 0.6
  landing_lead_leg: 0.55   # the last landing's feet reach this far ahead: it runs out
  bounce_landing: 0.07     # LANDING's share when another bound follows (rebound.yaml) ...
  bounce_keep: 0.7         # ... and the share of the flight's x speed kept where they meet
  bounce_lead_leg: 0.6     # ... its feet landing up to this share of the leg ahead
states:
  - {name: ANTICIPATE, keyframe: bound_anticipate, backward: jump_back_anticipate, fraction: 0.14, behaviours: [{plant_feet: {feet: both}}]}
  - {name: LAUNCH, keyframe: bound_launch, backward: jump_back_launch, fraction: 0.05, behaviours: [{plant_feet: {feet: both}}]}
  - {name: ASCENT, keyframe: bound_ascent, backward: bound_back_ascent, fraction: 0.325, behaviours: [flight]}
  - {name: DESCENT, keyframe: bound_descent, backward: bound_back_descent, fraction: 0.325, until: contact,
     behaviours: [{flight: {lands_on: both}}]}
  - {name: LANDING, keyframe: bound_landing, backward: jump_back_landing, fraction: 0.16, behaviours: [{plant_feet: {feet: both}}]}
