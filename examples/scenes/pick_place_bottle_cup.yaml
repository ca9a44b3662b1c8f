# instance-transfer suite, group bottle/cup — its 5 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group bottle/cup: its 5 instances and a target box"
tasks:
  - pick the blue water bottle and place it into the brown box
objects:
  - object: black_cup
  - object: white_mug
  - object: red_paper_cup
  - object: blue_water_bottle
  - object: green_bottle
  - object: brown_box
success:
  - task: pick the blue water bottle and place it into the brown box
    predicate: in_target
    object: blue_water_bottle
    target: brown_box
