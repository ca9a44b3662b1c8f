apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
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
  prompt_hash: sha256:8694dabd6ede3fbfab33082ad63f0f3d8d0207a0d0e6a88e25dbcdf679acbf08
  cache_key: sha256:17d26fe37370dad10a51d3c15f2e9e2c7bc65ac9f808af44eda60ee1c2e374ef
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
