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
  prompt_hash: sha256:d12e23443f543193c2e403bb0e582dfc31f86891e925830b69c23970ec1a91c0
  cache_key: sha256:b3371c941d07f6a720e0bc9c64dc2e1e920315e00de1390af49203959dff86e6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
