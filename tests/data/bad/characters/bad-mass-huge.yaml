name: Stick
links: {pelvis: 28, belly: 28, chest: 30, head: 34, upper_arm: 42, lower_arm: 40, thigh: 56, shin: 56,
  heel: 12, toe: 14}
masses: {pelvis: 12, belly: 12, chest: 14, head: 1.0e+308, upper_arm: 3, lower_arm: 2, thigh: 10, shin: 5,
  heel: 1, toe: 0.5}
rest_pose: {}
drawing:
  colour: [40, 40, 60]
  far_colour: [120, 120, 150]
  width_px: 5
  head_radius_ratio: 0.42
