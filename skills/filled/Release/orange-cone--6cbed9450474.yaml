apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: orange cone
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:a259bb3c67bd4b79caf9fcf26fbc00639af478e965667f60889c6254ed0b9e47
  cache_key: sha256:7308419917912d670b0ec51ab6ecf449ff8ff79b50f895f0a8d2033226b4a6e4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
