# jump: an arc above jumpThreshold or longer than maxStepLength, feet together.
# States, keyframes and timing from thesis Table A.1. Each state ends on its keyframe;
# 'fraction' is its share of the gesture's drawing time; DESCENT ends on ground contact
# (its fraction is the time planned for it). Behaviours: doodles/motion/synth/behaviours.py.
# FOLLOWTHROUGH holds the landing crouch a beat (landing_hold, jump_landing_hold in
# keyframes.yaml): the next move, or the recovery after a stroke's last move, rises out of
# it once, so a landing absorbs, bottoms out, holds and rises over 0.3-0.5 s instead of
# springing up in 0.07 s, or rising 2-5 px a frame, holding and rising again (issue 16);
# jump-stomp ends its landing the same way; leap, hop and the flips rise to half-bent
# knees (jump_landing_rise).
motion: jump
priority: 40
trigger: {pattern: [arc], when: [jump-sized, feet-together]}
tags: [airborne]
sound: spring
sample:
  parts:
    - {gesture: arc, from: 200, to: 400, height: 160}
params:
  apex_margin_px: 8        # thesis A.1: a too-low apex is raised this far above take-off
  landing_hold: 1          # FOLLOWTHROUGH holds the landing crouch a beat (its keyframe only
                           # moves the head and arms); the next move or the recovery rises out
  catch_lift_px: 10        # a foot still in the air comes down on a low arc this high
  catch_by: 0.6            # ... and is down by this share of the state (then it settles)
states:
  - {name: ANTICIPATE, keyframe: jump_anticipate, backward: jump_back_anticipate, fraction: 0.20, behaviours: [{plant_feet: {feet: both}}]}
  - {name: LAUNCH, keyframe: jump_launch, backward: jump_back_launch, fraction: 0.14, behaviours: [{plant_feet: {feet: both}}]}
  - {name: ASCENT, keyframe: jump_ascent, backward: jump_back_ascent, fraction: 0.21, behaviours: [flight]}
  - {name: DESCENT, keyframe: jump_descent, backward: jump_back_descent, fraction: 0.21, until: contact,
     behaviours: [{flight: {lands_on: both}}]}
  - {name: LANDING, keyframe: jump_landing, backward: jump_back_landing, fraction: 0.12, behaviours: [{plant_feet: {feet: both}}]}
  - {name: FOLLOWTHROUGH, keyframe: jump_landing_hold, backward: jump_back_landing_hold, fraction: 0.12, behaviours: [plant_feet]}
