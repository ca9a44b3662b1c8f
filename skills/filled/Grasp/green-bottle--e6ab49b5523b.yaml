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
  ablation: a2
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
  prompt_hash: sha256:3eaa754b7179a0f99cd1cc489a45397bd2d8a61117e370d745d962453c5557d1
  cache_key: sha256:9a0731e4922701462e9c6e1749cdecef4d0dc27ae0f322e9025cfcb27f036f8f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal upright
  warnings: []
