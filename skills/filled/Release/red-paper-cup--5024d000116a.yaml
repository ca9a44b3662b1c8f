apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red paper cup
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:4ff1fb27509c01d65b48d94eb25d8cc04706cae8c5969f19558765e9410ffc96
  cache_key: sha256:164441b9b97c66bb3c55a180bba03fd94ead23037ac3b3ed160c297ccc94b6b3
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
