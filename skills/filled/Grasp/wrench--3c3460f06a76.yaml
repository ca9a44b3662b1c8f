apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: wrench
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - handle
  ablation: none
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:5c43dc4255e1425129b5c409f6f9e355c770ac5839458bf55501d95f07c4e556
  cache_key: sha256:d07235d6f7efe00d9e7ffbc0dcecdd04e2d66c764076629781f190ed95b67282
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
