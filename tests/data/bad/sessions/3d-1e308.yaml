format: motion-doodles-session
version: 1
level: default
character: default
mode: 3d
strokes:
- - [1.0e+308, 620, 0]
  - [-1.0e+308, 580, 0.2]
  - [1.0e+308, 620, 0.4]
camera:
  eye: [0.0, 2.5, 9.0]
  target: [0.0, 0.6, 0.0]
  up: [0.0, 1.0, 0.0]
  fov_y_deg: 40.0
