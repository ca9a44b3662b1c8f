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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:9c83e2782332c4fe05ac355e152358d74f1ab3557ebc387d67f0609e2add1071
  cache_key: sha256:5138dbfce1e76d2843be1fa72eaa18cf4691e77e9fd63c107ebf33f0d674a3ae
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal none
  warnings: []
