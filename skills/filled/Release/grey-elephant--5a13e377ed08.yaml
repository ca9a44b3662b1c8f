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
  prompt_hash: sha256:65ed8671db4ad14c5539769317cd44af2d28fdddf9f79ffb90bf273b85081fe3
  cache_key: sha256:5f92c30dd09c16f6081bf35372765f42667b6e81a3cdca253c1dc8bf8d931002
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
