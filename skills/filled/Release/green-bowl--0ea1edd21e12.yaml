apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bowl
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
  prompt_hash: sha256:566d9f62c39e26abad588cf42e71a01a181fd2b1123045e8422998cd1c3c5f0a
  cache_key: sha256:55742c5692362f48a28f92b3bb09b4793c2ed2af699524f0d28b7766d910381d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
