format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes:
- - {x: 1, y: 2, t: 0}
