apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red bowl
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:72c2c6dc6236cc0412bbb65e3e2aebaa588776b3de51c190e3e598a7cc7f71b7
  cache_key: sha256:ccf921d9ff4f66767e417d3a952ca5a871c29c5b01e80634f715107d9a37673a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
