apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:272be2f4d4f5850a014db1824c3c970e0bb7ac7fdc87556272e154973fb12e5d
  cache_key: sha256:59d0a45227157347a0628cec36dbaade106bc4678046b87d532da18321bb5a11
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
