# instance-transfer suite, group lego structures — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group lego structures: its 4 instances and a target box"
tasks:
  - pick the red lego into the brown box
  - pick the yellow lego into the brown box
  - pick the blue lego into the brown box
  - pick the lego tower by the yellow part into the brown box
objects:
  - object: red_lego
  - object: yellow_lego
  - object: blue_lego
  - object: lego_tower
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the red lego into the brown box, predicate: in_target, object: red_lego, target: brown_box}
- {task: pick the yellow lego into the brown box, predicate: in_target, object: yellow_lego, target: brown_box}
- {task: pick the blue lego into the brown box, predicate: in_target, object: blue_lego, target: brown_box}
- {task: pick the lego tower by the yellow part into the brown box, predicate: in_target, object: lego_tower, target: brown_box}
