apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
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
  prompt_hash: sha256:48c89adffbded0c43b365ad681aaf4218c0862cb12db1071824024e2cabd1a89
  cache_key: sha256:2f342f98f58e15c5b4201f4a4a56951739d62a657e3030bb35c96a2d218364b7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
