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
  ablation: none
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:a8cb5e8172720db7f6efad0f6ef0ea3e282b23f15bc37590d628de14e0e9bcb4
  cache_key: sha256:08ca8ccb015fc6fa3800cb6baad467b963b5f7cd9bd33936fe4d9b41a0fe6454
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
