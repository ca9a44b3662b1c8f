# long-horizon suite — stack the cones
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite: stack the cones"
tasks:
  - stack the blue cone on the orange cone, then the yellow cone on the blue cone
objects:
  - object: orange_cone
  - object: blue_cone
  - object: yellow_cone
