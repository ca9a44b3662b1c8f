apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: black cup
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
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:896972b4473b80181fa1e0de1883055209cc5d5fdc5e085caa8428351c19ea27
  cache_key: sha256:1ee2c64a592d077956a52e764cd363d7b1fb5a161d25bc2c508eec8d2afb2793
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
