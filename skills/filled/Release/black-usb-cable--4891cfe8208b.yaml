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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:227f6fe7dff8339cee8822b3a26f1dc520c9889729a2779d69b0731b558cb9b7
  cache_key: sha256:0d8c93b0c1ec514a6eead0f9a976fedadfdaa868ff24294f2ea7db15e4dcbb9f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
