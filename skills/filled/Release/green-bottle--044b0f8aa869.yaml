apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bottle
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
  prompt_hash: sha256:da480fe55f5fa0e17c4b409d10273bd275fc11eba954fa35934dc7eba063957f
  cache_key: sha256:a07d5cd36d9d4bdbcb566062791a3e3b4873abb0e73cbe48f474b2a5c18d1423
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
