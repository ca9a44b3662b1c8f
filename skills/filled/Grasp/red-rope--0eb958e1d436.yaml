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
  ablation: none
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
  prompt_hash: sha256:a124e8b676210f89e682e9a92c8b0fdb5096841cc1ebf3c777a2d48e9d12375f
  cache_key: sha256:89fd0a620533906dc94d147e52116ceb32b16fda7bae075a361beb1a8966b60f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal upright
  warnings: []
