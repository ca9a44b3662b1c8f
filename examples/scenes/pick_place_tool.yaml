# instance-transfer suite, group tools — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group tools: its 4 instances and a target box"
tasks:
  - pick the allen key and place it into the brown box
objects:
  - object: allen_key
  - object: red_screwdriver
  - object: yellow_screwdriver
  - object: wrench
  - object: brown_box
success:
  - task: pick the allen key and place it into the brown box
    predicate: in_target
    object: allen_key
    target: brown_box
