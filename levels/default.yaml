# Meadow: flat ground. Screen pixels, y down. Keys are documented in levels/README.md.
name: Meadow
width: 1280
height: 720
ground: [[0, 620], [1280, 620]]   # the ground profile, a polyline left to right
start_x: 200                      # where the character stands at the start
