# long-horizon suite — pick and place 6 objects into the brown box
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite: pick and place 6 objects into the brown box"
tasks:
  - pick the red lego, the black cup, the penguin, the black pen, the green bowl and the allen key into the brown box
objects:
  - object: red_lego
  - object: black_cup
  - object: penguin
  - object: black_pen
  - object: green_bowl
  - object: allen_key
  - {object: large_brown_box, id: brown_box}
success:
- task: pick the red lego, the black cup, the penguin, the black pen, the green bowl and the allen key into the brown box
  predicate: sequence
  steps:
  - {predicate: in_target, object: red_lego, target: brown_box}
  - {predicate: in_target, object: black_cup, target: brown_box}
  - {predicate: in_target, object: penguin, target: brown_box}
  - {predicate: in_target, object: black_pen, target: brown_box}
  - {predicate: in_target, object: green_bowl, target: brown_box}
  - {predicate: in_target, object: allen_key, target: brown_box}
