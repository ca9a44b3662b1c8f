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
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:f4bb845f6c82c5168d5a09948f74c00278e44beaa75e632261b27e13f8ec90eb
  cache_key: sha256:9d349b48b2a2787c47dab5595001e8827bb22477e78c0950e9183a4c2d3f28f0
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
