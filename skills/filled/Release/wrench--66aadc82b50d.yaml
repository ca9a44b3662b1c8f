apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: wrench
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:d551d58a5390eb245aba352171ac634c04ff867fdcff883021035536b13eaa05
  cache_key: sha256:5f519ac8149dd4e3fae66d7645ee605ef9de6109459606e32674fbe3ec2e8d37
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
