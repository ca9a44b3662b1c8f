apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black cup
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:522b9f75b867fcbebc4ea2e0a849aca584b65efc1b5a8a1aeb4a69dcc4e905f0
  cache_key: sha256:c2cbcf917026ac4356babe20078d6face4bbe0ce25bb78a79c3bd62bd0ce9435
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
