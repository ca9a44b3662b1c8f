apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red rope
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
        description: a point on one side of the red rope at the middle of its length
      grasp_right:
        role: held
        description: the point on the other side of the red rope, opposite grasp_left
    normal:
      constraint: upright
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
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:145f2a682c3f04a858e51078d5b8d0fc241dd26321796a444da0b1c983144733
  cache_key: sha256:e6c5bb9ef99ac8016f7e9a27000ba283dfd08b72f95ccc4272d59d1b2914537d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal upright
  warnings: []
