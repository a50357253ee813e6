# hop: the hat gesture: a one-legged hop; the other foot comes down at the end.
# States, keyframes and timing from thesis Table A.1. Each state ends on its keyframe;
# 'fraction' is its share of the gesture's drawing time; DESCENT ends on ground contact
# (its fraction is the time planned for it). Behaviours: doodles/motion/synth/behaviours.py.
motion: hop
priority: 70
trigger: {pattern: [hat]}
tags: [airborne]
sound: spring
sample:
  parts:
    - {gesture: hat, corners: [[200, 620], [215, 520], [320, 520], [335, 620]]}
params:
  apex_margin_px: 8        # thesis A.1: a too-low apex is raised this far above take-off
  catch_lift_px: 10        # a foot still in the air comes down on a low arc this high
  catch_by: 0.9            # ... and is down by this share of the state (then it settles): a
                           # short follow-through does not snap the free foot down
states:
  - {name: ANTICIPATE, keyframe: hop_anticipate, backward: hop_back_anticipate, fraction: 0.20, behaviours: [{plant_feet: {feet: support}}]}
  - {name: LAUNCH, keyframe: hop_launch, backward: hop_back_launch, fraction: 0.14, behaviours: [{plant_feet: {feet: support}}, tuck]}
  - {name: ASCENT, keyframe: hop_ascent, backward: hop_back_ascent, fraction: 0.21, behaviours: [flight, tuck]}
  - {name: DESCENT, keyframe: hop_coming_down, backward: hop_back_descent, fraction: 0.21, until: contact,
     behaviours: [{flight: {lands_on: support}}, tuck]}
  - {name: LANDING, keyframe: hop_landing, backward: hop_back_landing, fraction: 0.12, behaviours: [{plant_feet: {feet: support}}, tuck]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_rise, backward: jump_back_landing_rise, fraction: 0.12, behaviours: [plant_feet]}
