apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: penguin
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
  prompt_hash: sha256:b03b0d71ac54a14df8c7fb545e660d409e0a7787dc4d2badee773c14f2d323bb
  cache_key: sha256:31b066c5bdb0cc7822fc01e1438d80d072d97f039d38f1804081cd38a8f91c71
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
