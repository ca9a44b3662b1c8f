apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue bowl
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
  prompt_hash: sha256:12746c4167ac4846c26ea4dca17849f4f87983fa582a9b5edd5a6da7d0e29ee5
  cache_key: sha256:d6881c3758b95584fc5bc18534c241fda30f9d6dc496dca1e417e8b8be961525
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
