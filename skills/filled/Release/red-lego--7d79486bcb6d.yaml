apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red lego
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:c45a3382d41bf96e9a7777380f4d003833735e755a8de2d698f323e64630b79f
  cache_key: sha256:b7daaf51d4d95a007cce3b5efbafd852c19e87bfa7252f947b08882cb4944483
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
