# instance-transfer suite, group pen — its 3 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group pen: its 3 instances and a target box"
tasks:
  - pick the black pen into the brown box
  - pick the blue marker into the brown box
  - pick the yellow pencil into the brown box
objects:
  - object: black_pen
  - object: blue_marker
  - object: yellow_pencil
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the black pen into the brown box, predicate: in_target, object: black_pen, target: brown_box}
- {task: pick the blue marker into the brown box, predicate: in_target, object: blue_marker, target: brown_box}
- {task: pick the yellow pencil into the brown box, predicate: in_target, object: yellow_pencil, target: brown_box}
