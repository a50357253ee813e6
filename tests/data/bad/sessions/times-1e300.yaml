format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200.0, 620, 0.0]
  - [230.0, 590.0, 0.1]
  - [260.0, 580.0, 0.2]
  - [290.0, 590.0, 0.30000000000000004]
  - [320.0, 620.0, 0.4]
  - [440, 620, 1.0e+300]
