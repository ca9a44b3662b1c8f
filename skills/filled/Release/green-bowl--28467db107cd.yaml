apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bowl
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:8b7917471f5212e1f1488702fd205b5434ec9ecc8d32e2d37054a1bd6b450250
  cache_key: sha256:dfbf2f752be1ef49a122a3fff48f7fccb7630423e16e491a0028fc3806d5e343
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
