apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black usb cable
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
  prompt_hash: sha256:11048aef6dcc50519da910cfd005393a75b66966c1e50decb8cf62145a444d81
  cache_key: sha256:b559c2633796c16a3e88728b5f646e62cda7b8375879e77c2b544d2cd86d8db6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal none
  warnings: []
