# instance-transfer suite, group lego structures — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group lego structures: its 4 instances and a target box"
tasks:
  - pick the lego tower by the yellow part and place it into the brown box
objects:
  - object: red_lego
  - object: yellow_lego
  - object: blue_lego
  - object: lego_tower
  - object: brown_box
success:
  - task: pick the lego tower by the yellow part and place it into the brown box
    predicate: in_target
    object: lego_tower
    target: brown_box
