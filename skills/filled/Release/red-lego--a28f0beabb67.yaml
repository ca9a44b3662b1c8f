apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red lego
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
  prompt_hash: sha256:622e2b5d35398aeaa2b8e178537ebf193b18bb46ff91deffdd4730da19ea2107
  cache_key: sha256:19baacc60dcb40c31815b2e3b45958b15b62a6bd48bebe0d66ea8b2aa348d19f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
