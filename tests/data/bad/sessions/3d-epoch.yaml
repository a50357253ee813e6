format: motion-doodles-session
version: 1
level: default
character: default
mode: 3d
strokes:
- - [200.0, 680, 1700000000.0]
  - [230.0, 650.0, 1700000000.1]
  - [260.0, 640.0, 1700000000.2]
  - [290.0, 650.0, 1700000000.3]
  - [320.0, 680.0, 1700000000.4]
camera:
  eye: [0.0, 2.5, 9.0]
  target: [0.0, 0.6, 0.0]
  up: [0.0, 1.0, 0.0]
  fov_y_deg: 40.0
