apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: teddy bear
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:2bc1733b0e26579e8dc456f83defb2dadc4e386cd21e0b8150aeb1e91f47d6e8
  cache_key: sha256:3f5b54cef2a1b1b1c0ba8357ebfcea67bde25b42aa64e80d07e6f77738489ff1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
