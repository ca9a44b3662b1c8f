apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white mug
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:004687e337aef4495f8a5265df27fc2ccd9f8f2169b8055ff307a023ce107ad9
  cache_key: sha256:85e3a20f1ca71c3788698007464b0b1e8e8ccc317de513540f8c3c735cb21054
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
