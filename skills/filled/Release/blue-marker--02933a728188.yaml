apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue marker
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:72e4716ab6a5bce6c79c8c897f356925fed993304144872081d52452486724e0
  prompt_hash: sha256:a2e7776de44d219d109914f093f97db7d7b1cdae908a7e5b1379810237129a99
  cache_key: sha256:0945963e25284c5ff81142e03e2471b7a38660de3ea30ca934ed55f7ea1a2ff9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
