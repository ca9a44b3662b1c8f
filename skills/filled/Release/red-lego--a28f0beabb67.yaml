apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red lego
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
  prompt_hash: sha256:7237690c72cc608dad4f5e18021c7f44bfcff3f30916fe13bdbd9c1d19d6b2cd
  cache_key: sha256:f06ab9473d7d0f3a34c20344626daabd3c6259bdbb5d693f9f739e5ccc6975e6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
