apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: wrench
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the wrench's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the wrench's handle, opposite grasp_left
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
  prompt_hash: sha256:21008848683ada62b37ab20871fe33b856d016cdf536d3af512c60a809982852
  cache_key: sha256:b047ac63bb61a18faf09c33172a664b8d7a15d11fe168b72b3f115f2be1f6d85
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
