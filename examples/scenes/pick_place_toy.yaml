# instance-transfer suite, group toys — its 4 instances and a target box
apiVersion: maniskill/v1
kind: Scene
description: "instance-transfer suite, group toys: its 4 instances and a target box"
tasks:
  - pick the penguin by its head and place it into the brown box
objects:
  - object: penguin
  - object: rubber_duck
  - object: teddy_bear
  - object: grey_elephant
  - object: brown_box
success:
  - task: pick the penguin by its head and place it into the brown box
    predicate: in_target
    object: penguin
    target: brown_box
