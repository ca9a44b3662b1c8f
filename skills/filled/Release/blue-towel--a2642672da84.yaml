apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:e538821a99c451522609227b85c9206ee31196d2587d6731054ed1bdccaa60a7
  prompt_hash: sha256:e150d8fd49e01a3c11aed5fcf2056918b1ceea9ea6efc2e43a0b2d912035ee3c
  cache_key: sha256:d87e6aa668757560a786a704b9dcf0c2a99548d414f668b8251dc764758309e2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
