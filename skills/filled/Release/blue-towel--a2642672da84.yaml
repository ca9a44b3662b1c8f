apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:c254f10d91a049dff6827f18f7e2781932e0a215b550d72422f98e4f0390f8eb
  cache_key: sha256:c50bc8a26b2890fcf05ddade96d36dd0423737b44d5514a1050a26b5d310c4f1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
