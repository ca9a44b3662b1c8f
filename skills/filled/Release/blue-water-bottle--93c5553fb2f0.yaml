apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue water bottle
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
  prompt_hash: sha256:6f0d44bc014b107b3b0ca2218b79eb7c87c4fefbe5560692388e411df3ab0b12
  cache_key: sha256:257afa3e5acd3da8f2e34fe547ac76bb8997b05b1c0860006d9330b0291be9d1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
