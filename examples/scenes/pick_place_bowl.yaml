# instance-transfer suite, group bowl — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group bowl: its 4 instances and a target box"
tasks:
  - pick the red bowl into the brown box
  - pick the white bowl into the brown box
  - pick the green bowl into the brown box
  - pick the blue bowl into the brown box
objects:
  - object: red_bowl
  - object: white_bowl
  - object: green_bowl
  - object: blue_bowl
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the red bowl into the brown box, predicate: in_target, object: red_bowl, target: brown_box}
- {task: pick the white bowl into the brown box, predicate: in_target, object: white_bowl, target: brown_box}
- {task: pick the green bowl into the brown box, predicate: in_target, object: green_bowl, target: brown_box}
- {task: pick the blue bowl into the brown box, predicate: in_target, object: blue_bowl, target: brown_box}
