apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue water bottle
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:188f8ab01d4aeeb76347e400cb28aeaef3553b9276b16f34b43b6bf18a49a814
  cache_key: sha256:a60b04319a63a70e41ee139a3339c5114a270e2eda6bb40f3bf95d38a858d7cb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
