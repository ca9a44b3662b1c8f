# Fixed positions for the end-to-end tests of `msf run` (no seed decides where anything is).
apiVersion: maniskill/v1
kind: Scene
description: "msf run tests: a cone, a toy, a lego and a box at fixed positions"
tasks: []
objects:
  - object: blue_cone
    position: [0.38, 0.20]
    yaw: 0
  - object: penguin
    position: [0.38, -0.02]
    yaw: 0
  - object: red_lego
    position: [0.47, -0.11]
    yaw: 90
  - object: brown_box
    position: [0.45, -0.25]
    yaw: 0
