apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: orange cone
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
  prompt_hash: sha256:7e207bd5e1ff8a00990c7dddbde90647562d475a3151d034d36781e2228721f4
  cache_key: sha256:0afa81eae1ab7a4cf52ec786eed8d61cdf1442958c2c44abfe611cdc0c2a6256
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
