format: motion-doodles-session
version: 1
level: default
character: default
mode: 3d
strokes:
- - [200, 620, 0.0]
  - [230, 590, 0.1]
  - [260, 580, 0.2]
  - [290, 590, 0.3]
  - [320, 620, 0.4]
camera:
  eye: ['0', '2.5', '9']
  target: [0.0, 0.6, 0.0]
  up: [0.0, 1.0, 0.0]
  fov_y_deg: 40.0
