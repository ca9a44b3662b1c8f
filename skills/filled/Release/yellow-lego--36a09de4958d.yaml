apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: yellow lego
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
  prompt_hash: sha256:f11b920331ec9a8e9103d9c46a8100b70ff43730eacd9dce00fe8a86eb4a92ea
  cache_key: sha256:015b7c89bc374b2e5a1536039439aa5fde686f0aa69c0dd77c9e9f241337c62c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
