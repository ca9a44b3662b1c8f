apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red bowl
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:b44a4b07856d0bc2152fdf4cd08b95ad1ae91179cc958cc603a7dbeaa87345dc
  cache_key: sha256:1cc18eb1a997247ce73284a5ac6377e9e47fa266203df11ca79e1ff3734e68e7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
