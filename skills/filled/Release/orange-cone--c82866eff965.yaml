apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: orange cone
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
  prompt_hash: sha256:2ecdf8fd6f9d3b91143e5b9caf703bb2e011564301a2a5ade61dc2149af3cbb5
  cache_key: sha256:44b6cb1783e5fc45f5ac34eedbb2bee6d18d13a989444ddbc637d8343f6959d8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
