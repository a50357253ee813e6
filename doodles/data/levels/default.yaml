# Meadow: flat ground. Screen pixels, y down. Keys are documented in levels/README.md.
name: Meadow
width: 1280
height: 720
sky: [236, 244, 252]              # the sky colour, [red, green, blue] 0-255
ground_colour: [120, 170, 90]     # the ground's fill colour
ground: [[0, 620], [1280, 620]]   # the ground profile, a polyline left to right
start_x: 200                      # where the character stands at the start
props:                            # things drawn in the scene (pictures only, except box)
  - {kind: cloud, x: 320, y: 250, size: 1.2}
  - {kind: cloud, x: 900, y: 220}
  - {kind: tree, x: 60, size: 1.1}
  - {kind: tree, x: 1220, size: 0.9}
  - {kind: flag, x: 1100}
goal: {kind: reach, x: 1100}      # walk, jump or flip all the way to the flag
