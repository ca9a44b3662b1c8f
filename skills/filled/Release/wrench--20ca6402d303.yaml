apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: wrench
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:3ebb2ac143f096c0575edc676a0da018fc1ccf8e1806b371a0cc94d0f6910c10
  cache_key: sha256:bf45ab5d1aa095530b2611209828dd72ea4fd3268d90521e32ca575b51448374
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
