# instance-transfer suite, group cone — its 3 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group cone: its 3 instances and a target box"
tasks:
  - pick the orange cone into the brown box
  - pick the blue cone into the brown box
  - pick the yellow cone into the brown box
objects:
  - object: orange_cone
  - object: blue_cone
  - object: yellow_cone
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the orange cone into the brown box, predicate: in_target, object: orange_cone, target: brown_box}
- {task: pick the blue cone into the brown box, predicate: in_target, object: blue_cone, target: brown_box}
- {task: pick the yellow cone into the brown box, predicate: in_target, object: yellow_cone, target: brown_box}
