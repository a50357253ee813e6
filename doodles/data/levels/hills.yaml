# Rolling hills: two round hills with a dip between them. Keys: levels/README.md.
name: Hills
width: 1280
height: 720
sky: [214, 234, 250]
ground_colour: [104, 168, 84]
ground: [[0, 638], [40, 630], [80, 619], [120, 605], [160, 592], [200, 581], [240, 573],
         [280, 569], [320, 568], [360, 571], [400, 578], [440, 588], [480, 599], [520, 612],
         [560, 624], [600, 633], [640, 638], [680, 637], [720, 630], [760, 617], [800, 601],
         [840, 583], [880, 568], [920, 559], [960, 556], [1000, 561], [1040, 574],
         [1080, 590], [1120, 608], [1160, 624], [1200, 635], [1240, 640], [1280, 638]]
start_x: 120
props:
  - {kind: cloud, x: 250, y: 250}
  - {kind: cloud, x: 760, y: 230, size: 0.8}
  - {kind: tree, x: 640, size: 0.8}
  - {kind: tree, x: 1240, size: 1.0}
  - {kind: flag, x: 960}
goal: {kind: reach, x: 960}       # climb to the flag on top of the big hill
