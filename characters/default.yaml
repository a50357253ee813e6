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
