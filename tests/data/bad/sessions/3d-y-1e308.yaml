format: motion-doodles-session
version: 1
level: default
character: default
mode: 3d
strokes:
- - [200, 1.0e+308, 0]
  - [260, -1.0e+308, 0.2]
camera:
  eye: [0.0, 2.5, 9.0]
  target: [0.0, 0.6, 0.0]
  up: [0.0, 1.0, 0.0]
  fov_y_deg: 40.0
