apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black usb cable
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:c4226619f6c48e977c3dcb81e561cc76bfee07689e1a7cd620c8711b56620965
  cache_key: sha256:a46002b33cbc7e33f53d6797a600620a5d4b26d37a5bbdd1e6679c417c691b78
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
