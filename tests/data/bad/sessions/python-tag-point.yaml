format: motion-doodles-session
version: 1
level: default
character: default
mode: 2d
strokes: [[[!!python/object/apply:os.getpid [], 1, 0]]]
