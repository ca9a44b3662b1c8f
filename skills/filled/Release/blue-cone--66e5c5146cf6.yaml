apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue cone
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
  schema_hash: sha256:7e9cf43be68ed9d4fdae299758add6eed8a3748bb34dd793f057a89d339b6bf5
  prompt_hash: sha256:3c480b269f27b6a7897b23294868718585a53edd31d5ec6bc5c7465992838bec
  cache_key: sha256:59151cef089281072270c59006bebbf9cda38cad1a97a7c8121a42ca31be2b7c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
