# long-horizon suite, Task C (11 steps)
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite, Task C (11 steps)"
tasks:
  - Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, pick red bowl and place into box
objects:
  - object: yellow_lego
  - object: blue_lego
  - object: red_lego
  - object: black_cup
  - object: red_bowl
  - {object: large_brown_box, id: brown_box}
success:
- task: Pick yellow lego and blue lego into cup, pick red lego into red bowl, pour cup into the box, pick red bowl and place into box
  predicate: sequence
  steps:
  - {predicate: in_target, object: yellow_lego, target: black_cup}
  - {predicate: in_target, object: blue_lego, target: black_cup}
  - {predicate: in_target, object: red_lego, target: red_bowl}
  - {predicate: in_target, object: yellow_lego, target: brown_box}
  - {predicate: in_target, object: blue_lego, target: brown_box}
  - {predicate: in_target, object: red_bowl, target: brown_box}
