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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:8b7f7d19c31f4092d5add73f0e21e786265bd8e27104b3300667280f25234270
  cache_key: sha256:2054b09f6fef30dfb6e8106dbdfb4830f911d60ddd1cfef33ae3f30cf124d7f8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
