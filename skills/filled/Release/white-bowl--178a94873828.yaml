apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white bowl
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
  prompt_hash: sha256:3c3899b90e1719c6e7a2c96ffc56b579a512a20924966a3e952887fe9a5eb401
  cache_key: sha256:55c64ec5db2dbe5596540721426a7cf18386d1278f246ae787baf22d1ab1d425
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
