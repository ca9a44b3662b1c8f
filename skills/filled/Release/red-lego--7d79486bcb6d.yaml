apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: red lego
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:5536d353119ed5b35cac47583558fe054c10008429ae4f035f4e6a3eb05b645e
  cache_key: sha256:c8eca5674cfbdf61d3c689610be4d2d6d672a8b8be965f4ed072e0885a2bd1e8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal none
  warnings: []
