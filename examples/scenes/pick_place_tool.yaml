# instance-transfer suite, group tools — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group tools: its 4 instances and a target box"
tasks:
  - pick the allen key into the brown box
  - pick the red screwdriver by the handle into the brown box
  - pick the yellow screwdriver by the handle into the brown box
  - pick the wrench by the handle into the brown box
objects:
  - object: allen_key
  - object: red_screwdriver
  - object: yellow_screwdriver
  - object: wrench
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the allen key into the brown box, predicate: in_target, object: allen_key, target: brown_box}
- {task: pick the red screwdriver by the handle into the brown box, predicate: in_target, object: red_screwdriver, target: brown_box}
- {task: pick the yellow screwdriver by the handle into the brown box, predicate: in_target, object: yellow_screwdriver, target: brown_box}
- {task: pick the wrench by the handle into the brown box, predicate: in_target, object: wrench, target: brown_box}
