apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: grey elephant
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:d660aabf49a6b40292d8467eff89bb44ca7ad2f534fbabdad4858e1fabf576c2
  cache_key: sha256:80b8d9e3c06270a2c2584f3c4a07f3cf0900d01c18f1389b6f0ac687e6a1a90f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
