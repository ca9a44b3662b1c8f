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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:9e0ab2ab4cb79290a509f7424383f2565fd6bfc030e914b397b3392fcadc7b97
  cache_key: sha256:0cc9a601a6f69cb10a7672bbd5f8b582fe34310786c2328a78f2d4a19cf591e5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
