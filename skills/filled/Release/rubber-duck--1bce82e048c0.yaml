apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: rubber duck
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:a4c5c5e4ad7a60ab46e44bc4b7d64b8d62630c7271a69aad5a4c05065cc4fd63
  cache_key: sha256:d17b273ff59947c947cdb2ae225b3c1ce3550ff37875b58393ff12a2d7c34e05
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
