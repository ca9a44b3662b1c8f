# long-horizon suite — pick and place 6 objects into the brown box
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite: pick and place 6 objects into the brown box"
tasks:
  - pick the red lego, the black cup, the penguin, the black pen, the green bowl and the allen key and place each into the brown box
objects:
  - object: red_lego
  - object: black_cup
  - object: penguin
  - object: black_pen
  - object: green_bowl
  - object: allen_key
  - object: brown_box
