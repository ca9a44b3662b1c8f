apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow lego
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
  prompt_hash: sha256:4a042bd85de4407a8b6d5888e93d88d769c3b86f43a06bd4b875272887b6fe3f
  cache_key: sha256:9d89bdcda5020d2b1506cc6575aa56dd96aefa01f75c030d92178a074c5ff990
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
