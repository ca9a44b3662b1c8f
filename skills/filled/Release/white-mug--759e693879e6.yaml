apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white mug
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints: {}
    normal:
      constraint: none
  template:
    stages:
      open:
        offset: null
        tolerance: moderate
      withdraw:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:f96d9193ee84542997e5e1a9d2afb0a6523874a7d3648fb984dc53a88dc5402e
  cache_key: sha256:3798f4d938457849f89a09859b726616cb3db28053c6296c3d7b4c7e4c4b2200
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
