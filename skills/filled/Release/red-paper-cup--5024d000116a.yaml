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
  prompt_hash: sha256:42d5bc923578971f2347cb1872ea6b58f85ba19019bc6f4e2118bf0814ef501a
  cache_key: sha256:dc7cccb9af43a049b47d5bda00d10af9694c41d04e8f9e7f7a6ae16ce7c1c3e6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
