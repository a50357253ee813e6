format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200.0, 620.0, 0.0]
  - [230.0, -7.5e+299, 0.1]
  - [260.0, -1.0e+300, 0.2]
  - [290.0, -7.5e+299, 0.30000000000000004]
  - [320.0, 620.0, 0.4]
