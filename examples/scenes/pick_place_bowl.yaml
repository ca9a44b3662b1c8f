# instance-transfer suite, group bowl — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group bowl: its 4 instances and a target box"
tasks:
  - pick the red bowl and place it into the brown box
objects:
  - object: red_bowl
  - object: white_bowl
  - object: green_bowl
  - object: blue_bowl
  - object: brown_box
success:
  - task: pick the red bowl and place it into the brown box
    predicate: in_target
    object: red_bowl
    target: brown_box
