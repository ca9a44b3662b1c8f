apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow pencil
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:d5b3f7ead75107853d51010aa158dfc736d4d70c2419e4af2b83c40506fbfc20
  cache_key: sha256:22738217c2ee236754c16c405460d67a44da8b3e2a09769b8c04996df891d8e2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow pencil'': family elongated (name)'
  - size small; contract normal none
  warnings: []
