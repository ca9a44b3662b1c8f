apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: teddy bear
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the teddy bear's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the teddy bear's head, opposite grasp_left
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
  prompt_hash: sha256:b1448b6d9744534bad514e704b5e7b52d5c4b59665aa1e0158fb39131d3a23c0
  cache_key: sha256:934f5604f890eb33980c2bd482be9cd13cc7e6d0089c4c676402dda76ad454b1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
