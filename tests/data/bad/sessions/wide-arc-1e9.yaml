format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200.0, 620, 0.0]
  - [300000200.0, 590.0, 0.1]
  - [600000200.0, 580.0, 0.2]
  - [900000200.0, 590.0, 0.30000000000000004]
  - [1200000200.0, 620.0, 0.4]
