apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black cup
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
  prompt_hash: sha256:b58f56ac8830cc0c1b6b38ff235074e6afa56da257ef7ebf73292f3422741097
  cache_key: sha256:ea5c34f27bbf49ac9cbaae264752ccde3ba0f2c7b2365070ea2d6071528b5ada
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
