apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black pen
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
        description: a point on one side of the black pen's shaft at its middle, across its long axis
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
  prompt_hash: sha256:0900fd1f27af695aa81d44f21e105a57fddf23bff749f4383139b2ffd8838d07
  cache_key: sha256:0e79d0ca6bc129c328bab3d53e62403edc617e51b57132fd826d5611a08611cb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
