# instance-transfer suite, group cables/towels: a cable, a rope, a towel and a target box (cloth — slower)
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group cables/towels: a cable, a rope, a towel and a target box (cloth: slower)"
tasks:
  - pick the black usb cable into the brown box
  - pick the red rope into the brown box
  - pick the blue towel into the brown box
objects:
  - object: black_usb_cable
  - object: red_rope
  - object: blue_towel
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the black usb cable into the brown box, predicate: in_target, object: black_usb_cable, target: brown_box}
- {task: pick the red rope into the brown box, predicate: in_target, object: red_rope, target: brown_box}
- {task: pick the blue towel into the brown box, predicate: in_target, object: blue_towel, target: brown_box}
