apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: allen key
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
  prompt_hash: sha256:52ecef0cee2bc18b448b6bef98b3981a8a95a8228c118cc84cb5bf493739f8c8
  cache_key: sha256:145899c6ade309f791db7e68c1bd759a2cfd7f7f8bf4e41af613fe9d191a3070
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
