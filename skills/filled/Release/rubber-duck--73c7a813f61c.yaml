apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: rubber duck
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
  prompt_hash: sha256:e94c9c0b853c4abeed371f33ab44a23361b7241d9543db2a0247478d7f9cd2e8
  cache_key: sha256:0af80cc4e6097b608fded577bf2b6e70b96eabaac0740a93e773355afc92b636
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
