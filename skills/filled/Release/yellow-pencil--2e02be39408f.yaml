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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:801540fa41b64279e1c2a8bfdabe21185abb4f839cd283e5558ebe1027d96267
  cache_key: sha256:996e9888476fd12b9da26d4de85b9191f9345d29d0e2017b4d88db6774f978ea
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal none
  warnings: []
