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
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:75169071897fe9d1c4f1dd469d8aaad17decf1006ee3dfc45f3531c7ea431770
  prompt_hash: sha256:d7ed45e72aed4019173fa09e9611e9b51de475826a53e51d7f480909f253975a
  cache_key: sha256:34e580cf9d37e5d33594264d0f71f8f0120a55585b33390e08cb2ea6b5fc2c92
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
