# instance-transfer suite, group bottle/cup — its 5 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group bottle/cup: its 5 instances and a target box"
tasks:
  - pick the black cup into the brown box
  - pick the white mug by its handle into the brown box
  - pick the red paper cup into the brown box
  - pick the blue water bottle into the brown box
  - pick the green bottle into the brown box
objects:
  - object: black_cup
  - object: white_mug
  - object: red_paper_cup
  - object: blue_water_bottle
  - object: green_bottle
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the black cup into the brown box, predicate: in_target, object: black_cup, target: brown_box}
- {task: pick the white mug by its handle into the brown box, predicate: in_target, object: white_mug, target: brown_box}
- {task: pick the red paper cup into the brown box, predicate: in_target, object: red_paper_cup, target: brown_box}
- {task: pick the blue water bottle into the brown box, predicate: in_target, object: blue_water_bottle, target: brown_box}
- {task: pick the green bottle into the brown box, predicate: in_target, object: green_bottle, target: brown_box}
