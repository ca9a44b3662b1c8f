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
  prompt_hash: sha256:65f4767ff5ae89749ad92ec3faeeeea85b6425dce63b9ec6dde28267617dd5ff
  cache_key: sha256:4bc2ea3d9b8c6ecaf7abc07124e7f888e217de07f1da20d578efa16d4c0ec583
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
