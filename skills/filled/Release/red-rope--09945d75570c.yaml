apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red rope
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:f31a47842f99e16ab7f11284950f7f8b7eab0a1e56a9c878767b0e67c479c812
  cache_key: sha256:83b460a86316e8359174d3a69d93ee3fe3b18fb6797f2ecc6e18fbb86d53aecf
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
