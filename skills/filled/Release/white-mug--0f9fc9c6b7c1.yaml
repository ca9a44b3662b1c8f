apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white mug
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:3a8fb03e588e51b165312f0eabccb2755835d6b83c8a7746b3ce5cdcfdeff0aa
  cache_key: sha256:0575b0a41f9ed7144c0716be15593e0cdf3eac46cef0ac038b1e00e560482963
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
