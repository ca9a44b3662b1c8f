apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: rubber duck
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
  prompt_hash: sha256:9301f738d64b3062e4a70476efe93ed4a679cb23a9205d7e94321c4b4a6ea137
  cache_key: sha256:9de01c9c02cec4bc511071f943f96fd5f67a42fcf458478e2bd4671af1a39e5d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
