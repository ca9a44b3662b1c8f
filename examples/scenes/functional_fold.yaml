# functional suite: fold — a 10 x 10 vertex cloth towel flat in front of the robot; an edge
# folded to within 3 cm of the centre line counts (any of the four edges)
apiVersion: maniskill/v1
kind: Scene
description: "functional suite: fold an edge of the towel to its centre line"
tasks:
  - "fold the towel's edge to the center"
objects:
  - object: fold_towel
    position: [0.42, 0.0]
    yaw: 0
success:
- {task: fold the towel's edge to the center, predicate: edge_folded, object: fold_towel, edge: any}
