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
  prompt_hash: sha256:0dc1ccb4c1196703cd7a58655f16d2957022a3101d66e45115c54e70b9f9fe87
  cache_key: sha256:d63b3a7d5743923a3e5a749c50e338b4f0460d68eb287b66a59fb0315810bdec
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
