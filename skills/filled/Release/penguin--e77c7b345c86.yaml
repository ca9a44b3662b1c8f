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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:a18f052305e370d215a2cb80dce5f390b19aaa19e88dcd6b6cd5f5ec521654bb
  cache_key: sha256:90159732a97debb26c9373d941a18db14e653a929724654fc795c50ff0abd4c1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
