apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black cup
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
  prompt_hash: sha256:4f49abca7169289f7d05bf869742f21a2004732fa3b2002f8db843a2da49eab0
  cache_key: sha256:de7b9d970eafb3e473bf0a5a78fe25f1c08cac8346f7f2acd0c861b3f9869e12
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
