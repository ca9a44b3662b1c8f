apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: wrench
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
  prompt_hash: sha256:92740aab2353a952aca9cbe7f507e44ba50f7d07b6e36655caa90ea2bd0b176e
  cache_key: sha256:c190d75dc12ebdbb4f827f70af52a2670913a78d263f178f254e61dc4de31c59
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal none
  warnings: []
