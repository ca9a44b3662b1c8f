apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white bowl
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
  prompt_hash: sha256:fa3ac28444160d2051e11d7cf8895c58e875b5763dbc1594bc42db177e27239d
  cache_key: sha256:c578d111a6cc7743e6cebb14d29ab780693287458f8b0b359280ce2b1eb45fd9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
