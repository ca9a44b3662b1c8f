apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: white mug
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:14f160f30b70d042959abb64ae0cfc02f5f50b7d60e7c67f8e556bc47df47fa4
  cache_key: sha256:b88c2e52edce33a10dd04e7c17c26491f864fe410be9d8e65ba38c86384d4e9f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white mug'': family cup (name)'
  - size medium; contract normal none
  warnings: []
