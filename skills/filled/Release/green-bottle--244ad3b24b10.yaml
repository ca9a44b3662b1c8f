apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bottle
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
  prompt_hash: sha256:bde5d15cc9b6cf5b67c539ae09f45967bea572d8325c1d5e9330be5c08c17ad0
  cache_key: sha256:a1ef4d863c7b358b602a69401d82a0dde94ba7d44f55489c8a762e47d9667b05
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
