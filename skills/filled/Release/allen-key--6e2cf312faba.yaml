apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: allen key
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
  prompt_hash: sha256:ffbdcc62e2ac8f2270a6627be85983ccc61d1480a059b0950186b0b697fb8e4b
  cache_key: sha256:67e6a841b5ff25fad84d917977ed3346276a96642168af713118395c5253e255
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
