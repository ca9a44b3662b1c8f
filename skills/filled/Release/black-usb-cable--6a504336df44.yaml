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
  prompt_hash: sha256:23580fe3bbb760e1562bdb9575f2c510e732a46b51abd3795a14b7f9f8845c6c
  cache_key: sha256:bb688f8567d60ef1d75fee51ec5dc575124a75ced3ba93c8752681e4f438a697
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
