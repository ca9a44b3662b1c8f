apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: teddy bear
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:69b1d3e9b8b87754fa1e7eb8aa442b114b2952b230e47f888a98647386e045a5
  cache_key: sha256:56f6c05540a730396abaed538ffcbd66c5bf7ed89d750b706824cc135b6baec5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
