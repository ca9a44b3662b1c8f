apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red screwdriver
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:7e0260afa08678fe0aa89af0d06ed092876378feffa016cbd9160e1f141f2eb1
  cache_key: sha256:aa25f6d19d3e8d5f9b1ca27db856ff9cb168af364ce1b5f544aa4be4201fb105
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
