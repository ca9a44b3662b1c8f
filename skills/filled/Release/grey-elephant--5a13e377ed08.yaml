apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: grey elephant
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:71ab40d9bcb0ef04aa94e0df21200a869dc0fa6afedb8d6be4e924718bc9f8f7
  cache_key: sha256:22977141dc82c089c9c3851ad3583debd084b61d679bb5fe3054e4e3bbcc033f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
