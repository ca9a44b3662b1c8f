apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red rope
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
  prompt_hash: sha256:68f1a668f30593b5f33e00a043b69aab9fa75cfa39c397377addadaf51126290
  cache_key: sha256:da1817b17b3939a197da757dbd070aa1b4829e5e0fad8907db77e9b366ded3f5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
