apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue marker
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
  prompt_hash: sha256:ddfd7dc527ccc6fe118f86aec38fab58e4da59e490f7f617bf03f61382c65139
  cache_key: sha256:e374b6bd12dc594b50a97c69adab0c4c45cbf50dc518597c189469832edbf0e4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
