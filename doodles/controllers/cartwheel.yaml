# cartwheel: a little loop, then a tall hat: arms up, over like a wheel with the arms and
# legs spread wide (a star), one turn per loop drawn, and down on both feet where the hat
# ends. Made of data only (doodles/controllers/README.md, "Adding a motion"): the flips'
# states and behaviours with poses of its own; the hat's top is how high it goes.
motion: cartwheel
priority: 150
trigger:                     # a big loop stays a flip, a little hat a hop
  pattern: [up-loop, hat]
  when: [{step-sized: [1]}, {jump-sized: [2]}]
tags: [airborne, flip]
sound: whoosh
sample:
  parts:
    - {gesture: up-loop, from: 200, width: 40, radius: 28}
    - {gesture: hat, corners: [[242, 620], [252, 500], [352, 500], [362, 620]]}
  moves: [[cartwheel, 1, 2]]
params:
  spin: travel                # the wheel turns the way the character travels: clockwise on
                              # screen rightwards, anticlockwise leftwards (hands down on the
                              # side it goes to; it turned clockwise both ways before)
  apex_margin_px: 8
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
  cart_star: {pelvis: 0, upper_arm_l: 150, upper_arm_r: 210, lower_arm_l: 0, lower_arm_r: 0,
              thigh_l: 50, thigh_r: -50, shin_l: 0, shin_r: 0, heel_l: 10, heel_r: 10}
  cart_open: {pelvis: 6, upper_arm_l: 140, upper_arm_r: 140, lower_arm_l: 10, lower_arm_r: 10,
              thigh_l: 25, thigh_r: 25, shin_l: 30, shin_r: 30}
# The wheel turns from the take-off (RISE spins, and has 0.14 of the move, from REACH and
# PUSH; issue 16's speed review: turning only once the star had opened, its foot went
# round at 87 px a frame, a cartwheel drawn in 0.5 s played x3.3, in 1 s x1.66)
states:
  - {name: REACH, keyframe: cart_reach, backward: cart_back_reach, fraction: 0.12, behaviours: [plant_feet]}
  - {name: PUSH, keyframe: cart_push, backward: cart_back_push, fraction: 0.08, behaviours: [plant_feet]}
  - {name: RISE, keyframe: cart_star, fraction: 0.14, behaviours: [spin, flight]}
  - {name: WHEEL, keyframe: cart_star, fraction: 0.34, until: loops, behaviours: [spin, flight]}
  - {name: OPEN, keyframe: cart_open, fraction: 0.10, until: contact, behaviours: [spin, flight]}
  - {name: LANDING, keyframe: flip_landing, backward: flip_back_landing, fraction: 0.12, behaviours: [plant_feet]}
  - {name: FOLLOWTHROUGH, keyframe: stand, fraction: 0.10, behaviours: [plant_feet]}
