apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red rope
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:2ddab9d3eebd1b9d66992729438147ce904dff8357698ab87b139307e976ced0
  cache_key: sha256:c053faeaf7d629f014d039290c82d9672ed022b684d5776c6e16a5a40b0d6c4d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal upright
  warnings: []
