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
  prompt_hash: sha256:86887066e0d3f6ffc132a7e6b0304626ccc1cc5dfa49a9edc2b2c8a75ec9bb3d
  cache_key: sha256:ad86e358ecfd7f6d6c9dca032bba50b44e1537e91add9181cb8d168b39937fba
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
