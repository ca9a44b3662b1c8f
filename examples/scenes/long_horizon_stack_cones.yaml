# long-horizon suite — stack the cones
apiVersion: maniskill/v1
kind: Scene
description: "long-horizon suite: stack the cones"
tasks:
  - stack the blue cone on the orange cone, then stack the yellow cone on the blue cone
objects:
  - object: orange_cone
  - object: blue_cone
  - object: yellow_cone
success:
- task: stack the blue cone on the orange cone, then stack the yellow cone on the blue cone
  predicate: sequence
  steps:
  - {predicate: cone_stacked, object: blue_cone, target: orange_cone}
  - {predicate: cone_stacked, object: yellow_cone, target: blue_cone}
