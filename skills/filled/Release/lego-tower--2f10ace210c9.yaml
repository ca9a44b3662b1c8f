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
  schema_hash: sha256:7e9cf43be68ed9d4fdae299758add6eed8a3748bb34dd793f057a89d339b6bf5
  prompt_hash: sha256:3b5f6aeed21e82972ccd3cc7f142e9f7d8656ef15fdee454003e31606d80dcae
  cache_key: sha256:dfa51a588ac4482b6b56b95d259c11e95e1f23a058ec9ffce5e671070b9382d5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
