apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white bowl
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
  prompt_hash: sha256:4f0ca0b9a00358618d51034a7a8c2378ef4645c9ada61e485cfb866719e9adb0
  cache_key: sha256:72cf03ab8520e89e13539ac3bd09864b6e50d32c30c192615e1e4e98ed8c9dc6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
