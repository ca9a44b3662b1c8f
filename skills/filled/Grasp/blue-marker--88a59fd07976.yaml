apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue marker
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
        description: a point on one side of the blue marker's shaft at its middle, across its long axis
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
  prompt_hash: sha256:7f0a9d93897328d8f48001eec2cb3ddf72e7e5211dbccec7452dc547039d5320
  cache_key: sha256:04d1cb4f79ab32114423d067afe243ada5990196c43b964fe5283814efda7f89
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
