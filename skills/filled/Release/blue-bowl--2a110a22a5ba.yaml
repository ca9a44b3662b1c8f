apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue bowl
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
  prompt_hash: sha256:eda9e0534306a1f60e7392296c392cf6e6b72a00c4dbe857d774662bb9f09549
  cache_key: sha256:459085324a37b3dba4149d0b9109e5637f953a346a572bedaae1bf9d3aaccb1a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
