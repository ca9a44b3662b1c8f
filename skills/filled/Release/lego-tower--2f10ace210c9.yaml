apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - yellow part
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
  prompt_hash: sha256:3547fd13d18b48f8c6fe538067ca2a337aeebdc4fdcd16f84503286b848c34ac
  cache_key: sha256:f7d3fb27929656a3b350fd4059257972e6cbb4f883829f3b4d12367ec336c546
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
