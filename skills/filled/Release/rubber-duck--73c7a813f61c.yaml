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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:c36f3329408cf8ff0ef5c669198ccd11c0d81e844144c3abebc7bc62dcac53f7
  cache_key: sha256:ec1d58cceaf69bf8c74b24e4746c28458607940c3d94045e7c3c201d35f93698
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
