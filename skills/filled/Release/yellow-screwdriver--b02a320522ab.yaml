apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow screwdriver
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - handle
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
  prompt_hash: sha256:468600f4881e1a557a8de7eb8fe2428edb1788f92d7d1052ee71ac291ab79d0a
  cache_key: sha256:59210a2f819fcc15d8692bd48306cb1b22d4315eb74196a556ee0528fd11b207
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
