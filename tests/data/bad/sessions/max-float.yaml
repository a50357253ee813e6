format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - [1.7976931348623157e+308, 1.7976931348623157e+308, 0]
  - [-1.7976931348623157e+308, 620, 0.2]
