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
  prompt_hash: sha256:12d568d0698cfba4d0d5929ce60da668ecb163643e7daf94f532c4747f189dd0
  cache_key: sha256:634d92a1b09f425a71f7932ce8ef711013a90c45df04cf50d535611bc9faf613
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
