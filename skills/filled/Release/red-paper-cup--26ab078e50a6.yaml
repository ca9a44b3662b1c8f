apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red paper cup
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:989b1b74d5ec25eea35f1b5fdc256ba20752c181de3b91a1b48828060bf70709
  cache_key: sha256:43480210b947fe07ff5f75a815b3038628f59a1161949fa5d5f1174bf96f3a32
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
