apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white bowl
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:9fc4cb5c6e6667704fc2f656aa9714a43bca7f6ac82fedd7e097b4256a04e2eb
  cache_key: sha256:b48492865e1463eea45052acdfb466ee83dc944b927785e35c80318480bc38b4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
