apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue lego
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
  schema_hash: sha256:75169071897fe9d1c4f1dd469d8aaad17decf1006ee3dfc45f3531c7ea431770
  prompt_hash: sha256:6a0f661d99cddfaa8fd9fd427fe8d3e47acf027759a058e79c1ab5490c1e00df
  cache_key: sha256:bc3e5c8bf6e8c3d8f7c54613ac6a1c943bd840eee208350d0b85bb4520c56d09
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal none
  warnings: []
