# cartwheel: a little loop, then a tall hat: arms up, hand, hand on the ground, over them
# with the legs spread, then foot, foot, about where the hat ends. One turn (a loop drawn
# twice still turns once: left to do). The hat's top is how high the feet go as they pass
# over, within reach of a body standing on its straight arms (the `wheel` behaviour,
# doodles/motion/synth/wheel.py: the legs spread as wide as puts them there).
motion: cartwheel
priority: 150
trigger:                     # a big loop stays a flip, a little hat a hop
  pattern: [up-loop, hat]
  when: [{step-sized: [1]}, {jump-sized: [2]}]
tags: [airborne, flip]        # (both feet leave the ground; it turns over)
sound: whoosh
sample:
  parts:
    - {gesture: up-loop, from: 200, width: 40, radius: 28}
    - {gesture: hat, corners: [[242, 620], [252, 410], [352, 410], [362, 620]]}   # how high
                              # the feet go over the hands (210 px: within a body's reach)
  moves: [[cartwheel, 1, 2]]
params:                      # (the wheel turns the way it travels, clockwise on screen
                             # rightwards: synth/wheel.py, as `spin: travel` turned the star)
  catch_lift_px: 10
  catch_by: 0.6
keyframes:
  cart_reach: {base: jump_anticipate, pelvis: 20, upper_arm_l: 150, upper_arm_r: 150,
               lower_arm_l: 5, lower_arm_r: 5}
  cart_push: {base: jump_launch, upper_arm_l: 170, upper_arm_r: 170, lower_arm_l: 0,
              lower_arm_r: 0, thigh_l: 30, shin_l: 10}
  # leftwards it leans back into the travel as the arms go up (the character faces right)
  cart_back_reach: {base: cart_reach, pelvis: -12, belly: -6, chest: -6, head: 12,
                    thigh_l: 55, thigh_r: 55, shin_l: 100, shin_r: 100}
  cart_back_push: {base: cart_push, pelvis: -14, head: 8}
  # the wheel's top (upside down over the hands, as WHEEL ends): the arms overhead, the
  # legs spread; how far apart is planned from the drawn height (synth/wheel.py)
  cart_star: {pelvis: 0, upper_arm_l: 160, upper_arm_r: 200, lower_arm_l: 0, lower_arm_r: 0,
              thigh_l: 45, thigh_r: -45, shin_l: 0, shin_r: 0, heel_l: 0, heel_r: 0}
  # coming up onto the feet (as OVER ends): the legs closing to a stance, arms still up
  cart_over: {pelvis: 0, upper_arm_l: 165, upper_arm_r: 195, lower_arm_l: 5, lower_arm_r: 5,
              thigh_l: 18, thigh_r: -18, shin_l: 4, shin_r: 4, heel_l: 0, heel_r: 0}
  cart_land: {base: stand, upper_arm_l: 110, upper_arm_r: 110, lower_arm_l: 15,
              lower_arm_r: 15, thigh_l: 12, thigh_r: -12, shin_l: 8, shin_r: 8}
# Hand, hand, foot, foot (issue 16, fifth outside review F3: it turned a star in the air
# above the hat, no hand lower than 62 px): WHEEL and OVER run the `wheel` behaviour, one
# turn over the hands, upside down as WHEEL ends; the feet come down about the doodle's
# end, apart (the recovery steps them together); the hat's top is how high the feet go as
# they pass over, within reach of a body on its hands (synth/wheel.py says how). The
# turn has 0.72 of the time (its pace within follows its fastest joint): drawn in 1 s it
# plays in 1 s, nothing over 36 px a frame.
states:
  - {name: REACH, keyframe: cart_reach, backward: cart_back_reach, fraction: 0.07, behaviours: [plant_feet]}
  - {name: PUSH, keyframe: cart_push, backward: cart_back_push, fraction: 0.05, behaviours: [plant_feet]}
  - {name: WHEEL, keyframe: cart_star, fraction: 0.36, behaviours: [wheel]}
  - {name: OVER, keyframe: cart_over, fraction: 0.36, behaviours: [wheel]}
  - {name: LANDING, keyframe: cart_land, fraction: 0.08, behaviours: [plant_feet]}
  - {name: FOLLOWTHROUGH, keyframe: stand, fraction: 0.08, behaviours: [plant_feet]}
