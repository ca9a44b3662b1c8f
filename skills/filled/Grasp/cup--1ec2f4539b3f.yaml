apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: cup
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
        description: the point of the cup's body wall nearest the robot, at mid-height, below the rim
      grasp_right:
        role: held
        description: the point of the cup's body wall farthest from the robot, opposite grasp_left, at the same height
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
  prompt_hash: sha256:e52b45363479731d6ef78e822df987e14dfd35550e9f2d4202e1e99ea53ae06e
  cache_key: sha256:b4d70c2e205b151f88e8cfb6852bab6aa55262390dc121bd5441f0b010a0515f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - 'need Rotate.side_grasp (rotate.skill:15) decided grasp_left, grasp_right, normal: Rotate tilts the object next: a top-down rim grasp would put the gripper in the way of the tilt and collide, so grasp the body from the side.'
  - size medium; contract normal horizontal
  warnings: []
