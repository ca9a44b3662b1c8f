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
  ablation: a2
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
  prompt_hash: sha256:5d4100684e5afefe699602e0fad8635f5d2c44a9dc6e2c3cb16ac8fdfb24dbdb
  cache_key: sha256:a733bae25f6b47527e51ee21ae4aaacda9f7d59aed021e5de48ae675d31dc330
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
