apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
  prompt_hash: sha256:3700732ff820a67ff5791535ce0a8d4098f384c21ab5dbbffb504d39bd2886ad
  cache_key: sha256:1d5c322723bb6fd4369c552081c43ea6087357c1839a0acc0728532699721c04
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
