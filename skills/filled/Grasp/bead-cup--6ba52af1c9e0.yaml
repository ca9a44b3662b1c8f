apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: bead cup
  target: null
  mode: null
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, @above target)
    - Rotate(held, @tilt target)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the bead cup's body wall nearest the robot, at mid-height, below the rim
      grasp_right:
        role: held
        description: the point of the bead cup's body wall farthest from the robot, opposite grasp_left, at the same height
    normal:
      constraint: horizontal
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:239bd40fcfabf25ef8891c30b2d4257046b5dda09f8cef42fd8e81eca728e933
  cache_key: sha256:97a17a7e5753d2ec3498ba517092ca49da9a932688c8ff7438e890f7802ddce7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - 'need Rotate.side_grasp (rotate.skill:15) decided grasp_left, grasp_right, normal: Rotate tilts the object next: a top-down rim grasp would put the gripper in the way of the tilt and collide, so grasp the body from the side.'
  - size medium; contract normal horizontal
  warnings: []
