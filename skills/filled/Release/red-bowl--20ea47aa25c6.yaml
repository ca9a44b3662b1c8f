apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red bowl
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
  prompt_hash: sha256:fe17866d381ede719c956e6bd14cded886315688651fbef417cb0211cc727227
  cache_key: sha256:fa5beb2c076ca7d4936d35a7984ddc5c6c9b90ebd3b8b3ff5dd44fb09a1db199
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
