apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red screwdriver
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:303b5d8ecf9c9ee7988cb6fb9aef82f454c128deb5b8551bd99dd464820b14b8
  cache_key: sha256:0d3e035d8ec6b5569752625cc1d68a495b349018d118140d89157ae28ee03673
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
