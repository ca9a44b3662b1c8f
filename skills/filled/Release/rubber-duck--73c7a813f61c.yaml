apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: rubber duck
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
  prompt_hash: sha256:61a1abfc649e8d94431607ecf7699f5bd8c54b7a9e72c54583c549c158dfb710
  cache_key: sha256:ee3d712e739847d412c9081f654913b0c55fba9c84cafe1873252af2301b266a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
