apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: blue marker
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
  prompt_hash: sha256:90ac1f2bcf1071949dbcae089a8fe9955b90432e2c0af47047d859b09e73b565
  cache_key: sha256:164cfe60eb7f56db6a3796840bb457e491c2dfdc703b0888b85966b21bed78b9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
