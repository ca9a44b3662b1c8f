apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue cone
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
  prompt_hash: sha256:ce366b7baff6e6b30d88dc57eedc49d17888af4b58cee5d25dc40430c5ccaa46
  cache_key: sha256:a61269fb7a8f87cdad0fa3b29bf78cabc3fea4ebc2d9a5a08ab898f7a80d719c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
