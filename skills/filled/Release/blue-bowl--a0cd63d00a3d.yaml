apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue bowl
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
  prompt_hash: sha256:69abc01d11892eafe2784e14879e80daf6511b84b0897523a7cf6802f48277cd
  cache_key: sha256:a8dee8f0d45c3de32eae65617aa35f2b81e88b3630ea60dd131700f436d569a5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
