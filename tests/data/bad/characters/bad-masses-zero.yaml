name: Stick
links: {pelvis: 28, belly: 28, chest: 30, head: 34, upper_arm: 42, lower_arm: 40, thigh: 56, shin: 56,
  heel: 12, toe: 14}
masses: {pelvis: 0, belly: 0, chest: 0, head: 0, upper_arm: 0, lower_arm: 0, thigh: 0, shin: 0, heel: 0,
  toe: 0}
rest_pose: {}
drawing:
  colour: [40, 40, 60]
  far_colour: [120, 120, 150]
  width_px: 5
  head_radius_ratio: 0.42
