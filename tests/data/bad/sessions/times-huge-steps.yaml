format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200.0, 620, 0.0]
  - [230.0, 590.0, 1.0e+300]
  - [260.0, 580.0, 2.0e+300]
  - [290.0, 590.0, 3.0e+300]
  - [320.0, 620.0, 4.0e+300]
