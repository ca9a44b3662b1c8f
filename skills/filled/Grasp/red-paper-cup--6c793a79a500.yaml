apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red paper cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the red paper cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the red paper cup's rim opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:85def7c01d9c8d1067da3a12e7f413d55c4e37550c2c2bcd40a734e09d76204b
  cache_key: sha256:2ba503b006038869209eb48b1c33fb4d55d278f9acf207bdb3155f1d50be2717
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
