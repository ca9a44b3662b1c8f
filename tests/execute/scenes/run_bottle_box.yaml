# Fixed positions for the end-to-end test of a pick-and-place outside the lego group (the
# bottle/cup group): a side grasp of the green bottle, carried into the box.
apiVersion: maniskill/v1
kind: Scene
description: "msf run tests: the green bottle and the brown box at fixed positions"
tasks: []
objects:
  - object: green_bottle
    position: [0.40, -0.05]
    yaw: 0
  - object: brown_box
    position: [0.45, -0.22]
    yaw: 0
