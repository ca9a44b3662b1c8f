apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue cone
  target: null
  mode: null
  kappa: null
  context:
    meta: Stack
    index: 3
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:f0e0966271404e304a19c11297467ccb1be229ca848c017734b4745e216362c6
  cache_key: sha256:5aee1d22aad7d8be4cff69bcc5c90b456f0ff881f1976b1a232686dbb405279d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
