apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow pencil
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:f997cbf35f5c23e20a488f1865d8e82e10786396d7de7c9ebf7d14746ef2e918
  cache_key: sha256:068d0e0aae78c4d9ac813fe92c88c5eb1351fa8ff9c2becac40a4695be25dd2f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal none
  warnings: []
