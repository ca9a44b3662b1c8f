apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: orange cone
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:f41c6c1ce4f3a1d66fc0987e175cbc99af222b685718a788b742bcdadb1a64b5
  cache_key: sha256:31ef3d38afe6382c44a3d09780c26aa5f2d50934088d21a26f5615a302ceb5a8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
