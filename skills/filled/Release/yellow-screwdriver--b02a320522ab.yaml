apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:ce67679539c701ba0c4d6a9ebb6f2d41f89e973a2cbb49bf2f0f912381707284
  cache_key: sha256:6d8f7fd37a922010124b1562e9e8390a13bf5db2af49dd3018cb05248c0c1241
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
