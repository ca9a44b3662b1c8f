apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue towel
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:c0289ccf23997553034e5a3750963a7a1717b705ba39508f428855972bc9d25c
  cache_key: sha256:faf63f0bf730010361082583cb09d97174f0418cfc9bb055cf76c433f1fbf76a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
