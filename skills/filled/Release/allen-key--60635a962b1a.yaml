apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: allen key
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:5042205d08b30997022b51812f7b48c1637b232679e5c6dbc4763afed92cc642
  cache_key: sha256:096315bd7ce147368b743bb2d4965bdc336973fefe93b0701fee0f34028c3908
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
