apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue water bottle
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
  prompt_hash: sha256:30a977f3ae0cf9be97e0dcca5cc88d13c32592bd78b615608eb525271335a327
  cache_key: sha256:4219d57bc7516b68e2e697295078c5fb0e324f58208d9e6d49c9fe5c10e85060
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
