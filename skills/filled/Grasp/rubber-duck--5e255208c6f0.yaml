apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: rubber duck
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the rubber duck's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the rubber duck's head, opposite grasp_left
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:63e0467dd1cb0de414cc98372e4723397b5865a8330ed3a4c32b0a6b37e6a368
  cache_key: sha256:b71840aaa6e3054c7af17dfdb9b3a8a3a8b691923a4fb38cb72cee623e817b98
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
