apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red bowl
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
  prompt_hash: sha256:6a8030537d2a607b4ac18f18dd165bab55f08e3a0f105ba71371c75ff7180ad8
  cache_key: sha256:8ed656a33d67f1c275f38b6b97a6663c88d2bd344c1c35ff431d4df3635581b9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
