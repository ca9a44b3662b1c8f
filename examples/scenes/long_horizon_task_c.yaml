# long-horizon suite, Task C (11 steps)
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite, Task C (11 steps)"
tasks:
  - pick the yellow lego and the blue lego into the black cup, pick the red lego into the red bowl, pour the black cup into the brown box, pick the red bowl and place it into the brown box
objects:
  - object: yellow_lego
  - object: blue_lego
  - object: red_lego
  - object: black_cup
  - object: red_bowl
  - object: brown_box
success:
  - task: pick the yellow lego and the blue lego into the black cup, pick the red lego into the red bowl, pour the black cup into the brown box, pick the red bowl and place it into the brown box
    predicate: sequence
    steps:
      - {predicate: in_target, object: yellow_lego, target: black_cup}
      - {predicate: in_target, object: blue_lego, target: black_cup}
      - {predicate: in_target, object: red_lego, target: red_bowl}
      - {predicate: in_target, object: yellow_lego, target: brown_box}
      - {predicate: in_target, object: blue_lego, target: brown_box}
      - {predicate: in_target, object: red_bowl, target: brown_box}
