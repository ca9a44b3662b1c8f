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
  # The suites' target box (examples/scenes/pick_place_*, long_horizon_six_objects and
  # _task_c, id brown_box): the 18 x 14 cm box above cannot take the 18 cm white bowl,
  # the 15 cm red bowl, the 20 cm screwdriver or the 21 cm towel, nor the six objects of
  # the long-horizon task side by side (tests/sim/test_goals_reachable.py).
  large_brown_box:
    group: container
    kappa: {rigidity: rigid, size: large, shape: concave}
    colour: brown
    description: a large open brown cardboard box, 28 x 24 cm, 7 cm tall
    mass: 0.25
    friction: 0.8
    shape: {kind: box, length: 0.24, width: 0.28, height: 0.07, wall: 0.005}
