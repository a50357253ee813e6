format: motion-doodles-session
version: 1
level: café
character: default
mode: 2d
strokes: []
