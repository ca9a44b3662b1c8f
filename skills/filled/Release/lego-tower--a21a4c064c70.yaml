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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:8802b170a98004142efbdd0ba47db41e80bb24d6390a8884f18db00bc6770100
  cache_key: sha256:26319ca12680a2bb0e22363ea8f584d6a78122085980f4a8a464aa5ec648bea9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
