format: motion-doodles-session
version: 1
level: default
character: default
mode: 3d
camera: {eye: [.nan, 2.5, 9], target: [0, 0.6, 0], up: [0, 1, 0], fov_y_deg: 40}
strokes: [[[200, 620, 0], [260, 580, 0.2], [320, 620, 0.4]]]
