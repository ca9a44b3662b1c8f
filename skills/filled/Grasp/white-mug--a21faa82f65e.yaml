apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: white mug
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
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the white mug's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the white mug's handle, opposite grasp_left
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
  prompt_hash: sha256:90fc552f92c7484aa5df9807f4a4238ae8085481eeea2821db84d964d83ca3c0
  cache_key: sha256:30298af0049b473859b28525c306bf9b1b20b3d1912028abdf27f0dfc0934853
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
