apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow pencil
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
  prompt_hash: sha256:072a1b0a2df4832015b5d03d76168c7c3a8c9db7b0e06e2be14e9c77d6dcfe63
  cache_key: sha256:5a228babe02c25ae1f1eab24cfd7b6b2d1bc92a43aa1369805260a848f0f3642
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal none
  warnings: []
