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
  prompt_hash: sha256:ce3a9e1ff12d6c5080e65fac78b6e36095e640b3302dd88f0a1fa2a59c6823e4
  cache_key: sha256:c49fa4d9c9449eb747205e80c87589dd9ea2be1c6664ade50b686a6e23d135a9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
