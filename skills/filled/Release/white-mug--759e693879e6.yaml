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
  prompt_hash: sha256:27bff7c503818f10dad3d77148c452f3b2f7472b187bbf86c85614e2840b8156
  cache_key: sha256:8feea42625048835b94f60d5b61f10e4b9c6ff1ac157ee045e9881f288b61a50
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
