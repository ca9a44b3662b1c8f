apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black cup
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
  prompt_hash: sha256:67d000f484ed813b1a022f47a64430dccca4346e171a88cada9ccd2c11fcd875
  cache_key: sha256:4d0ff7b5e0c780c19b3157ff4c5e0c6204063d048d04c1132b85bd1f3a1e34d9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
