apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: teddy bear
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
  prompt_hash: sha256:b7a872c5baff43df8f2fe68006bd3a975c166c1011aa395433521562ea080d19
  cache_key: sha256:f28c95af75713edc36696925f4c1aebde85b4ca9f92c0b233c14a931124eeeab
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
