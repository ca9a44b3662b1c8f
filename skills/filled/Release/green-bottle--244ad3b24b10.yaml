apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bottle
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
  prompt_hash: sha256:ea74435a5a5b2c772572aba0c84df8ce5dc001c2ae9f9ec50df79e5a060c63df
  cache_key: sha256:e3d7d71c4858ceedb88b5852c6257a3c6b76cc55d62b41ff7e59d599386a49fc
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
