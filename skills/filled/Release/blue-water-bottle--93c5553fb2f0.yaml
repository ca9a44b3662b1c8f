apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue water bottle
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:65652acf80f2a9a232349f97a84754e33eb88c6dbb566c4af077326dbb0d6e0e
  cache_key: sha256:b848609e39689e12871913fe099e262a35fc5612c4c6910f50a84aa092019fb3
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
