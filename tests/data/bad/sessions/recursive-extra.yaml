format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
notes: &n [*n]
strokes: [[[200, 620, 0], [320, 620, 0.4]]]
