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
  schema_hash: sha256:7e9cf43be68ed9d4fdae299758add6eed8a3748bb34dd793f057a89d339b6bf5
  prompt_hash: sha256:e8751449957e0ad910801cbad8c0265170336d4043c2a0de19f85f8705f0a000
  cache_key: sha256:64eaee0a3c9eca64f5f74d51ff96f4ebc242e63688dbb284a2e7dbd1619d4fb9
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
