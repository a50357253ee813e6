# The default stick figure. Link lengths in screen pixels (thesis 3.2, Figure 3.3).
# The full character (masses, rest pose, drawing) is documented in characters/README.md.
name: Stick
links:
  pelvis: 28        # lowest torso link
  belly: 28         # middle torso link
  chest: 30         # upper torso link
  head: 34          # neck to crown
  upper_arm: 42
  lower_arm: 40
  thigh: 56
  shin: 56
  heel: 12          # ankle to heel
  toe: 14           # heel to toe tip
# --- read by the motion synthesis (doodles/character/model.py; characters/README.md) ---
masses: {pelvis: 12, belly: 12, chest: 14, head: 8, upper_arm: 3, lower_arm: 2,
         thigh: 10, shin: 5, heel: 1, toe: 0.5}     # relative; the CoM is their weighted mean
rest_pose: {}                                       # keyframe angles overriding 'stand' at rest
drawing: {colour: [40, 40, 60], far_colour: [120, 120, 150], width_px: 5, head_radius_ratio: 0.42}
