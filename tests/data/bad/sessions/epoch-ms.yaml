format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [200.0, 620, 1700000000000.0]
  - [230.0, 590.0, 1700000000100.0]
  - [260.0, 580.0, 1700000000200.0]
  - [290.0, 590.0, 1700000000300.0]
  - [320.0, 620.0, 1700000000400.0]
