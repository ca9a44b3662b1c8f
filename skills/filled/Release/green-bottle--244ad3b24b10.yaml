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
  prompt_hash: sha256:e30d45da52b26d4dd849345d586846ac94cf67e01692c700906b73b5bc0f7f73
  cache_key: sha256:eeda37ae4df33a5cbf4d4f8c31b0f5b53d26cc31677a233c3b8dcfa3769224a7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
