# Targets that are not among the paper's 30 pick-and-place instances (group container).
objects:
  brown_box:
    group: container
    kappa: {rigidity: rigid, size: large, shape: concave}
    colour: brown
    description: an open brown cardboard box, 18 x 14 cm, 7 cm tall
    mass: 0.15
    friction: 0.8
    shape: {kind: box, length: 0.14, width: 0.18, height: 0.07, wall: 0.005}
