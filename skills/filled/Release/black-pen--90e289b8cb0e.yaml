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
  prompt_hash: sha256:9b6ff2b59a0085bd76d216a1cc23b79564ae1fb7c662378a5c197356d087683c
  cache_key: sha256:1f1990a08aa4b35ce618266d8a673b29922b3143445b110f5142dc3339ae7c27
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
