# functional suite: pour — a cup holding ten beads and the brown box as the pouring target
apiVersion: maniskill/v1
kind: Scene
description: "functional suite: pour the beads of the bead cup into the brown box"
tasks:
  - pour the bead cup into the brown box
objects:
  - object: bead_cup
  - object: brown_box
    position: [0.45, -0.22]
    yaw: 0
success:
- {task: pour the bead cup into the brown box, predicate: beads_in_target, object: bead_cup, target: brown_box}
