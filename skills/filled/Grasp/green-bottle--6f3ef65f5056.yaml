apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: green bottle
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
        description: a point on the left side of the green bottle's cap, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the green bottle's cap, opposite grasp_left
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
  prompt_hash: sha256:8170171b13fe63b90a6f906619ebc2bf60bf1cc68c4cea4e4683e2ea46ed6a12
  cache_key: sha256:52805ad03a97e95bbb1283af9b308d35161ccd74e83f3f9c2f18f412389608d2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal upright
  warnings: []
