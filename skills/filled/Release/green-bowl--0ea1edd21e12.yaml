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
  prompt_hash: sha256:82595b9238fc506d17c8b7fcb25e9be1077fa2a6b77b610618a5e860cdeaef96
  cache_key: sha256:8ed543ed1d394efeb0d3405c20c90768502232e214f575ffa06658e45c17d174
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
