apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red rope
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:f3a92b2187e2de244df718b77ae752a27a77c8b302eaee7b21ac85b3e15d030e
  cache_key: sha256:c465146e486a7494f2cda7cbc9c0ddd54071531ad2ffbc814809fd552857cfa8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
