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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:dff6173f60cff534f200d7412ccf74abf29e0e0af8d627853ec86a97fbcf8830
  cache_key: sha256:9f60dcfd4d8e91346f86713a4167cddecf9ad2bc48149eed4d843de8e6a5a470
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
