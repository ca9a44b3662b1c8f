apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: teddy bear
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:8de8d915f9047aabb75c420f8a63e206d1bdd9c5a86241490934f160df1c3bf4
  cache_key: sha256:00fdd686e040ed46a600e605b2a2bc62c20be13b05d1fadc0a55477527bfcb76
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
