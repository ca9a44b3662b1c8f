apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow lego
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
  prompt_hash: sha256:f088a6f8e4066a1ee26bc85476a491af1212c6fefc87f7829d1f2193dec2699f
  cache_key: sha256:567b4c261935e56032d32fbc0ea0d13aebd09f38de8e862f5b990e1636debf92
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
