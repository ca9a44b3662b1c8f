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
        description: the point of the green bottle's body nearest the robot, at a third of its height
      grasp_right:
        role: held
        description: the point of the green bottle's body farthest from the robot, opposite grasp_left, at the same height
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:abcd4d9e6bd61ba05bc9a82848f4dee365639f36cb0dd9ecc7e664c4e0cfa7a1
  cache_key: sha256:c9a180066a9466d1bf29b9a59b42b07cc178291c5b8a3c965649d34cca9a470c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
