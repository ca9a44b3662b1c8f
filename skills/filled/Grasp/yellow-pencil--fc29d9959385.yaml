apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: yellow pencil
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
        description: a point on one side of the yellow pencil's shaft at its middle, across its long axis
      grasp_right:
        role: held
        description: the point on the other side of the shaft, opposite grasp_left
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
  prompt_hash: sha256:1160a092b3884f13e73fa90a2855d3a9aa1b91d10e6f397b7069d3562f337fe3
  cache_key: sha256:516d491d9cd77fb03db7ca546504e2a658f58a7b161f3eec90030a33c43ff310
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
