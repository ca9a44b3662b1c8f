apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - yellow part
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the lego tower's yellow part, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the lego tower's yellow part, opposite grasp_left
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
  prompt_hash: sha256:6ca59ae702c2ac8f4820d0d2850b0f122a9ae0b072aaf88a1514eabd7fc58456
  cache_key: sha256:3ea7fbd5014731a783e4b5d3f3b7778825e0f4ddbea1eca4fcb5c0d0afde5ec2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal upright
  warnings: []
