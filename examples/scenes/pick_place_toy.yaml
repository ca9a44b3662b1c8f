# instance-transfer suite, group toys — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group toys: its 4 instances and a target box"
tasks:
  - pick the penguin by its head into the brown box
  - pick the rubber duck by its head into the brown box
  - pick the teddy bear by its head into the brown box
  - pick the grey elephant by its head into the brown box
objects:
  - object: penguin
  - object: rubber_duck
  - object: teddy_bear
  - object: grey_elephant
  - {object: large_brown_box, id: brown_box}
success:
- {task: pick the penguin by its head into the brown box, predicate: in_target, object: penguin, target: brown_box}
- {task: pick the rubber duck by its head into the brown box, predicate: in_target, object: rubber_duck, target: brown_box}
- {task: pick the teddy bear by its head into the brown box, predicate: in_target, object: teddy_bear, target: brown_box}
- {task: pick the grey elephant by its head into the brown box, predicate: in_target, object: grey_elephant, target: brown_box}
