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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:0724bc5ce8f227458c714e0c6edae3f715b04c22dace9e0e251142291df5d3f8
  cache_key: sha256:10be5f5e23595b9b536f596d5626aaef5afe447e694c0f26a9d30d9a60229fca
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal upright
  warnings: []
