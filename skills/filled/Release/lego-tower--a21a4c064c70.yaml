apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - yellow part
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:dcd486f04cbf83526f6bbbb3dc971cfd1e790337c68bce1542c6745a5deb4054
  cache_key: sha256:3039995bcd67022896db7660979671f78c9ef8e11fd0a0b4a9971841cf35df1b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
