apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:5e7b6bf6c9441bc3ae6d0471b45707ff8197bbeff629480c71df900e6d2f8d5e
  cache_key: sha256:11c4c5057aae263e0d7b3d51d9f0bab6bbaffd1cc5f4d294bd87eabf654f2e4d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
