apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: penguin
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:bea032ed086ce12f4d2cc14cefbf681370db96e3aa8c5fa8f4cb0369ca06cbee
  cache_key: sha256:d9cb6632c334c283eb701d33265f116567c287a01235b7b27f3a43211dd529c2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
