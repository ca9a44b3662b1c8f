apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: penguin
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:85c5d74343a30110bb90a0a5b40b9c4eb2ec45b4db94f48aace07b105cbb11f8
  cache_key: sha256:d59a8637d0ca30b07bbd0b2b558d7d9b4043a7b81babf3cf45de0c4001951850
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
