apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue cone
  target: null
  mode: null
  kappa: null
  context:
    meta: Stack
    index: 3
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
  prompt_hash: sha256:ca58c790600c0f20eada6c2cfe8cfa8ece568709645954e195bc0bdd7821b1c1
  cache_key: sha256:b274d172096ba6366bb2c98f3a4c3065ee44d049db75e69010dfb559d233ebdd
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
