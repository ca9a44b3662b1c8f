apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: green bottle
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
  prompt_hash: sha256:c66f65b74ed74cde86c056eca380573992628229cdbc6868d82758a33016135b
  cache_key: sha256:5fc1cb11f4a823c90007b87c71595a37cdac1acbdbb614302928355af7dca248
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal none
  warnings: []
