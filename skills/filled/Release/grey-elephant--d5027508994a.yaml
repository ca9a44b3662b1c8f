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
  schema_hash: sha256:e538821a99c451522609227b85c9206ee31196d2587d6731054ed1bdccaa60a7
  prompt_hash: sha256:299b0269f818848dfc40c3816718e79f0110699d3e87de0804ecc59b4e749e3e
  cache_key: sha256:043e7b43580d6226d437ff69f63d24001227d294d6cca6f5f34e73864f6d4a4a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
