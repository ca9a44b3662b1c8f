apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
  prompt_hash: sha256:09dda5819565d9a9de3c2a8022647e629f2ad1eac1b6377b94d8534b2ca1b761
  cache_key: sha256:cbd2e620774e4732e1cf3632cbadd3d4964a55de5a68539507b9166313c1d347
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
