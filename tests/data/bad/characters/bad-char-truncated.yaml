name: Stick
links: {pelvis: 28, belly: 28, chest: 30, head: 34, upper_arm: 42, lower_arm: 40, thigh: 56, shin: 56,
  heel: 12, toe: 14}
masses: {pelvis: 12,