apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black pen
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
  prompt_hash: sha256:653b748a8a24265e4865fb529755d80692633781ee1e30a804dd4e7c1575e1b0
  cache_key: sha256:7ac7c13d05e9aa8878c61c7f92684ae8eb965a3547015259c10b0399bd99c765
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
