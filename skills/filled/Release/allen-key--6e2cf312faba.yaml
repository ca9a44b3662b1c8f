apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: allen key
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
  prompt_hash: sha256:c71ca98a310ceb5e0239b81ebd914ba56033aac821f6781ad442b9d416bffc9a
  cache_key: sha256:15a2e107a76085840ea31beee0705d6fdb3a9ff991a717fa64aed9ba94be54c4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
