apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black pen
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
  ablation: a2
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:e65f85759abeb82c3b0dd8500a20db74c7c591957afa2c3d976ee0b4f680e2e8
  cache_key: sha256:3cc2588a22a4c02febae28aa659db665001e96fef06d1e0a1777c0ff50b2c9a5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
