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
  prompt_hash: sha256:a80b161a481a007a67d37edc3da1e967cc4ceec1015acc9e4a3854bf9d4c27db
  cache_key: sha256:bf0ebeb7cb304ac6c6253b3666965952887c25be4ee3dcb037abbe7210733783
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
