apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow cone
  target: null
  mode: null
  kappa: null
  context:
    meta: Stack
    index: 3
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
  prompt_hash: sha256:7bd73d4e26e945ea4a6ee06eb4a84b24074bc2feeea1082db2ad248017071399
  cache_key: sha256:b0ec7f45573aa4e423dfc6b638322bcbdaaafc687521a9c81112118e87193766
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
