apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  schema_hash: sha256:e538821a99c451522609227b85c9206ee31196d2587d6731054ed1bdccaa60a7
  prompt_hash: sha256:4f31fddc671f241a44ee4077e4f75ee9bdfde66f84830d52dc699ce9788564e9
  cache_key: sha256:f148e1bf92671f636b788da84ddd9a7a86f663646a8390b4a0ee40720d1ccc97
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
