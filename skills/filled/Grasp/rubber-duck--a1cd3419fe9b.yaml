apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: rubber duck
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
        description: a point on the left side of the rubber duck's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the rubber duck's head, opposite grasp_left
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
  prompt_hash: sha256:7caecd98595eb247f3f8bc6387f7184856675e75783219fa7fd01da28f402c63
  cache_key: sha256:7d0d8755eae751ca68c0d3420ec3a6b2f3e3c0a758ca26bb8239f7dc9b7b1cb6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
